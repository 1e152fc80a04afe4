// The model file `traction discover --write-model` writes (docs/discovery.md):
// a derived model extending the base, with the named effects (and any
// recalibrated base parameters) applied, and a header comment saying what was
// named, with which values, intervals and bootstrap frequencies, and the RMSE
// before and after.
#pragma once
#include <string>
#include <vector>

#include "traction/analysis/discrepancy.hpp"

namespace traction::report {

struct DiscoveryModelInfo {
  std::string name;     ///< the new model's name
  std::string extends;  ///< what <extends model="..."/> names
  std::string data, engine, protocol, command_line;
};

/// The header comment's lines.
std::vector<std::string> discovery_model_comment(const DiscoveryResult& r, const DiscoveryModelInfo& info);

/// The derived model file: r.final_spec written against `base` (the spec
/// discover() started from). Throws std::invalid_argument when a named effect
/// changes something a derived model file cannot express.
std::string discovery_model_xml(const DiscoveryResult& r, const ModelSpec& base,
                                const DiscoveryModelInfo& info);

}  // namespace traction::report
