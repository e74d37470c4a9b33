#pragma once
// Input file checks before a reader opens a path: a FIFO, device or socket would block or stream
// forever inside GDAL or an ifstream, so only regular files (and, where a format allows it,
// directories) reach the readers.

#include <optional>
#include <string>

namespace offroad::common {

/// What is wrong with `path` as an input file, or nullopt when it can be opened for reading:
/// "does not exist", "is a directory" (unless allow_directory), "is not a regular file (a FIFO,
/// device or socket)", "cannot be read (<errno text>)". GDAL virtual paths (/vsi...) are left
/// to GDAL (nullopt).
std::optional<std::string> input_file_problem(const std::string& path,
                                              bool allow_directory = false);

}  // namespace offroad::common
