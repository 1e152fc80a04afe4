// Usage errors of the command line: one exit code (2) and a message that
// names the bad token, instead of CLI11's own codes and wording.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

namespace traction::cli {

constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;         ///< the command ran and failed (bad model, divergence, I/O)
constexpr int kExitUsage = 2;          ///< the command line is wrong
constexpr int kExitTrialsFailed = 3;   ///< sweep: finished, but some trials failed
constexpr int kExitInterrupted = 130;  ///< SIGINT/SIGTERM (sweep: resumable)

/// Levenshtein distance, for "did you mean".
std::size_t edit_distance(const std::string& a, const std::string& b);

/// The message for a parse error: "unknown command 'frobnicate'; did you mean
/// ...", "unknown option '--modle' for 'run'; did you mean '--model'?", "no
/// command given", or CLI11's own text for the others (which name the option).
std::string usage_error_message(const CLI::App& app, const CLI::ParseError& e, int argc, char** argv);

}  // namespace traction::cli
