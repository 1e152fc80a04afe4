#include "traction/mechanics/stability.hpp"

#include <cmath>

namespace traction {

LawBounds trial_span_bounds(const ForceLaw& law, bool rotational) {
  const double span = rotational ? kTrialSpanRad : kTrialSpanM;
  return law.bounds(-span, span);
}

bool explicit_stable(double k, double c, double w, double h, double margin) {
  if (!std::isfinite(k) || !std::isfinite(c)) return false;
  return h * c * w * margin < 2.0 && (h * h * k * w + 2.0 * h * c * w) * margin < 4.0;
}

}  // namespace traction
