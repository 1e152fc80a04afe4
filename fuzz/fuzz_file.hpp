// The fuzz targets' one helper: the input as a file in a private temporary
// directory (the readers take paths; <extends> resolves next to the file, so
// the directory holds nothing else). The previous input is unlinked, not
// truncated: on ext4 (auto_da_alloc) truncating a file that holds data and
// rewriting it forces the data to disk on close, about 3.4 ms per input, which
// capped the file-based targets at ~300 inputs/s; a fresh file costs ~30 us.
#pragma once
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

namespace traction::fuzz {

inline std::string input_file(const uint8_t* data, size_t size, const char* ext) {
  static const std::string dir = [] {
    std::string t =
        std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") + "/traction-fuzz-XXXXXX";
    if (!::mkdtemp(t.data())) std::abort();
    return t;
  }();
  const std::string path = dir + "/input" + ext;
  ::unlink(path.c_str());
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace traction::fuzz
