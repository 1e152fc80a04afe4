// The one durable file writer of the library: the sweep's result files and the
// reports' outputs both go through it, so that a reader (or a rerun after a
// crash or a full disk) never sees a half-written file.
#pragma once
#include <string>

namespace traction {

/// Writes `content` to `path`: a uniquely named temporary file in the same
/// directory, write(2) retried on EINTR and short writes, fsync, rename over
/// `path`, fsync of the directory. After a crash the file is either the old one
/// (or absent) or complete. The directory must exist. Throws
/// std::runtime_error naming the path and the system's reason; the temporary
/// file is removed on failure.
void write_file_durable(const std::string& path, const std::string& content);

/// fsync of a directory (makes renames and new entries in it durable).
/// Throws std::runtime_error if it cannot be opened.
void fsync_directory(const std::string& dir);

}  // namespace traction
