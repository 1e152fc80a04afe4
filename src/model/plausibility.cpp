// The plausibility table (plausibility.hpp). The bounds are wide on purpose:
// an error means the value cannot describe a seated adult in a traction chair
// (or a numerically meaningful run of it); a warning means it is unusual for
// one. They are [chosen] values, documented in docs/model-file-reference.md.
#include "traction/model/plausibility.hpp"
#include "traction/model/units.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace traction {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kMmPerM = 1e-3;
using D = Dimension;
using Q = Quantity;

// clang-format off
const std::vector<PlausibleRange> kTable{
  {Q::position, "position", D::length, true, 0, 10.0, 0, 3.0,
   "a point, centre of mass, anchor or joint origin: the chair and the subject fit in a 2 m box"},
  {Q::anchor_shift, "anchor shift", D::length, true, 0, 100 * kMmPerM, 0, 30 * kMmPerM,
   "a centre of rotation moved out of its vertebra (a body is ~15 mm deep)"},
  {Q::body_mass, "body mass", D::mass, false, 1e-3, 500.0, 0.01, 200.0,
   "a vertebra weighs ~0.2 kg, a trunk ~30 kg; engines refuse masses near 0"},
  {Q::body_inertia, "moment of inertia", D::inertia, false, 1e-10, 100.0, 1e-8, 20.0,
   "a vertebra ~1e-4 kg.m2, a trunk ~1 kg.m2"},
  {Q::segment_size, "sensor depth or endplate height", D::length, false, 0.1 * kMmPerM, 100 * kMmPerM, 1 * kMmPerM,
   50 * kMmPerM, "cervical vertebral bodies are ~15 mm deep and ~14 mm high"},
  {Q::ligament_length, "ligament slack length", D::length, false, 0.1 * kMmPerM, 0.5, 1 * kMmPerM, 0.2,
   "neck ligaments are millimetres to centimetres long"},
  {Q::lin_stiffness, "linear stiffness", D::lin_stiffness, false, 0, 1e10, 0, 1e9,
   "discs ~50-1000 N/mm; range-of-motion limits default to 100 x that"},
  {Q::rot_stiffness, "rotational stiffness", D::rot_stiffness, false, 0, 1e7, 0, 1e6,
   "discs ~1-15 Nm/deg; range-of-motion limits default to 100 x that"},
  {Q::lin_damping, "linear damping", D::lin_damping, false, 0, 1e7, 0, 1e6, "discs ~1 N.s/mm"},
  {Q::rot_damping, "rotational damping", D::rot_damping, false, 0, 1e5, 0, 1e4, "discs ~0.03 Nm.s/deg"},
  {Q::lin_offset, "axial/shear rest position or range-of-motion bound", D::length, true, 0, 50 * kMmPerM, 0,
   20 * kMmPerM, "a disc moves a few millimetres"},
  {Q::rot_offset, "angular rest position or range-of-motion bound", D::angle, true, 0, 180 * kDeg, 0,
   90 * kDeg, "a segment rotates a few tens of degrees"},
  {Q::curve_moment, "curve moment", D::moment, true, 0, 1e4, 0, 500.0,
   "a cervical segment carries a few Nm"},
  {Q::time_step, "time step", D::time, false, 1e-6, 0.1, 1e-5, 0.02,
   "the seed's step is 1/360 s; below 1e-6 s a trial needs billions of steps"},
  {Q::protocol_time, "protocol time", D::time, false, 0, 3600.0, 0, 600.0,
   "the protocols last tens of seconds (ch3: 60 s ramp)"},
  {Q::rest_speed, "rest speed (m/s)", D::dimensionless, false, 1e-9, 1.0, 1e-7, 1e-2,
   "the settling threshold is 1e-5 m/s"},
  {Q::cycles, "cycles", D::dimensionless, false, 1, 1000, 1, 100, "intermittent traction repeats a few times"},
  {Q::traction_force, "traction force", D::force, false, 0, 2000.0, 0, 500.0,
   "clinical cervical traction pulls 50-300 N"},
  {Q::traction_angle, "traction angle", D::angle, true, 0, 90 * kDeg, 0, 60 * kDeg,
   "the devices work at 0-40 deg"},
  {Q::friction, "friction coefficient", D::dimensionless, false, 0, 10.0, 0, 2.0,
   "skin on upholstery ~0.3-1"},
  {Q::scale_factor, "scale factor", D::dimensionless, false, 1e-6, 1e6, 1e-3, 1e3,
   "a parameter study scales by a few times"},
};
// clang-format on

double display_factor(Dimension d) {
  if (d == Dimension::dimensionless) return 1.0;
  const ParsedQuantity q = parse_quantity(std::string("1 ") + display_unit(d), d);
  return q.error.empty() ? q.si : 1.0;
}

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// Built by appending: "[" + std::string(...) trips a false -Wrestrict in GCC 12.
std::string with_unit(const PlausibleRange& r, double si) {
  std::string s = num(si / display_factor(r.dim));
  if (r.dim != Dimension::dimensionless) s.append(" ").append(display_unit(r.dim));
  return s;
}

std::string interval(const PlausibleRange& r, double lo, double hi) {
  const double f = display_factor(r.dim);
  std::string s;
  s.append("[").append(num(r.magnitude ? -hi / f : lo / f)).append(", ").append(num(hi / f)).append("]");
  if (r.dim != Dimension::dimensionless) s.append(" ").append(display_unit(r.dim));
  return s;
}

std::string label(const PlausibleRange& r, const std::string& what) {
  if (what.empty()) return r.name;
  std::string s = what;
  s.append(" (").append(r.name).append(")");
  return s;
}

}  // namespace

const std::vector<PlausibleRange>& plausibility_table() { return kTable; }

const PlausibleRange& plausible_range(Quantity q) { return kTable.at(static_cast<std::size_t>(q)); }

std::string plausible_range_text(Quantity q) {
  const PlausibleRange& r = plausible_range(q);
  return interval(r, r.min, r.max);
}

std::string plausibility_error(Quantity q, double si, const std::string& what) {
  const PlausibleRange& r = plausible_range(q);
  const double v = r.magnitude ? std::abs(si) : si;
  if (std::isfinite(si) && v >= r.min && v <= r.max) return "";
  return label(r, what) + ": " + with_unit(r, si) + " is outside the accepted range " +
         interval(r, r.min, r.max) + " (" + r.why + ")";
}

std::string plausibility_warning(Quantity q, double si, const std::string& what) {
  const PlausibleRange& r = plausible_range(q);
  const double v = r.magnitude ? std::abs(si) : si;
  if (!std::isfinite(si) || v < r.min || v > r.max) return "";
  if (v >= r.warn_min && v <= r.warn_max) return "";
  return label(r, what) + ": " + with_unit(r, si) + " is unusual (usual range " +
         interval(r, r.warn_min, r.warn_max) + ", accepted " + interval(r, r.min, r.max) + ")";
}

bool check_plausible(Quantity q, double si, const SourceLoc& loc, const std::string& element,
                     const std::string& what, Diagnostics& out) {
  if (std::string e = plausibility_error(q, si, what); !e.empty()) {
    out.error(loc, element, e);
    return false;
  }
  if (std::string w = plausibility_warning(q, si, what); !w.empty()) out.warning(loc, element, w);
  return true;
}

}  // namespace traction
