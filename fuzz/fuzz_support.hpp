#pragma once
// Shared pieces of the libFuzzer targets: a per-process scratch file for readers that take a
// path, GDAL's in-memory files for those that go through GDAL, and the rule every target keeps:
// bad input may only end in common::InputError (any other exception, a crash or a sanitizer
// report is a finding).

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include <cpl_vsi.h>

namespace offroad::fuzz {

/// Writes the input to /tmp/offroad-fuzz-<pid>-<name> (rewritten for every input) and returns
/// the path.
inline std::string scratch_file(const std::uint8_t* data, std::size_t size, const char* name) {
    const std::string path =
        "/tmp/offroad-fuzz-" + std::to_string(::getpid()) + "-" + std::string(name);
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path;
}

/// The input as a GDAL in-memory file (/vsimem/NAME) for the lifetime of the object.
class MemFile {
  public:
    MemFile(const std::uint8_t* data, std::size_t size, const std::string& name)
        : path_("/vsimem/" + name) {
        VSIFCloseL(VSIFileFromMemBuffer(path_.c_str(), const_cast<GByte*>(data),
                                        static_cast<vsi_l_offset>(size), FALSE));
    }
    ~MemFile() { VSIUnlink(path_.c_str()); }
    MemFile(const MemFile&) = delete;
    MemFile& operator=(const MemFile&) = delete;
    const std::string& path() const { return path_; }

  private:
    std::string path_;
};

}  // namespace offroad::fuzz
