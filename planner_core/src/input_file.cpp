#include "offroad/common/input_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace offroad::common {

std::optional<std::string> input_file_problem(const std::string& path, bool allow_directory) {
    namespace fs = std::filesystem;
    if (path.rfind("/vsi", 0) == 0) return std::nullopt;
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (!fs::exists(st)) return std::string("does not exist");
    if (fs::is_directory(st)) {
        if (allow_directory) return std::nullopt;
        return std::string("is a directory");
    }
    if (!fs::is_regular_file(st))
        return std::string("is not a regular file (a FIFO, device or socket)");
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return "cannot be read (" + std::string(std::strerror(errno)) + ")";
    ::close(fd);
    return std::nullopt;
}

}  // namespace offroad::common
