// Where a result came from: the tool's version and git commit, the engines'
// versions, the build type, the date, the model's fingerprint and the command
// line. Written into every summary.json (run, discover), results.json,
// calibration.json, findings.json and report
// (docs/user-guide.md, "Provenance").
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "traction/model/model.hpp"

namespace traction::report {

/// "0.1.0" (the CMake project version).
const char* tool_version();
/// The git commit the build was configured from ("" when not built from a checkout).
const char* git_commit();
/// One line per item: version, commit, build type, engines' versions.
std::string version_text();

/// The command line recorded in outputs (set once by the `traction` command;
/// empty for a library call).
void set_command_line(const std::string& line);
const std::string& command_line();

/// {"tool", "version", "git_commit", "build_type", "engines": {...},
///  "date_utc", "command_line", "model_fingerprint" (when m is given)}.
nlohmann::ordered_json provenance_json(const Model* m = nullptr);

/// The same as a Markdown paragraph for reports.
std::string provenance_markdown(const Model* m = nullptr);

}  // namespace traction::report
