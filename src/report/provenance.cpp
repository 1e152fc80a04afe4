#include "report/provenance.hpp"

#include <algorithm>
#include <ctime>
#include <sstream>
#include <string>
#include <vector>

#include "traction/sim/backend.hpp"
#include "traction/sweep/sweep.hpp"

#ifndef TRACTION_VERSION_STRING
#define TRACTION_VERSION_STRING "unknown"
#endif
#include "traction_git_commit.h"  // generated at build time (cmake/GitCommit.cmake)
#ifndef TRACTION_BUILD_TYPE
#define TRACTION_BUILD_TYPE ""
#endif
#ifndef TRACTION_BULLET_VERSION
#define TRACTION_BULLET_VERSION ""
#endif
#ifndef TRACTION_ODE_VERSION
#define TRACTION_ODE_VERSION ""
#endif
#ifndef TRACTION_SIMBODY_VERSION
#define TRACTION_SIMBODY_VERSION ""
#endif

namespace traction::report {

namespace {
std::string& stored_command_line() {
  static std::string s;
  return s;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return b;
}
}  // namespace

const char* tool_version() { return TRACTION_VERSION_STRING; }
const char* git_commit() { return TRACTION_GIT_COMMIT; }

std::string version_text() {
  std::ostringstream o;
  o << "traction " << tool_version() << "\n";
  o << "git commit: " << (*git_commit() ? git_commit() : "(not built from a git checkout)") << "\n";
  o << "build type: " << (*TRACTION_BUILD_TYPE ? TRACTION_BUILD_TYPE : "(none)") << "\n";
  o << "bullet: " << (*TRACTION_BULLET_VERSION ? TRACTION_BULLET_VERSION : "(not built)") << "\n";
  o << "ode: " << (*TRACTION_ODE_VERSION ? TRACTION_ODE_VERSION : "(not built)") << "\n";
  o << "simbody: " << (*TRACTION_SIMBODY_VERSION ? TRACTION_SIMBODY_VERSION : "(not built)");
  // A module loaded on demand (docs/engines.md "Simbody"): where the registry
  // found it, or that it did not (once the registry is built).
  const auto has = [](const std::vector<std::string>& v) {
    return std::find(v.begin(), v.end(), "simbody") != v.end();
  };
  if (*TRACTION_SIMBODY_VERSION && has(registered_backends())) {
    if (!has(available_backends()))
      o << " (its module was not found; `--engine simbody` says where it looked)";
    else if (const std::string mod = backend_traits("simbody").module; !mod.empty())
      o << " (module " << mod << ", loaded on demand)";
  }
  return o.str();
}

void set_command_line(const std::string& line) { stored_command_line() = line; }
const std::string& command_line() { return stored_command_line(); }

nlohmann::ordered_json provenance_json(const Model* m) {
  nlohmann::ordered_json j;
  j["tool"] = "traction";
  j["version"] = tool_version();
  j["git_commit"] = git_commit();
  j["build_type"] = TRACTION_BUILD_TYPE;
  nlohmann::ordered_json e = nlohmann::ordered_json::object();
  if (*TRACTION_BULLET_VERSION) e["bullet"] = TRACTION_BULLET_VERSION;
  if (*TRACTION_ODE_VERSION) e["ode"] = TRACTION_ODE_VERSION;
  j["engines"] = e;
  j["date_utc"] = utc_now();
  j["command_line"] = command_line();
  if (m) j["model_fingerprint"] = model_fingerprint(*m);
  return j;
}

std::string provenance_markdown(const Model* m) {
  const auto j = provenance_json(m);
  std::ostringstream o;
  o << "traction " << tool_version();
  if (*git_commit()) o << " (git " << git_commit() << ")";
  o << ", "
    << (j["build_type"].get<std::string>().empty() ? "no build type" : j["build_type"].get<std::string>())
    << " build";
  for (auto it = j["engines"].begin(); it != j["engines"].end(); ++it)
    o << ", " << it.key() << " " << it.value().get<std::string>();
  o << "; run " << j["date_utc"].get<std::string>();
  if (m) o << "; model fingerprint `" << j["model_fingerprint"].get<std::string>() << "`";
  o << ".";
  if (!command_line().empty()) o << " Command: `" << command_line() << "`.";
  return o.str();
}

}  // namespace traction::report
