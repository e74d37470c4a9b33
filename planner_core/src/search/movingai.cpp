#include "offroad/search/movingai.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "offroad/common/error.hpp"
#include "offroad/common/input_file.hpp"

namespace offroad::search {

namespace {

using common::InputError;

/// Reads a text file line by line, tracking line numbers and stripping CR and trailing blanks.
class LineReader {
  public:
    LineReader(const std::string& path, const char* what) : path_(path) {
        if (const auto problem = common::input_file_problem(path))
            throw InputError(path + ": " + what + " " + *problem);
        in_.open(path, std::ios::binary);
        if (!in_) throw InputError(path + ": cannot open " + what);
    }

    /// The next line without trailing whitespace (including CR); false at end of file.
    bool next(std::string_view& line) {
        if (!std::getline(in_, buffer_)) {
            if (in_.bad()) fail("read error");
            return false;
        }
        ++line_;
        std::size_t end = buffer_.size();
        while (end > 0 && is_blank(buffer_[end - 1])) --end;
        line = std::string_view(buffer_).substr(0, end);
        return true;
    }

    [[noreturn]] void fail(const std::string& problem) const {
        throw InputError(path_ + ":" + std::to_string(line_) + ": " + problem);
    }
    int line() const { return line_; }

    static bool is_blank(char c) {
        return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
    }

  private:
    std::string path_;
    std::ifstream in_;
    std::string buffer_;
    int line_ = 0;
};

std::string_view trim_left(std::string_view s) {
    while (!s.empty() && LineReader::is_blank(s.front())) s.remove_prefix(1);
    return s;
}

/// Splits "key value" at the first run of blanks; value is trimmed.
std::pair<std::string_view, std::string_view> key_value(std::string_view line) {
    line = trim_left(line);
    std::size_t i = 0;
    while (i < line.size() && !LineReader::is_blank(line[i])) ++i;
    return {line.substr(0, i), trim_left(line.substr(i))};
}

template <class T>
bool parse_number(std::string_view text, T& value) {
    if (text.empty()) return false;
    if constexpr (std::is_floating_point_v<T>) {
        if (text.front() == '+') text.remove_prefix(1);
    }
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc{} && ptr == text.data() + text.size();
}

std::string quoted(std::string_view s) {
    constexpr std::size_t kMax = 40;
    std::string q = "'";
    q += s.size() > kMax ? std::string(s.substr(0, kMax)) + "..." : std::string(s);
    q += "'";
    return q;
}

bool passable(char c) {
    return c == '.' || c == 'G' || c == 'S';
}

/// Splits on tabs; when that does not give `fields` fields, on runs of blanks instead.
std::vector<std::string_view> split_fields(std::string_view line, std::size_t fields) {
    std::vector<std::string_view> out;
    std::size_t begin = 0;
    for (std::size_t i = 0; i <= line.size(); ++i) {
        if (i == line.size() || line[i] == '\t') {
            out.push_back(line.substr(begin, i - begin));
            begin = i + 1;
        }
    }
    if (out.size() == fields) return out;
    std::vector<std::string_view> ws;
    std::string_view rest = trim_left(line);
    while (!rest.empty()) {
        std::size_t i = 0;
        while (i < rest.size() && !LineReader::is_blank(rest[i])) ++i;
        ws.push_back(rest.substr(0, i));
        rest = trim_left(rest.substr(i));
    }
    return ws.size() == fields ? ws : out;
}

}  // namespace

OccupancyGrid load_movingai_map(const std::string& path) {
    LineReader in(path, "map file");
    std::string_view line;
    int width = -1;
    int height = -1;
    bool have_type = false;
    for (;;) {
        if (!in.next(line)) in.fail("unexpected end of file in the header (no 'map' line)");
        if (trim_left(line).empty()) continue;
        const auto [key, value] = key_value(line);
        if (key == "map") {
            if (!value.empty()) in.fail("unexpected text after 'map'");
            break;
        }
        if (key == "type") {
            if (value != "octile")
                in.fail("unsupported map type " + quoted(value) + " (expected octile)");
            have_type = true;
        } else if (key == "height" || key == "width") {
            int v = 0;
            if (!parse_number(value, v) || v <= 0 || v > 1'000'000)
                in.fail("bad " + std::string(key) + " " + quoted(value) +
                        " (expected an integer 1..1000000)");
            (key == "height" ? height : width) = v;
        } else {
            in.fail("unexpected header line " + quoted(line) +
                    " (expected type, height, width or map)");
        }
    }
    if (!have_type) in.fail("header has no 'type octile' line");
    if (width < 0) in.fail("header has no 'width' line");
    if (height < 0) in.fail("header has no 'height' line");
    const std::size_t cells = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    if (cells > std::size_t{1} << 31)
        in.fail("map of " + std::to_string(width) + " x " + std::to_string(height) +
                " cells is too large");

    std::vector<std::uint8_t> blocked(cells);
    for (int y = 0; y < height; ++y) {
        if (!in.next(line))
            in.fail("expected " + std::to_string(height) + " map rows, found " + std::to_string(y));
        if (line.size() != static_cast<std::size_t>(width))
            in.fail("map row " + std::to_string(y) + " has " + std::to_string(line.size()) +
                    " cells, expected " + std::to_string(width));
        std::uint8_t* row =
            blocked.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
        for (std::size_t x = 0; x < line.size(); ++x) row[x] = passable(line[x]) ? 0 : 1;
    }
    while (in.next(line))
        if (!trim_left(line).empty()) in.fail("unexpected text after the last map row");
    return OccupancyGrid::from_cells(blocked, width, height);
}

std::vector<Scenario> load_movingai_scenarios(const std::string& path) {
    LineReader in(path, "scenario file");
    std::string_view line;
    bool have_version = false;
    while (!have_version) {
        if (!in.next(line)) in.fail("empty scenario file (expected 'version 1')");
        if (trim_left(line).empty()) continue;
        const auto [key, value] = key_value(line);
        double version = 0.0;
        if (key != "version" || !parse_number(value, version))
            in.fail("expected 'version 1', found " + quoted(line));
        if (version != 1.0)
            in.fail("unsupported scenario version " + quoted(value) + " (expected 1)");
        have_version = true;
    }
    std::vector<Scenario> out;
    while (in.next(line)) {
        if (trim_left(line).empty()) continue;
        const auto f = split_fields(line, 9);
        if (f.size() != 9)
            in.fail("expected 9 tab-separated fields, found " + std::to_string(f.size()));
        Scenario s;
        s.line = in.line();
        s.map = std::string(f[1]);
        const auto integer = [&](std::string_view text, const char* name, int& v) {
            if (!parse_number(text, v) || v < 0)
                in.fail(std::string("bad ") + name + " " + quoted(text) +
                        " (expected a non-negative integer)");
        };
        integer(f[0], "bucket", s.bucket);
        integer(f[2], "map width", s.map_width);
        integer(f[3], "map height", s.map_height);
        integer(f[4], "start x", s.start.x);
        integer(f[5], "start y", s.start.y);
        integer(f[6], "goal x", s.goal.x);
        integer(f[7], "goal y", s.goal.y);
        if (!parse_number(f[8], s.optimal_length) || !std::isfinite(s.optimal_length) ||
            s.optimal_length < 0.0)
            in.fail("bad optimal length " + quoted(f[8]) + " (expected a number >= 0)");
        if (s.start.x >= s.map_width || s.start.y >= s.map_height || s.goal.x >= s.map_width ||
            s.goal.y >= s.map_height)
            in.fail("start or goal outside the " + std::to_string(s.map_width) + " x " +
                    std::to_string(s.map_height) + " map");
        out.push_back(std::move(s));
    }
    return out;
}

}  // namespace offroad::search
