// Disc heights from sensor points (docs/model-spec.md §3) and the summary measures (§7).
#include "traction/mechanics/sensors.hpp"

namespace traction {

std::vector<SidePair> disc_heights(const Model& m, const SimState& s) {
  std::vector<SidePair> h;
  h.reserve(m.sensors().size());
  for (const auto& sn : m.sensors()) {
    const Pose2& u = s.bodies[sn.upper].pose;
    const Pose2& l = s.bodies[sn.lower].pose;
    h.push_back(
        {(u.to_world(sn.ai) - l.to_world(sn.as)).norm(), (u.to_world(sn.pi) - l.to_world(sn.ps)).norm()});
  }
  return h;
}

SeparationSummary summarize(const Model& m, const std::vector<SidePair>& change) {
  SeparationSummary s;
  s.segments = change;
  for (std::size_t i = 0; i < change.size(); ++i) {
    const std::string& n = m.spec().sensors[i].name;
    s.names.push_back(n);
    s.c2c7 += change[i];
    if (n == "C23" || n == "C34") s.upper += change[i];
    if (n == "C45" || n == "C56" || n == "C67") s.lower += change[i];
  }
  return s;
}

}  // namespace traction
