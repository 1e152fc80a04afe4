// The command line that `traction` and `traction-mpi` share: every command
// and study registered on one app, the arguments parsed and the command run,
// with one handling of usage errors and of library errors. Each main only
// says how it reports an error (docs/cluster.md for the MPI one).
#pragma once
#include <functional>
#include <string>

namespace traction::cli {

struct FrontEnd {
  std::string description;  ///< the app's one-line description (--help)
  /// Reports an error that ended the command (a library error, what()) and
  /// returns the exit code; default: "traction: error: MESSAGE" on stderr, 1.
  std::function<int(const std::string& message)> on_error;
};

/// Registers the commands (validate, describe, run, compare-engines, then the
/// self-registered ones by name), records the command line for the reports'
/// provenance, parses `argv` and runs the command. Returns the exit code
/// (usage_errors.hpp): 0, 1, 2 for a usage error (the message names the bad
/// token), or what the command set; --help and --version print and return 0.
int run_command_line(int argc, char** argv, const FrontEnd& front_end);

}  // namespace traction::cli
