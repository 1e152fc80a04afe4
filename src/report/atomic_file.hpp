// Writing result files so that a reader never sees a half-written one: the
// content goes to a temporary file in the same directory, then is renamed into place.
#pragma once
#include <string>

namespace traction::report {

/// Writes `content` to `path` atomically (temp file + fsync + rename).
/// Creates missing parent directories. Throws std::runtime_error naming the path.
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace traction::report
