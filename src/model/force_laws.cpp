// The spine's force laws (docs/model-spec.md §4). Formulas, energies and sources are in
// include/traction/force_laws.hpp and docs/theory.md.
#include "traction/model/force_laws.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace traction {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// ---- argument checks: each names the law, the parameter and the value ----

std::string num(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

[[noreturn]] void fail(const char* law, const std::string& what) {
  throw std::invalid_argument(std::string(law) + ": " + what);
}

void require_finite(const char* law, const char* name, double v) {
  if (!std::isfinite(v)) fail(law, std::string(name) + " must be finite, got " + num(v));
}

void require_nonneg(const char* law, const char* name, double v) {
  require_finite(law, name, v);
  if (v < 0.0) fail(law, std::string(name) + " must be >= 0, got " + num(v));
}

void require_scales(const char* law, double k_scale, double c_scale) {
  require_nonneg(law, "stiffness scale", k_scale);
  require_nonneg(law, "damping scale", c_scale);
}

// ---- display in the seed's units (SI inside, mm/deg outside) ----

struct Units {
  double q, k, c, f;  // factors SI -> display
  const char *q_unit, *k_unit, *c_unit, *f_unit;
};

Units units(bool rotational) {
  if (rotational)
    return {kRadToDeg, 1.0 / kRadToDeg, 1.0 / kRadToDeg, 1.0, "deg", "Nm/deg", "Nm.s/deg", "Nm"};
  return {1e3, 1e-3, 1e-3, 1.0, "mm", "N/mm", "N.s/mm", "N"};
}

std::string show(double si, double factor, const char* unit) { return num(si * factor) + " " + unit; }

// Half of k (q - ref)^2: the energy of a linear side.
double half_k_sq(double k, double d) { return 0.5 * k * d * d; }

}  // namespace

// ============================== LinearLaw ===================================

LinearLaw::LinearLaw(double k_, double c_, double q0_) : k(k_), c(c_), q0(q0_) {
  require_nonneg("linear law", "stiffness k", k);
  require_nonneg("linear law", "damping c", c);
  require_finite("linear law", "rest position q0", q0);
}

LawEval LinearLaw::evaluate(double q, double qd) const {
  LawEval e;
  e.elastic = -k * (q - q0);
  e.force = e.elastic - c * qd;
  e.stiffness = k;
  e.damping = c;
  return e;
}

double LinearLaw::energy(double q) const { return half_k_sq(k, q - q0); }

std::string LinearLaw::describe(bool rotational) const {
  const Units u = units(rotational);
  return "linear: k " + show(k, u.k, u.k_unit) + ", c " + show(c, u.c, u.c_unit) + ", q0 " +
         show(q0, u.q, u.q_unit);
}

ForceLawPtr LinearLaw::scaled(double k_scale, double c_scale) const {
  require_scales("linear law", k_scale, c_scale);
  return std::make_shared<LinearLaw>(k * k_scale, c * c_scale, q0);
}

// ============================== BilinearLaw =================================

BilinearLaw::BilinearLaw(double k_pos_, double k_neg_, double c_, double q0_)
    : k_pos(k_pos_), k_neg(k_neg_), c(c_), q0(q0_) {
  require_nonneg("bilinear law", "stiffness k_pos (q > q0)", k_pos);
  require_nonneg("bilinear law", "stiffness k_neg (q <= q0)", k_neg);
  require_nonneg("bilinear law", "damping c", c);
  require_finite("bilinear law", "rest position q0", q0);
}

LawEval BilinearLaw::evaluate(double q, double qd) const {
  const double d = q - q0;
  const double k_side = d > 0.0 ? k_pos : k_neg;
  LawEval e;
  e.elastic = -k_side * d;
  e.force = e.elastic - c * qd;
  e.stiffness = k_side;
  e.damping = c;
  return e;
}

double BilinearLaw::energy(double q) const {
  const double d = q - q0;
  return half_k_sq(d > 0.0 ? k_pos : k_neg, d);
}

std::string BilinearLaw::describe(bool rotational) const {
  const Units u = units(rotational);
  return "bilinear: k+ " + show(k_pos, u.k, u.k_unit) + " (q > q0), k- " + show(k_neg, u.k, u.k_unit) +
         " (q <= q0), c " + show(c, u.c, u.c_unit) + ", q0 " + show(q0, u.q, u.q_unit);
}

ForceLawPtr BilinearLaw::scaled(double k_scale, double c_scale) const {
  require_scales("bilinear law", k_scale, c_scale);
  return std::make_shared<BilinearLaw>(k_pos * k_scale, k_neg * k_scale, c * c_scale, q0);
}

// ============================== CurveLaw ====================================
//
// M is linear on each segment i (between q_[i] and q_[i+1]) and the end
// segments continue beyond the table, so on segment i
//   M(q) = m_i + s_i (q - q_i),   s_i = (m_{i+1} - m_i) / (q_{i+1} - q_i)
//   integral_0^q M = e_i + m_i (q - q_i) + s_i (q - q_i)^2 / 2
// with e_i = integral_0^{q_i} M, exact (trapezoids are exact for linear M).

CurveLaw::CurveLaw(std::vector<double> q, std::vector<double> moment, double c_, double scale_, double q0_)
    : c(c_), scale(scale_), q0(q0_), q_(std::move(q)), m_(std::move(moment)) {
  const char* law = "curve law";
  if (!std::isfinite(q0)) fail(law, "rest angle q0 must be finite, got " + num(q0));
  if (q_.size() != m_.size())
    fail(law,
         "table has " + std::to_string(q_.size()) + " angles but " + std::to_string(m_.size()) + " moments");
  if (q_.size() < 2) fail(law, "table needs at least 2 points, got " + std::to_string(q_.size()));
  for (std::size_t i = 0; i < q_.size(); ++i) {
    const std::string at = " at point " + std::to_string(i);
    if (!std::isfinite(q_[i])) fail(law, "q must be finite" + at + ", got " + num(q_[i]));
    if (!std::isfinite(m_[i])) fail(law, "moment must be finite" + at + ", got " + num(m_[i]));
    if (i == 0) continue;
    if (!(q_[i] > q_[i - 1]))
      fail(law, "q must be strictly increasing" + at + ": " + num(q_[i - 1]) + " then " + num(q_[i]));
    if (m_[i] < m_[i - 1])
      fail(law, "moment must be non-decreasing in q (a restoring law)" + at + ": " + num(m_[i - 1]) +
                    " at q " + num(q_[i - 1]) + ", then " + num(m_[i]) + " at q " + num(q_[i]));
  }
  require_nonneg(law, "damping c", c);
  require_nonneg(law, "scale", scale);

  // M(0) = 0: the rest point is q = 0. Allow rounding in tabulated values.
  double m_max = 0.0;
  for (double m : m_) m_max = std::max(m_max, std::abs(m));
  const double m0 = this->moment(0.0);  // the parameter shadows moment()
  if (std::abs(m0) > 1e-9 * m_max + 1e-12)
    fail(law, "moment at q = 0 must be 0 (the rest point), got " + num(m0));

  // Cumulative integral from q_[0], then shifted so that it is 0 at q = 0.
  std::vector<double> from_first(q_.size(), 0.0);
  for (std::size_t i = 1; i < q_.size(); ++i)
    from_first[i] = from_first[i - 1] + 0.5 * (m_[i] + m_[i - 1]) * (q_[i] - q_[i - 1]);
  const std::size_t i0 = segment(0.0);
  const double d0 = 0.0 - q_[i0];
  const double s0 = (m_[i0 + 1] - m_[i0]) / (q_[i0 + 1] - q_[i0]);
  const double at_zero = from_first[i0] + m_[i0] * d0 + 0.5 * s0 * d0 * d0;
  e_.resize(q_.size());
  for (std::size_t i = 0; i < q_.size(); ++i) e_[i] = from_first[i] - at_zero;
  if (d0 == 0.0) e_[i0] = 0.0;  // 0 is a table point: keep E(0) exactly 0
}

std::size_t CurveLaw::segment(double q) const {
  // Last i with q_[i] <= q, clamped to the first and last segment (extrapolation).
  const auto it = std::upper_bound(q_.begin(), q_.end(), q);
  std::size_t i = it == q_.begin() ? 0 : static_cast<std::size_t>(it - q_.begin()) - 1;
  return std::min(i, q_.size() - 2);
}

double CurveLaw::moment(double q) const {
  const std::size_t i = segment(q);
  const double s = (m_[i + 1] - m_[i]) / (q_[i + 1] - q_[i]);
  return m_[i] + s * (q - q_[i]);
}

LawEval CurveLaw::evaluate(double q_abs, double qd) const {
  const double q = q_abs - q0;
  const std::size_t i = segment(q);
  const double s = (m_[i + 1] - m_[i]) / (q_[i + 1] - q_[i]);
  LawEval e;
  e.elastic = -scale * (m_[i] + s * (q - q_[i]));
  e.force = e.elastic - c * qd;
  e.stiffness = scale * s;  // at a table point: the slope of the segment above it
  e.damping = c;
  return e;
}

double CurveLaw::energy(double q_abs) const {
  const double q = q_abs - q0;
  const std::size_t i = segment(q);
  const double s = (m_[i + 1] - m_[i]) / (q_[i + 1] - q_[i]);
  const double d = q - q_[i];
  return scale * (e_[i] + m_[i] * d + 0.5 * s * d * d);
}

std::string CurveLaw::describe(bool rotational) const {
  const Units u = units(rotational);
  const std::size_t n = q_.size();
  const double s_lo = scale * (m_[1] - m_[0]) / (q_[1] - q_[0]);
  const double s_hi = scale * (m_[n - 1] - m_[n - 2]) / (q_[n - 1] - q_[n - 2]);
  return "curve: " + std::to_string(n) + " points, q " + show(q_.front(), u.q, u.q_unit) + " .. " +
         show(q_.back(), u.q, u.q_unit) + ", M " + show(m_.front(), u.f, u.f_unit) + " .. " +
         show(m_.back(), u.f, u.f_unit) + ", scale " + num(scale) + ", end stiffness " +
         show(s_lo, u.k, u.k_unit) + " / " + show(s_hi, u.k, u.k_unit) + " (scaled), c " +
         show(c, u.c, u.c_unit) + (q0 != 0.0 ? ", rest " + show(q0, u.q, u.q_unit) : std::string());
}

ForceLawPtr CurveLaw::scaled(double k_scale, double c_scale) const {
  require_scales("curve law", k_scale, c_scale);
  return std::make_shared<CurveLaw>(q_, m_, c * c_scale, scale * k_scale, q0);
}

// ============================== RangeLimit ==================================

RangeLimit::RangeLimit(double q_min_, double q_max_, double k_lo_, double k_hi_, double c_lo_, double c_hi_)
    : q_min(q_min_), q_max(q_max_), k_lo(k_lo_), k_hi(k_hi_), c_lo(c_lo_), c_hi(c_hi_) {
  const char* law = "range-of-motion limit";
  // Infinite bounds are allowed (no limit on that side); NaN is not.
  if (std::isnan(q_min)) fail(law, "q_min is NaN");
  if (std::isnan(q_max)) fail(law, "q_max is NaN");
  if (q_min > q_max) fail(law, "q_min must be <= q_max, got q_min " + num(q_min) + " > q_max " + num(q_max));
  require_nonneg(law, "stiffness k_lo (below q_min)", k_lo);
  require_nonneg(law, "stiffness k_hi (above q_max)", k_hi);
  require_nonneg(law, "damping c_lo (below q_min)", c_lo);
  require_nonneg(law, "damping c_hi (above q_max)", c_hi);
}

LawEval RangeLimit::evaluate(double q, double qd) const {
  LawEval e;
  if (q < q_min) {
    e.elastic = -k_lo * (q - q_min);
    e.stiffness = k_lo;
    e.damping = c_lo;
  } else if (q > q_max) {
    e.elastic = -k_hi * (q - q_max);
    e.stiffness = k_hi;
    e.damping = c_hi;
  } else {
    return e;
  }
  e.force = e.elastic - e.damping * qd;
  return e;
}

double RangeLimit::energy(double q) const {
  if (q < q_min) return half_k_sq(k_lo, q - q_min);
  if (q > q_max) return half_k_sq(k_hi, q - q_max);
  return 0.0;
}

std::string RangeLimit::describe(bool rotational) const {
  const Units u = units(rotational);
  return "rom-limit: [" + show(q_min, u.q, u.q_unit) + ", " + show(q_max, u.q, u.q_unit) + "], below k " +
         show(k_lo, u.k, u.k_unit) + " c " + show(c_lo, u.c, u.c_unit) + ", above k " +
         show(k_hi, u.k, u.k_unit) + " c " + show(c_hi, u.c, u.c_unit);
}

ForceLawPtr RangeLimit::scaled(double k_scale, double c_scale) const {
  require_scales("range-of-motion limit", k_scale, c_scale);
  return std::make_shared<RangeLimit>(q_min, q_max, k_lo * k_scale, k_hi * k_scale, c_lo * c_scale,
                                      c_hi * c_scale);
}

// ============================== SumLaw ======================================

SumLaw::SumLaw(std::vector<ForceLawPtr> parts) : parts_(std::move(parts)) {
  if (parts_.empty()) fail("sum law", "needs at least one part");
  for (std::size_t i = 0; i < parts_.size(); ++i)
    if (!parts_[i]) fail("sum law", "part " + std::to_string(i) + " is null");
}

LawEval SumLaw::evaluate(double q, double qd) const {
  LawEval e;
  for (const auto& p : parts_) e += p->evaluate(q, qd);
  return e;
}

double SumLaw::energy(double q) const {
  double e = 0.0;
  for (const auto& p : parts_) e += p->energy(q);
  return e;
}

std::string SumLaw::describe(bool rotational) const {
  std::string s;
  for (const auto& p : parts_) {
    if (!s.empty()) s += " + ";
    s += p->describe(rotational);
  }
  return s;
}

ForceLawPtr SumLaw::scaled(double k_scale, double c_scale) const {
  require_scales("sum law", k_scale, c_scale);
  std::vector<ForceLawPtr> parts;
  parts.reserve(parts_.size());
  for (const auto& p : parts_) parts.push_back(p->scaled(k_scale, c_scale));
  return std::make_shared<SumLaw>(std::move(parts));
}

// ============================== TensionOnlyLaw ==============================
//
// While taut the tension k (L - L0) + c Ld can be negative when the element
// shortens fast; it is clamped at 0, and there the force does not depend on
// Ld, so damping = -df/dLd = 0. The elastic part stays -k (L - L0) so that
// f_elastic = -dE/dL holds everywhere.

TensionOnlyLaw::TensionOnlyLaw(double k_, double c_, double slack_length) : k(k_), c(c_), L0(slack_length) {
  require_nonneg("tension-only law", "stiffness k", k);
  require_nonneg("tension-only law", "damping c", c);
  require_nonneg("tension-only law", "slack length L0", L0);
}

LawEval TensionOnlyLaw::evaluate(double L, double Ld) const {
  LawEval e;
  const double stretch = L - L0;
  if (stretch <= 0.0) return e;  // slack
  e.elastic = -k * stretch;
  e.stiffness = k;
  const double tension = k * stretch + c * Ld;
  if (tension > 0.0) {
    e.force = -tension;
    e.damping = c;
  } else {
    e.force = 0.0;  // a ligament never pushes
    e.damping = 0.0;
  }
  return e;
}

double TensionOnlyLaw::energy(double L) const {
  const double stretch = L - L0;
  return stretch > 0.0 ? half_k_sq(k, stretch) : 0.0;
}

std::string TensionOnlyLaw::describe(bool /*rotational: a line element is always a length*/) const {
  const Units u = units(false);
  return "tension-only: k " + show(k, u.k, u.k_unit) + ", c " + show(c, u.c, u.c_unit) +
         " (while taut), slack length " + show(L0, u.q, u.q_unit);
}

ForceLawPtr TensionOnlyLaw::scaled(double k_scale, double c_scale) const {
  require_scales("tension-only law", k_scale, c_scale);
  return std::make_shared<TensionOnlyLaw>(k * k_scale, c * c_scale, L0);
}

// ---- stiffness and damping bounds (ForceLaw::bounds) ----

LawBounds ForceLaw::bounds(double q_lo, double q_hi) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (!std::isfinite(q_lo) || !std::isfinite(q_hi)) return {kInf, kInf};
  LawBounds b;
  for (int i = 0; i <= 400; ++i) {
    const LawEval e = evaluate(q_lo + (q_hi - q_lo) * i / 400.0, 0.0);
    b.stiffness = std::max(b.stiffness, e.stiffness);
    b.damping = std::max(b.damping, e.damping);
  }
  return b;
}

LawBounds LinearLaw::bounds(double, double) const { return {std::max(0.0, k), std::max(0.0, c)}; }

LawBounds BilinearLaw::bounds(double q_lo, double q_hi) const {
  // k_neg applies at q <= q0, k_pos above.
  double k = 0.0;
  if (q_lo <= q0) k = std::max(k, k_neg);
  if (q_hi > q0) k = std::max(k, k_pos);
  return {k, std::max(0.0, c)};
}

LawBounds CurveLaw::bounds(double q_lo, double q_hi) const {
  // The segments the interval touches (the end ones extend to infinity).
  double k = 0.0;
  for (std::size_t i = segment(q_lo - q0), last = segment(q_hi - q0); i <= last; ++i)
    k = std::max(k, scale * (m_[i + 1] - m_[i]) / (q_[i + 1] - q_[i]));
  return {k, std::max(0.0, c)};
}

LawBounds RangeLimit::bounds(double q_lo, double q_hi) const {
  LawBounds b;
  if (q_lo < q_min) b = {std::max(b.stiffness, k_lo), std::max(b.damping, c_lo)};
  if (q_hi > q_max) b = {std::max(b.stiffness, k_hi), std::max(b.damping, c_hi)};
  return b;
}

LawBounds SumLaw::bounds(double q_lo, double q_hi) const {
  LawBounds b;
  for (const auto& p : parts_) {
    const LawBounds e = p->bounds(q_lo, q_hi);
    b.stiffness += e.stiffness;
    b.damping += e.damping;
  }
  return b;
}

LawBounds TensionOnlyLaw::bounds(double q_lo, double q_hi) const {
  (void)q_lo;
  if (!(q_hi > L0)) return {};  // slack over the whole interval
  return {std::max(0.0, k), std::max(0.0, c)};
}

}  // namespace traction
