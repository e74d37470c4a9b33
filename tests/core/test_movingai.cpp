// Tests for the MovingAI loaders (offroad/search/movingai.hpp), `offroad-plan grid`, and both
// searches on the MovingAI benchmark maps in ../shared/data/movingai (skipped when absent).

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/wait.h>

#include "offroad/common/error.hpp"
#include "offroad/common/stats.hpp"
#include "offroad/search/grid_search.hpp"
#include "offroad/search/movingai.hpp"
#include "test_support.hpp"

namespace {

using offroad::common::InputError;
using offroad::search::Cell;
using offroad::search::load_movingai_map;
using offroad::search::load_movingai_scenarios;
using offroad::search::OccupancyGrid;
using offroad::search::Scenario;
using offroad::search::SearchResult;
using offroad::search::SearchStatus;
using offroad::search::SearchWorkspace;
using offroad::test::TempDir;

std::string data(const std::string& name) {
    return std::string(OFFROAD_TEST_DATA_DIR) + "/movingai/" + name;
}

using CliResult = offroad::test::CommandResult;

CliResult run_cli(const std::string& args, const TempDir& dir) {
    return offroad::test::run_command(std::string(OFFROAD_PLAN_EXE) + " " + args, dir.file("stderr.txt"));
}

std::string last_line(const std::string& s) {
    std::string t = s;
    while (!t.empty() && t.back() == '\n') t.pop_back();
    const auto p = t.rfind('\n');
    return p == std::string::npos ? t : t.substr(p + 1);
}

std::string read_file(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

bool passes(const SearchResult& r, double optimal) {
    return r.status == SearchStatus::found &&
           std::abs(r.length_cells - optimal) <= 1e-4 * std::max(1.0, optimal);
}

// Expects an InputError whose message contains every needle.
void expect_input_error(const std::function<void()>& f, const std::vector<std::string>& needles) {
    try {
        f();
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        const std::string msg = e.what();
        EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
        for (const auto& n : needles)
            EXPECT_NE(msg.find(n), std::string::npos) << "'" << n << "' not in: " << msg;
    }
}

TEST(MovingAi, ParsesMap) {
    const OccupancyGrid g = load_movingai_map(data("tiny.map"));
    ASSERT_EQ(g.width(), 12);
    ASSERT_EQ(g.height(), 8);
    EXPECT_EQ(g.blocked_count(), 21u);
    EXPECT_TRUE(g.free(0, 0));
    EXPECT_TRUE(g.blocked(1, 1));   // @
    EXPECT_TRUE(g.blocked(7, 1));   // T
    EXPECT_TRUE(g.free(9, 2));      // G
    EXPECT_TRUE(g.free(1, 5));      // S
    EXPECT_TRUE(g.blocked(9, 4));   // O
    EXPECT_TRUE(g.blocked(2, 6));   // W
    EXPECT_TRUE(g.blocked(12, 0));  // outside
}

TEST(MovingAi, ParsesCrlfAndTrailingWhitespace) {
    const OccupancyGrid g = load_movingai_map(data("spiral_crlf.map"));
    ASSERT_EQ(g.width(), 10);
    ASSERT_EQ(g.height(), 10);
    EXPECT_TRUE(g.free(9, 0));
    EXPECT_TRUE(g.blocked(0, 8));
    EXPECT_TRUE(g.blocked(0, 9));  // T
    EXPECT_TRUE(g.free(9, 9));     // S
    const std::vector<Scenario> sc = load_movingai_scenarios(data("spiral_crlf.map.scen"));
    ASSERT_EQ(sc.size(), 6u);
    EXPECT_EQ(sc[0].map, "spiral_crlf.map");
    EXPECT_EQ(sc[0].map_width, 10);
    EXPECT_EQ(sc[0].map_height, 10);
    EXPECT_EQ(sc[0].start, (Cell{0, 0}));
    EXPECT_EQ(sc[0].goal, (Cell{9, 9}));
    EXPECT_DOUBLE_EQ(sc[0].optimal_length, 20.0);
    EXPECT_EQ(sc[0].line, 2);
    EXPECT_EQ(sc[5].bucket, 1);
    EXPECT_EQ(sc[5].line, 7);
}

TEST(MovingAi, ParsesScenarios) {
    const std::vector<Scenario> sc = load_movingai_scenarios(data("tiny.map.scen"));
    ASSERT_EQ(sc.size(), 9u);
    EXPECT_EQ(sc[1].start, (Cell{1, 5}));
    EXPECT_EQ(sc[1].goal, (Cell{9, 2}));
    EXPECT_NEAR(sc[1].optimal_length, 10.41421356, 1e-9);
    EXPECT_EQ(sc[8].bucket, 2);
}

TEST(MovingAi, JpsEqualsAstarOnTinyMaps) {
    SearchWorkspace ws;
    for (const std::string name : {"tiny.map", "spiral_crlf.map"}) {
        const OccupancyGrid g = load_movingai_map(data(name));
        for (const Scenario& s : load_movingai_scenarios(data(name + ".scen"))) {
            const SearchResult a = offroad::search::astar(g, s.start, s.goal, ws);
            const SearchResult j = offroad::search::jps(g, s.start, s.goal, ws);
            EXPECT_TRUE(passes(a, s.optimal_length))
                << name << " line " << s.line << ": " << a.length_cells;
            EXPECT_TRUE(passes(j, s.optimal_length))
                << name << " line " << s.line << ": " << j.length_cells;
            EXPECT_NEAR(a.length_cells, j.length_cells, 1e-9);
        }
    }
}

TEST(MovingAi, BadFilesGiveOneLineErrorsWithFileAndLine) {
    TempDir dir("movingai");
    const auto write = [&](const std::string& name, const std::string& text) {
        const std::string p = dir.file(name);
        offroad::test::write_text(p, text);
        return p;
    };
    expect_input_error([&] { load_movingai_map(dir.file("nope.map")); },
                       {"nope.map", "does not exist"});
    const std::string no_type = write("a.map", "height 2\nwidth 2\nmap\n..\n..\n");
    expect_input_error([&] { load_movingai_map(no_type); }, {"a.map:3:", "type octile"});
    const std::string bad_type = write("b.map", "type hex\nheight 2\nwidth 2\nmap\n..\n..\n");
    expect_input_error([&] { load_movingai_map(bad_type); }, {"b.map:1:", "hex"});
    const std::string bad_height = write("c.map", "type octile\nheight x\nwidth 2\nmap\n..\n..\n");
    expect_input_error([&] { load_movingai_map(bad_height); }, {"c.map:2:", "height"});
    const std::string short_row = write("d.map", "type octile\nheight 2\nwidth 3\nmap\n...\n..\n");
    expect_input_error([&] { load_movingai_map(short_row); },
                       {"d.map:6:", "row 1 has 2 cells, expected 3"});
    const std::string few_rows =
        write("e.map", "type octile\r\nheight 3\r\nwidth 2\r\nmap\r\n..\r\n..\r\n");
    expect_input_error([&] { load_movingai_map(few_rows); },
                       {"e.map:6:", "expected 3 map rows, found 2"});
    const std::string extra = write("f.map", "type octile\nheight 1\nwidth 2\nmap\n..\n@@\n");
    expect_input_error([&] { load_movingai_map(extra); }, {"f.map:6:", "after the last map row"});
    const std::string no_map = write("g.map", "type octile\nheight 1\nwidth 2\n");
    expect_input_error([&] { load_movingai_map(no_map); }, {"g.map:3:", "no 'map' line"});
    // Blank lines at the end and odd terrain letters are fine.
    const std::string ok = write("ok.map", "type octile\nwidth 3\nheight 1\nmap\n.X.   \n\n\n");
    const OccupancyGrid g = load_movingai_map(ok);
    EXPECT_TRUE(g.free(0, 0));
    EXPECT_TRUE(g.blocked(1, 0));

    expect_input_error([&] { load_movingai_scenarios(dir.file("nope.scen")); },
                       {"nope.scen", "does not exist"});
    const std::string no_version = write("a.scen", "0\tm.map\t2\t2\t0\t0\t1\t1\t1.4\n");
    expect_input_error([&] { load_movingai_scenarios(no_version); }, {"a.scen:1:", "version 1"});
    const std::string version2 = write("b.scen", "version 2\n");
    expect_input_error([&] { load_movingai_scenarios(version2); }, {"b.scen:1:", "version"});
    const std::string fields = write("c.scen", "version 1\n0\tm.map\t2\t2\t0\t0\t1\t1.4\n");
    expect_input_error([&] { load_movingai_scenarios(fields); },
                       {"c.scen:2:", "9 tab-separated fields, found 8"});
    const std::string bad_x =
        write("d.scen", "version 1\r\n\r\n0\tm.map\t2\t2\tz\t0\t1\t1\t1.4\r\n");
    expect_input_error([&] { load_movingai_scenarios(bad_x); }, {"d.scen:3:", "start x", "'z'"});
    const std::string outside = write("e.scen", "version 1\n0\tm.map\t2\t2\t0\t0\t2\t1\t1.4\n");
    expect_input_error([&] { load_movingai_scenarios(outside); },
                       {"e.scen:2:", "outside the 2 x 2 map"});
    const std::string bad_len = write("f.scen", "version 1\n0\tm.map\t2\t2\t0\t0\t1\t1\tnan\n");
    expect_input_error([&] { load_movingai_scenarios(bad_len); }, {"f.scen:2:", "optimal length"});
}

TEST(MovingAi, GridCommandPassesAndWritesCsv) {
    TempDir dir("movingai-cli");
    for (const std::string search : {"jps", "astar"}) {
        const std::string csv = dir.file("results-" + search + ".csv");
        const CliResult r =
            run_cli("grid --map " + data("tiny.map") + " --scen " + data("tiny.map.scen") +
                        " --search " + search + " --out " + csv,
                    dir);
        EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
        EXPECT_EQ(last_line(r.out), "9 passed, 0 failed") << r.out;
        const std::string text = read_file(csv);
        EXPECT_EQ(
            text.rfind("index,start_x,start_y,goal_x,goal_y,optimal,length,expanded,micros\n", 0),
            0u)
            << text;
        EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 10);
        EXPECT_NE(text.find("\n1,1,5,9,2,10.41421356,10.41421356,"), std::string::npos) << text;
        EXPECT_FALSE(std::filesystem::exists(csv + ".tmp"));
        for (const auto& e : std::filesystem::directory_iterator(dir.path()))
            EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
    }
    const CliResult crlf = run_cli(
        "grid --map " + data("spiral_crlf.map") + " --scen " + data("spiral_crlf.map.scen"), dir);
    EXPECT_EQ(crlf.exit_code, 0) << crlf.out << crlf.err;
    EXPECT_EQ(last_line(crlf.out), "6 passed, 0 failed");
}

TEST(MovingAi, GridCommandReportsFailuresAndBadInput) {
    TempDir dir("movingai-cli-bad");
    // A wrong optimal length fails that scenario: exit 1.
    std::string scen = read_file(data("tiny.map.scen"));
    const auto p = scen.find("10.41421356");
    ASSERT_NE(p, std::string::npos);
    scen.replace(p, 11, "11.00000000");
    const std::string wrong = dir.file("wrong.scen");
    offroad::test::write_text(wrong, scen);
    const CliResult r = run_cli("grid --map " + data("tiny.map") + " --scen " + wrong, dir);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(last_line(r.out), "8 passed, 1 failed");
    EXPECT_NE(r.err.find("wrong.scen:3"), std::string::npos) << r.err;
    // Bad input: exit 2 with one error line.
    const CliResult missing =
        run_cli("grid --map " + dir.file("none.map") + " --scen " + wrong, dir);
    EXPECT_EQ(missing.exit_code, 2);
    EXPECT_EQ(missing.err.rfind("offroad-plan: error: ", 0), 0u) << missing.err;
    EXPECT_NE(missing.err.find("none.map"), std::string::npos);
    const CliResult mismatch =
        run_cli("grid --map " + data("spiral_crlf.map") + " --scen " + data("tiny.map.scen"), dir);
    EXPECT_EQ(mismatch.exit_code, 2);
    EXPECT_NE(mismatch.err.find("12 x 8 map"), std::string::npos) << mismatch.err;
    const CliResult bad_search = run_cli("grid --map " + data("tiny.map") + " --scen " +
                                             data("tiny.map.scen") + " --search dijkstra",
                                         dir);
    EXPECT_EQ(bad_search.exit_code, 2);
    const CliResult no_scen = run_cli("grid --map " + data("tiny.map"), dir);
    EXPECT_EQ(no_scen.exit_code, 2);
}

/// Every scenario of every map in ../shared/data/movingai with both searches, on all cores.
TEST(MovingAi, SharedBenchmarksAllOptimal) {
    OFFROAD_REQUIRE_SHARED(dir, "movingai");
    struct Job {
        std::string name;
        OccupancyGrid grid;
        std::vector<Scenario> scenarios;
    };
    std::vector<Job> jobs;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        if (e.path().extension() != ".map") continue;
        const std::string scen = e.path().string() + ".scen";
        if (!std::filesystem::exists(scen)) continue;
        jobs.push_back({e.path().filename().string(), load_movingai_map(e.path().string()),
                        load_movingai_scenarios(scen)});
    }
    if (jobs.empty()) GTEST_SKIP() << dir << " has no .map with a .map.scen";
    std::sort(jobs.begin(), jobs.end(), [](const Job& a, const Job& b) { return a.name < b.name; });

    // Work items: (job, search, chunk of scenarios), taken from a shared counter.
    // Longest first (work grows about with the square of the path length; A* does more) so the
    // threads finish together.
    struct Item {
        std::size_t job;
        bool jps;
        std::size_t begin;
        std::size_t end;
        double work;
    };
    std::vector<Item> items;
    constexpr std::size_t kChunk = 200;
    for (std::size_t j = 0; j < jobs.size(); ++j) {
        for (const bool jps : {false, true}) {
            for (std::size_t b = 0; b < jobs[j].scenarios.size(); b += kChunk) {
                Item it{j, jps, b, std::min(b + kChunk, jobs[j].scenarios.size()), 0.0};
                for (std::size_t k = it.begin; k < it.end; ++k)
                    it.work +=
                        std::pow(jobs[j].scenarios[k].optimal_length, 2.0) * (jps ? 1.0 : 2.0);
                items.push_back(it);
            }
        }
    }
    std::sort(items.begin(), items.end(),
              [](const Item& a, const Item& b) { return a.work > b.work; });
    struct Tally {
        std::size_t passed = 0;
        std::size_t failed = 0;
        double seconds = 0.0;
        std::string first_failure;
    };
    std::vector<std::array<Tally, 2>> tallies(jobs.size());
    std::mutex mutex;
    std::atomic<std::size_t> next{0};
    const auto worker = [&] {
        SearchWorkspace ws;
        for (std::size_t i = next++; i < items.size(); i = next++) {
            const Item& it = items[i];
            const Job& job = jobs[it.job];
            Tally t;
            for (std::size_t k = it.begin; k < it.end; ++k) {
                const Scenario& s = job.scenarios[k];
                const SearchResult r = it.jps
                                           ? offroad::search::jps(job.grid, s.start, s.goal, ws)
                                           : offroad::search::astar(job.grid, s.start, s.goal, ws);
                t.seconds += r.seconds;
                if (passes(r, s.optimal_length)) {
                    ++t.passed;
                } else if (t.failed++ == 0) {
                    t.first_failure = "line " + std::to_string(s.line) + ": " +
                                      std::string(offroad::search::to_string(r.status)) + " " +
                                      std::to_string(r.length_cells) +
                                      " != " + std::to_string(s.optimal_length);
                }
            }
            const std::lock_guard lock(mutex);
            Tally& total = tallies[it.job][it.jps ? 1 : 0];
            total.passed += t.passed;
            total.failed += t.failed;
            total.seconds += t.seconds;
            if (total.first_failure.empty()) total.first_failure = t.first_failure;
        }
    };
    offroad::common::Stopwatch sw;
    const unsigned threads = std::max(1U, std::min(8U, std::thread::hardware_concurrency()));
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    for (std::size_t j = 0; j < jobs.size(); ++j) {
        for (const int s : {0, 1}) {
            const Tally& t = tallies[j][static_cast<std::size_t>(s)];
            std::printf("%-22s %-5s %6zu passed, %zu failed, search %.2f s\n", jobs[j].name.c_str(),
                        s == 1 ? "jps" : "astar", t.passed, t.failed, t.seconds);
            EXPECT_EQ(t.failed, 0u)
                << jobs[j].name << (s == 1 ? " jps " : " astar ") << t.first_failure;
            EXPECT_EQ(t.passed, jobs[j].scenarios.size());
        }
    }
    std::printf("movingai: %zu maps, both searches, %u threads, %.1f s wall\n", jobs.size(),
                threads, sw.elapsed_s());
}

}  // namespace
