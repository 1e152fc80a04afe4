// The fuzz targets' one helper: the input as a file in a private temporary
// directory (the readers take paths; <extends> resolves next to the file, so
// the directory holds nothing else).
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
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace traction::fuzz
