// Disc-height sensors and separation measures (docs/model-spec.md §3, §7).
#pragma once
#include <string>
#include <vector>

#include "traction/mechanics/kinematics.hpp"
#include "traction/model/model.hpp"

namespace traction {

/// Anterior and posterior disc height (or change of height) of one segment, m.
struct SidePair {
  double anterior = 0.0;
  double posterior = 0.0;
  SidePair& operator+=(const SidePair& o) {
    anterior += o.anterior;
    posterior += o.posterior;
    return *this;
  }
};

/// Current disc heights of every sensor segment (the model's sensor order):
/// anterior = |AI - AS|, posterior = |PI - PS|, m.
std::vector<SidePair> disc_heights(const Model& m, const SimState& s);

/// The separation measures of docs/model-spec.md §7 from per-segment changes, m.
struct SeparationSummary {
  std::vector<std::string> names;  ///< "C23" ... "C67"
  std::vector<SidePair> segments;
  SidePair c2c7;   ///< sum of all segments
  SidePair upper;  ///< C23 + C34
  SidePair lower;  ///< C45 + C56 + C67
};
SeparationSummary summarize(const Model& m, const std::vector<SidePair>& change);

}  // namespace traction
