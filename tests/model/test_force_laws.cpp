// Force laws (include/traction/force_laws.hpp) against closed forms, finite
// differences and numerical quadrature.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "traction/model/force_laws.hpp"
#include "traction/model/units.hpp"

namespace traction {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kMmPerM = 1e-3;

// ---- finite-difference checks shared by every law ----

// -d f_elastic / dq by central difference.
double fd_stiffness(const ForceLaw& law, double q, double h) {
  return -(law.evaluate(q + h, 0.0).elastic - law.evaluate(q - h, 0.0).elastic) / (2 * h);
}
// -dE/dq by central difference.
double fd_energy_force(const ForceLaw& law, double q, double h) {
  return -(law.energy(q + h) - law.energy(q - h)) / (2 * h);
}
// -df/dqd by central difference.
double fd_damping(const ForceLaw& law, double q, double qd, double h) {
  return -(law.evaluate(q, qd + h).force - law.evaluate(q, qd - h).force) / (2 * h);
}

// Checks tangent stiffness, energy and damping at (q, qd) against finite
// differences. `h` must keep q +- h on one smooth piece of the law.
void expect_consistent(const ForceLaw& law, double q, double qd, double h) {
  SCOPED_TRACE(law.kind() + " at q = " + std::to_string(q) + ", qd = " + std::to_string(qd));
  const LawEval e = law.evaluate(q, qd);
  const double k_fd = fd_stiffness(law, q, h);
  EXPECT_NEAR(e.stiffness, k_fd, 1e-6 * (std::abs(k_fd) + 1.0));
  const double f_fd = fd_energy_force(law, q, h);
  EXPECT_NEAR(e.elastic, f_fd, 1e-6 * (std::abs(f_fd) + 1e-3));
  // Rates of a few mm/s or deg/s; the step is relative to the rate scale.
  const double c_fd = fd_damping(law, q, qd, 1e-6);
  EXPECT_NEAR(e.damping, c_fd, 1e-5 * (std::abs(c_fd) + 1.0));
  // The elastic part depends on q only.
  EXPECT_DOUBLE_EQ(e.elastic, law.evaluate(q, 0.0).elastic);
  EXPECT_GE(e.stiffness, 0.0);
  EXPECT_GE(law.energy(q), 0.0);
}

// ============================== LinearLaw ===================================

TEST(LinearLaw, ClosedFormHandValues) {
  const LinearLaw law(1000.0, 10.0, 0.1);
  // f = -1000 (0.3 - 0.1) - 10 * 2 = -220
  LawEval e = law.evaluate(0.3, 2.0);
  EXPECT_DOUBLE_EQ(e.force, -220.0);
  EXPECT_DOUBLE_EQ(e.elastic, -200.0);
  EXPECT_DOUBLE_EQ(e.stiffness, 1000.0);
  EXPECT_DOUBLE_EQ(e.damping, 10.0);
  // Below the rest point the spring pushes up: f = -1000 (-0.2 - 0.1) - 10 (-1) = 310
  e = law.evaluate(-0.2, -1.0);
  EXPECT_DOUBLE_EQ(e.force, 310.0);
  EXPECT_DOUBLE_EQ(law.energy(0.3), 0.5 * 1000.0 * 0.04);
  EXPECT_DOUBLE_EQ(law.energy(-0.2), 0.5 * 1000.0 * 0.09);
  EXPECT_DOUBLE_EQ(law.energy(0.1), 0.0);
  EXPECT_DOUBLE_EQ(law.evaluate(0.1, 0.0).force, 0.0);
}

TEST(LinearLaw, SeedDiscValuesBothSides) {
  // Seed T4 C23: 63.5 N/mm, 1.0 N.s/mm.
  const LinearLaw law(63.5e3, 1.0e3, 0.0);
  for (double q_mm : {-0.7, -0.2, 0.3, 1.1}) {
    for (double qd : {-0.01, 0.0, 0.02}) {
      const LawEval e = law.evaluate(q_mm * kMmPerM, qd);
      EXPECT_NEAR(e.force, -63.5 * q_mm - 1.0e3 * qd, 1e-12);
      expect_consistent(law, q_mm * kMmPerM, qd, 1e-6 * kMmPerM);
    }
  }
}

TEST(LinearLaw, RotationalConsistency) {
  const LinearLaw law(1.5 / kDeg, 0.026 / kDeg, 2.0 * kDeg);
  for (double q_deg : {-8.0, -1.0, 2.0, 3.5, 9.0}) expect_consistent(law, q_deg * kDeg, 0.05, 1e-6);
  EXPECT_DOUBLE_EQ(law.energy(2.0 * kDeg), 0.0);
}

TEST(LinearLaw, InvalidArgumentsThrow) {
  EXPECT_THROW(LinearLaw(-1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(LinearLaw(1.0, -0.5), std::invalid_argument);
  EXPECT_THROW(LinearLaw(std::nan(""), 0.0), std::invalid_argument);
  EXPECT_THROW(LinearLaw(1.0, 0.0, std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_NO_THROW(LinearLaw(0.0, 0.0));
  try {
    LinearLaw(-637.5, 1.0);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& ex) {
    const std::string msg = ex.what();
    EXPECT_NE(msg.find("stiffness"), std::string::npos) << msg;
    EXPECT_NE(msg.find("-637.5"), std::string::npos) << msg;
  }
}

// ============================== BilinearLaw =================================

TEST(BilinearLaw, ClosedFormBothSides) {
  // Seed T11 C23 axial: tension 63.5 N/mm, compression 637.5 N/mm.
  const BilinearLaw law(63.5e3, 637.5e3, 1.0e3, 0.0);
  LawEval e = law.evaluate(0.5 * kMmPerM, 0.0);
  EXPECT_NEAR(e.force, -31.75, 1e-12);
  EXPECT_DOUBLE_EQ(e.stiffness, 63.5e3);
  e = law.evaluate(-0.5 * kMmPerM, 0.0);
  EXPECT_NEAR(e.force, 318.75, 1e-12);
  EXPECT_DOUBLE_EQ(e.stiffness, 637.5e3);
  e = law.evaluate(-0.5 * kMmPerM, 0.01);
  EXPECT_NEAR(e.force, 318.75 - 10.0, 1e-12);
  EXPECT_DOUBLE_EQ(e.damping, 1.0e3);
  EXPECT_NEAR(law.energy(0.5 * kMmPerM), 0.5 * 63.5e3 * 0.25e-6, 1e-15);
  EXPECT_NEAR(law.energy(-0.5 * kMmPerM), 0.5 * 637.5e3 * 0.25e-6, 1e-15);
}

TEST(BilinearLaw, RestPointConventionAndOffset) {
  const BilinearLaw law(2.0, 5.0, 0.0, 0.3);
  // At q0: no force, no energy, the k_neg side (q <= q0).
  EXPECT_DOUBLE_EQ(law.evaluate(0.3, 0.0).force, 0.0);
  EXPECT_DOUBLE_EQ(law.energy(0.3), 0.0);
  EXPECT_DOUBLE_EQ(law.evaluate(0.3, 0.0).stiffness, 5.0);
  EXPECT_DOUBLE_EQ(law.evaluate(0.5, 0.0).force, -0.4);
  EXPECT_DOUBLE_EQ(law.evaluate(0.1, 0.0).force, 1.0);
  // Energy is continuous at q0.
  EXPECT_NEAR(law.energy(0.3 + 1e-9), 0.0, 1e-17);
  EXPECT_NEAR(law.energy(0.3 - 1e-9), 0.0, 1e-17);
}

TEST(BilinearLaw, FiniteDifferencesBothSides) {
  const BilinearLaw shear(62e3, 50e3, 1.0e3, 0.0);
  for (double q_mm : {-1.4, -0.3, -0.01, 0.01, 0.4, 1.5})
    for (double qd : {-0.003, 0.004}) expect_consistent(shear, q_mm * kMmPerM, qd, 1e-6 * kMmPerM);
}

TEST(BilinearLaw, InvalidArgumentsThrow) {
  EXPECT_THROW(BilinearLaw(-1.0, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(BilinearLaw(1.0, -1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(BilinearLaw(1.0, 1.0, -1.0), std::invalid_argument);
  EXPECT_THROW(BilinearLaw(1.0, 1.0, 0.0, std::nan("")), std::invalid_argument);
}

// ============================== CurveLaw ====================================

// A hand-checkable table: slopes 4, 1, 2, 3 on the four segments.
CurveLaw hand_curve() { return CurveLaw({-2, -1, 0, 1, 3}, {-5, -1, 0, 2, 8}, 0.5, 2.0); }

TEST(CurveLaw, InterpolatesAndExtrapolates) {
  const CurveLaw law = hand_curve();
  // Table points exactly.
  EXPECT_DOUBLE_EQ(law.moment(-2), -5);
  EXPECT_DOUBLE_EQ(law.moment(-1), -1);
  EXPECT_DOUBLE_EQ(law.moment(0), 0);
  EXPECT_DOUBLE_EQ(law.moment(1), 2);
  EXPECT_DOUBLE_EQ(law.moment(3), 8);
  // Between points.
  EXPECT_DOUBLE_EQ(law.moment(0.5), 1);
  EXPECT_DOUBLE_EQ(law.moment(2), 5);
  EXPECT_DOUBLE_EQ(law.moment(-1.5), -3);
  // Beyond the ends with the end slopes (3 above, 4 below).
  EXPECT_DOUBLE_EQ(law.moment(4), 11);
  EXPECT_DOUBLE_EQ(law.moment(-3), -9);
  EXPECT_DOUBLE_EQ(law.moment(10), 29);
  // Force = -scale M - c qd.
  LawEval e = law.evaluate(0.5, 1.0);
  EXPECT_DOUBLE_EQ(e.force, -2.0 * 1.0 - 0.5);
  EXPECT_DOUBLE_EQ(e.elastic, -2.0);
  EXPECT_DOUBLE_EQ(e.stiffness, 2.0 * 2.0);
  EXPECT_DOUBLE_EQ(e.damping, 0.5);
  e = law.evaluate(-3.0, -2.0);
  EXPECT_DOUBLE_EQ(e.force, 18.0 + 1.0);
  EXPECT_DOUBLE_EQ(e.stiffness, 2.0 * 4.0);
  EXPECT_DOUBLE_EQ(law.evaluate(4.0, 0.0).stiffness, 2.0 * 3.0);
}

TEST(CurveLaw, EnergyHandValues) {
  const CurveLaw law = hand_curve();
  EXPECT_DOUBLE_EQ(law.energy(0.0), 0.0);
  // scale * integral_0^q M
  EXPECT_NEAR(law.energy(0.5), 2.0 * 0.25, 1e-14);
  EXPECT_NEAR(law.energy(1.0), 2.0 * 1.0, 1e-14);
  EXPECT_NEAR(law.energy(3.0), 2.0 * 11.0, 1e-13);
  EXPECT_NEAR(law.energy(4.0), 2.0 * 20.5, 1e-13);  // extrapolated segment
  EXPECT_NEAR(law.energy(-1.0), 2.0 * 0.5, 1e-14);
  EXPECT_NEAR(law.energy(-2.0), 2.0 * 3.5, 1e-13);
  EXPECT_NEAR(law.energy(-3.0), 2.0 * 10.5, 1e-13);  // extrapolated segment
}

TEST(CurveLaw, RestAngleShiftsTheTableHandValues) {
  // f = -scale M(q - q0) - c qd, E = scale * integral_0^(q - q0) M: the hand
  // curve's values, moved to q0 = 0.25 (a lordotic rest angle).
  const CurveLaw base = hand_curve();
  const CurveLaw law(base.q_table(), base.m_table(), base.c, base.scale, 0.25);
  EXPECT_EQ(law.q0, 0.25);
  EXPECT_DOUBLE_EQ(law.evaluate(0.25, 0.0).force, 0.0);  // at rest
  EXPECT_DOUBLE_EQ(law.evaluate(0.75, 1.0).force, -2.0 * 1.0 - 0.5);
  EXPECT_DOUBLE_EQ(law.evaluate(0.75, 0.0).stiffness, 2.0 * 2.0);
  EXPECT_DOUBLE_EQ(law.evaluate(-2.75, 0.0).force, 18.0);  // extrapolated below
  EXPECT_DOUBLE_EQ(law.energy(0.25), 0.0);
  EXPECT_NEAR(law.energy(1.25), 2.0 * 1.0, 1e-14);
  EXPECT_NEAR(law.energy(-0.75), 2.0 * 0.5, 1e-14);
  // The stiffness bound of an interval is the base's over the shifted interval.
  EXPECT_DOUBLE_EQ(law.bounds(3.25, 4.25).stiffness, base.bounds(3.0, 4.0).stiffness);
  EXPECT_DOUBLE_EQ(law.bounds(-0.75, 0.25).stiffness, base.bounds(-1.0, 0.0).stiffness);
  // Scaling keeps the rest angle.
  const auto sc = std::dynamic_pointer_cast<const CurveLaw>(law.scaled(3.0, 1.0));
  ASSERT_TRUE(sc);
  EXPECT_EQ(sc->q0, 0.25);
  EXPECT_DOUBLE_EQ(sc->evaluate(0.75, 0.0).force, -3.0 * 2.0 * 1.0);
  EXPECT_THROW(CurveLaw(base.q_table(), base.m_table(), 0.0, 1.0, std::nan("")), std::invalid_argument);
}

// Composite trapezoid with n intervals of scale * M from 0 to q.
double quadrature(const CurveLaw& law, double q, int n) {
  const double h = q / n;
  double s = 0.5 * (law.moment(0.0) + law.moment(q));
  for (int i = 1; i < n; ++i) s += law.moment(i * h);
  return law.scale * s * h;
}

// Spec §4: M(|θ|) = M_R (exp(β|θ|/θ_R) - 1) / (exp(β) - 1), β = 2, tabulated
// at 0.5° from the flexion range to the extension range.
CurveLaw spec_curve(double flex_deg, double ext_deg, double m_r, double c, double scale) {
  std::vector<double> q, m;
  const double beta = 2.0;
  for (double t = -flex_deg; t <= ext_deg + 1e-9; t += 0.5) {
    const double range = t < 0 ? flex_deg : ext_deg;
    const double mag = m_r * (std::exp(beta * std::abs(t) / range) - 1.0) / (std::exp(beta) - 1.0);
    q.push_back(t * kDeg);
    m.push_back(t < 0 ? -mag : mag);
  }
  return CurveLaw(q, m, c, scale);
}

TEST(CurveLaw, EnergyEqualsFineQuadrature) {
  // Seed T10 C23 ranges, M_R = 6 Nm, rotational scale 10 (seed §5.2.3).
  const CurveLaw law = spec_curve(5.5, 4.5, 6.0, 0.026 / kDeg, 10.0);
  ASSERT_EQ(law.q_table().size(), 21u);
  for (double q_deg : {-7.3, -5.5, -4.2, -0.25, 0.1, 1.0, 3.7, 4.5, 6.0}) {
    SCOPED_TRACE("q = " + std::to_string(q_deg) + " deg");
    const double q = q_deg * kDeg;
    const double ref = quadrature(law, q, 200000);
    EXPECT_NEAR(law.energy(q), ref, 1e-8 * std::abs(ref) + 1e-14);
  }
}

TEST(CurveLaw, SpecCurveEndValuesAndConsistency) {
  const CurveLaw law = spec_curve(5.5, 4.5, 6.0, 0.026 / kDeg, 10.0);
  EXPECT_NEAR(law.moment(-5.5 * kDeg), -6.0, 1e-12);
  EXPECT_NEAR(law.moment(4.5 * kDeg), 6.0, 1e-12);
  EXPECT_NEAR(law.evaluate(4.5 * kDeg, 0.0).elastic, -60.0, 1e-11);
  // Points away from the 0.5° table points (FD step 1e-7 rad << 0.5°).
  for (double q_deg : {-6.3, -5.2, -2.25, -0.1, 0.3, 2.2, 4.4, 5.1})
    for (double qd : {-0.1, 0.2}) expect_consistent(law, q_deg * kDeg, qd, 1e-7);
  EXPECT_DOUBLE_EQ(law.energy(0.0), 0.0);
  EXPECT_DOUBLE_EQ(law.evaluate(0.0, 0.0).force, 0.0);
  // Stiffening: the tangent grows with |q|.
  EXPECT_GT(law.evaluate(4.2 * kDeg, 0).stiffness, law.evaluate(1.2 * kDeg, 0).stiffness);
  EXPECT_GT(law.evaluate(-5.2 * kDeg, 0).stiffness, law.evaluate(-1.2 * kDeg, 0).stiffness);
}

TEST(CurveLaw, ZeroBetweenTablePoints) {
  // 0 lies inside the first segment (slope 2): M(0) = -3 + 2 * 1.5 = 0.
  const CurveLaw law({-1.5, 0.5, 2.0}, {-3.0, 1.0, 4.0}, 0.0, 1.0);
  EXPECT_NEAR(law.energy(0.0), 0.0, 1e-15);
  EXPECT_NEAR(law.energy(0.5), 0.5 * 2.0 * 0.25, 1e-14);  // triangle under slope 2
  for (double q : {-2.5, -1.0, 0.3, 1.2, 3.0}) {
    const double ref = quadrature(law, q, 100000);
    EXPECT_NEAR(law.energy(q), ref, 1e-8 * std::abs(ref) + 1e-14);
    expect_consistent(law, q, 0.0, 1e-6);
  }
  // 0 beyond the table, reached by extrapolation.
  const CurveLaw ext({1.0, 2.0, 3.0}, {1.0, 2.0, 4.0}, 0.0, 1.0);
  EXPECT_NEAR(ext.energy(0.0), 0.0, 1e-15);
  EXPECT_NEAR(ext.energy(2.0), 2.0, 1e-14);
  EXPECT_NEAR(ext.energy(3.0), 5.0, 1e-14);
}

TEST(CurveLaw, InvalidArgumentsThrow) {
  // Not strictly increasing q.
  EXPECT_THROW(CurveLaw({-1, 0, 0, 1}, {-1, 0, 0, 1}, 0.0), std::invalid_argument);
  EXPECT_THROW(CurveLaw({1, 0, -1}, {1, 0, -1}, 0.0), std::invalid_argument);
  // Moment decreasing somewhere (not a restoring law).
  EXPECT_THROW(CurveLaw({-1, 0, 1, 2}, {-1, 0, 2, 1.5}, 0.0), std::invalid_argument);
  // M(0) != 0.
  EXPECT_THROW(CurveLaw({-1, 0, 1}, {-1, 0.2, 1}, 0.0), std::invalid_argument);
  // Sizes and counts.
  EXPECT_THROW(CurveLaw({-1, 0, 1}, {-1, 0}, 0.0), std::invalid_argument);
  EXPECT_THROW(CurveLaw({0}, {0}, 0.0), std::invalid_argument);
  EXPECT_THROW(CurveLaw({}, {}, 0.0), std::invalid_argument);
  // Damping, scale, non-finite entries.
  EXPECT_THROW(CurveLaw({-1, 0, 1}, {-1, 0, 1}, -0.1), std::invalid_argument);
  EXPECT_THROW(CurveLaw({-1, 0, 1}, {-1, 0, 1}, 0.0, -10.0), std::invalid_argument);
  EXPECT_THROW(CurveLaw({-1, 0, std::nan("")}, {-1, 0, 1}, 0.0), std::invalid_argument);
  EXPECT_NO_THROW(CurveLaw({-1, 0, 1}, {-1, 0, 1}, 0.0));
  try {
    CurveLaw({-1, 0, 1, 2}, {-1, 0, 2, 1.5}, 0.0);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& ex) {
    EXPECT_NE(std::string(ex.what()).find("non-decreasing"), std::string::npos) << ex.what();
  }
}

// ============================== RangeLimit ==================================

TEST(RangeLimit, ZeroInside) {
  const RangeLimit lim(-5.5 * kDeg, 4.5 * kDeg, 100.0, 200.0, 1.5, 2.5);
  for (double q_deg : {-5.5, -3.0, 0.0, 2.0, 4.5}) {
    for (double qd : {-1.0, 0.0, 3.0}) {
      const LawEval e = lim.evaluate(q_deg * kDeg, qd);
      EXPECT_EQ(e.force, 0.0);
      EXPECT_EQ(e.elastic, 0.0);
      EXPECT_EQ(e.stiffness, 0.0);
      EXPECT_EQ(e.damping, 0.0);
    }
    EXPECT_EQ(lim.energy(q_deg * kDeg), 0.0);
  }
}

TEST(RangeLimit, ClosedFormOutside) {
  const RangeLimit lim(-1.0, 2.0, 100.0, 300.0, 4.0, 6.0);
  LawEval e = lim.evaluate(-1.5, -0.5);  // below: 100 * 0.5 + 4 * 0.5
  EXPECT_DOUBLE_EQ(e.force, 52.0);
  EXPECT_DOUBLE_EQ(e.elastic, 50.0);
  EXPECT_DOUBLE_EQ(e.stiffness, 100.0);
  EXPECT_DOUBLE_EQ(e.damping, 4.0);
  e = lim.evaluate(2.25, 1.0);  // above: -300 * 0.25 - 6
  EXPECT_DOUBLE_EQ(e.force, -81.0);
  EXPECT_DOUBLE_EQ(e.stiffness, 300.0);
  EXPECT_DOUBLE_EQ(e.damping, 6.0);
  EXPECT_DOUBLE_EQ(lim.energy(-1.5), 0.5 * 100.0 * 0.25);
  EXPECT_DOUBLE_EQ(lim.energy(2.25), 0.5 * 300.0 * 0.0625);
  for (double q : {-3.0, -1.2, 2.1, 4.0})
    for (double qd : {-0.2, 0.7}) expect_consistent(lim, q, qd, 1e-6);
}

TEST(RangeLimit, DegenerateAndOpenRanges) {
  // Seed T15: extension ROM 0 -> q_max = 0, allowed; q_min == q_max allowed.
  const RangeLimit t15(-4.5 * kDeg, 0.0, 1.0, 1.0, 0.0, 0.0);
  EXPECT_LT(t15.evaluate(0.01, 0.0).force, 0.0);
  const RangeLimit point(0.0, 0.0, 10.0, 20.0, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(point.evaluate(0.1, 0.0).force, -2.0);
  EXPECT_DOUBLE_EQ(point.evaluate(-0.1, 0.0).force, 1.0);
  // An open side never acts.
  const double inf = std::numeric_limits<double>::infinity();
  const RangeLimit upper_only(-inf, 1.0, 10.0, 10.0, 1.0, 1.0);
  EXPECT_EQ(upper_only.evaluate(-1e6, -5.0).force, 0.0);
  EXPECT_EQ(upper_only.energy(-1e6), 0.0);
  EXPECT_DOUBLE_EQ(upper_only.evaluate(2.0, 0.0).force, -10.0);
}

TEST(RangeLimit, InvalidArgumentsThrow) {
  EXPECT_THROW(RangeLimit(1.0, -1.0, 1, 1, 1, 1), std::invalid_argument);
  EXPECT_THROW(RangeLimit(-1.0, 1.0, -1, 1, 1, 1), std::invalid_argument);
  EXPECT_THROW(RangeLimit(-1.0, 1.0, 1, -1, 1, 1), std::invalid_argument);
  EXPECT_THROW(RangeLimit(-1.0, 1.0, 1, 1, -1, 1), std::invalid_argument);
  EXPECT_THROW(RangeLimit(-1.0, 1.0, 1, 1, 1, -1), std::invalid_argument);
  EXPECT_THROW(RangeLimit(std::nan(""), 1.0, 1, 1, 1, 1), std::invalid_argument);
  try {
    RangeLimit(0.2, 0.1, 1, 1, 1, 1);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& ex) {
    EXPECT_NE(std::string(ex.what()).find("q_min"), std::string::npos) << ex.what();
  }
}

// ============================== SumLaw ======================================

TEST(SumLaw, AddsPartsAndScales) {
  auto lin = std::make_shared<LinearLaw>(68e3, 1e3, 0.0);
  auto rom = std::make_shared<RangeLimit>(-0.7 * kMmPerM, 1.1 * kMmPerM, 100 * 68e3, 100 * 68e3, 1e3, 1e3);
  const SumLaw sum({lin, rom});
  // Inside the range: the linear law alone.
  LawEval e = sum.evaluate(0.5 * kMmPerM, 0.01);
  EXPECT_NEAR(e.force, -68e3 * 0.5e-3 - 10.0, 1e-10);
  // Beyond: both, 68 N/mm * 1.3 mm + 6800 N/mm * 0.2 mm + 2 * 1 N.s/mm * 10 mm/s.
  e = sum.evaluate(1.3 * kMmPerM, 0.01);
  EXPECT_NEAR(e.force, -(68.0 * 1.3 + 6800.0 * 0.2 + 20.0), 1e-9);
  EXPECT_NEAR(e.stiffness, 101 * 68e3, 1e-6);
  EXPECT_NEAR(e.damping, 2e3, 1e-9);
  EXPECT_NEAR(sum.energy(1.3 * kMmPerM), lin->energy(1.3 * kMmPerM) + rom->energy(1.3 * kMmPerM), 1e-15);
  EXPECT_GT(rom->energy(1.3 * kMmPerM), 0.0);
  for (double q_mm : {-1.0, -0.3, 0.6, 1.5}) expect_consistent(sum, q_mm * kMmPerM, -0.002, 1e-6 * kMmPerM);
  EXPECT_EQ(sum.energy(0.0), 0.0);

  const ForceLawPtr s2 = sum.scaled(2.0, 3.0);
  const LawEval e2 = s2->evaluate(1.3 * kMmPerM, 0.01);
  EXPECT_NEAR(e2.stiffness, 2.0 * 101 * 68e3, 1e-6);
  EXPECT_NEAR(e2.damping, 3.0 * 2e3, 1e-9);
  EXPECT_EQ(s2->kind(), "sum");
  const std::string d = sum.describe(false);
  EXPECT_NE(d.find("linear"), std::string::npos) << d;
  EXPECT_NE(d.find("rom-limit"), std::string::npos) << d;
}

TEST(SumLaw, InvalidArgumentsThrow) {
  EXPECT_THROW(SumLaw({}), std::invalid_argument);
  EXPECT_THROW(SumLaw({std::make_shared<LinearLaw>(1.0, 0.0), nullptr}), std::invalid_argument);
}

// ============================== TensionOnlyLaw ==============================

TEST(TensionOnlyLaw, SlackDoesNothing) {
  const TensionOnlyLaw lig(91.74e3 * 0.75, 1e3, 0.012);
  for (double L : {0.0, 0.005, 0.0119, 0.012}) {
    for (double Ld : {-0.1, 0.0, 0.1}) {
      const LawEval e = lig.evaluate(L, Ld);
      EXPECT_EQ(e.force, 0.0);
      EXPECT_EQ(e.elastic, 0.0);
      EXPECT_EQ(e.stiffness, 0.0);
      EXPECT_EQ(e.damping, 0.0);
    }
    EXPECT_EQ(lig.energy(L), 0.0);
  }
}

TEST(TensionOnlyLaw, ClosedFormWhileTaut) {
  const TensionOnlyLaw lig(80e3, 1e3, 0.010);
  // 0.5 mm stretch, lengthening at 2 mm/s: T = 40 + 2 = 42 N, force on L = -42.
  LawEval e = lig.evaluate(0.0105, 0.002);
  EXPECT_NEAR(e.force, -42.0, 1e-10);
  EXPECT_NEAR(e.elastic, -40.0, 1e-10);
  EXPECT_DOUBLE_EQ(e.stiffness, 80e3);
  EXPECT_DOUBLE_EQ(e.damping, 1e3);
  // Shortening slowly while taut: T = 40 - 10 = 30 N.
  e = lig.evaluate(0.0105, -0.010);
  EXPECT_NEAR(e.force, -30.0, 1e-10);
  EXPECT_NEAR(lig.energy(0.0105), 0.5 * 80e3 * 0.25e-6, 1e-15);
  for (double L_mm : {10.2, 10.9, 12.0})
    for (double Ld : {-0.001, 0.0, 0.003}) expect_consistent(lig, L_mm * kMmPerM, Ld, 1e-6 * kMmPerM);
}

TEST(TensionOnlyLaw, NeverPushesEvenWhenShorteningFast) {
  const TensionOnlyLaw lig(68.8e3, 1e3, 0.010);
  // 0.1 mm stretch (6.88 N) shortening at 20 mm/s (-20 N of damping): clamped.
  const LawEval e = lig.evaluate(0.0101, -0.020);
  EXPECT_EQ(e.force, 0.0);
  EXPECT_EQ(e.damping, 0.0);             // clamped: the force does not depend on Ld
  EXPECT_NEAR(e.elastic, -6.88, 1e-10);  // the elastic part still follows E
  EXPECT_NEAR(fd_damping(lig, 0.0101, -0.020, 1e-6), 0.0, 1e-9);
  // Sweep: the force on L is never positive.
  for (double L_mm = 8.0; L_mm <= 12.0; L_mm += 0.05)
    for (double Ld = -0.5; Ld <= 0.5; Ld += 0.01)
      ASSERT_LE(lig.evaluate(L_mm * kMmPerM, Ld).force, 0.0) << "L " << L_mm << " mm, Ld " << Ld;
}

TEST(TensionOnlyLaw, InvalidArgumentsThrow) {
  EXPECT_THROW(TensionOnlyLaw(-1.0, 0.0, 0.01), std::invalid_argument);
  EXPECT_THROW(TensionOnlyLaw(1.0, -1.0, 0.01), std::invalid_argument);
  EXPECT_THROW(TensionOnlyLaw(1.0, 0.0, -0.01), std::invalid_argument);
  EXPECT_THROW(TensionOnlyLaw(1.0, 0.0, std::nan("")), std::invalid_argument);
}

// ============================== scaled() ====================================

TEST(Scaled, EveryLawScalesStiffnessAndDamping) {
  const double ks = 0.75, cs = 2.0;
  auto check = [&](const ForceLaw& law, double q, double qd) {
    SCOPED_TRACE(law.kind());
    const ForceLawPtr s = law.scaled(ks, cs);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->kind(), law.kind());
    const LawEval a = law.evaluate(q, qd), b = s->evaluate(q, qd);
    EXPECT_NE(a.stiffness, 0.0);  // the check must see something to scale
    EXPECT_NE(a.damping, 0.0);
    EXPECT_NEAR(b.stiffness, ks * a.stiffness, 1e-12 * std::abs(a.stiffness));
    EXPECT_NEAR(b.elastic, ks * a.elastic, 1e-12 * std::abs(a.elastic));
    EXPECT_NEAR(b.damping, cs * a.damping, 1e-12 * std::abs(a.damping));
    EXPECT_NEAR(s->energy(q), ks * law.energy(q), 1e-12 * law.energy(q));
    // The original is unchanged.
    EXPECT_EQ(law.evaluate(q, qd).stiffness, a.stiffness);
    EXPECT_THROW(law.scaled(-1.0, 1.0), std::invalid_argument);
    EXPECT_THROW(law.scaled(1.0, -1.0), std::invalid_argument);
  };
  check(LinearLaw(1.5 / kDeg, 0.026 / kDeg, 0.0), 0.02, 0.1);
  check(BilinearLaw(63.5e3, 637.5e3, 1e3), -0.3 * kMmPerM, 0.01);
  check(BilinearLaw(63.5e3, 637.5e3, 1e3), 0.3 * kMmPerM, 0.01);
  check(hand_curve(), 2.0, 0.3);
  check(RangeLimit(-1.0, 1.0, 10.0, 20.0, 1.0, 2.0), 1.5, 0.3);
  check(TensionOnlyLaw(80e3, 1e3, 0.01), 0.0105, 0.001);
  // The seed's ligament scale: 91.74 N/mm * 0.75.
  const ForceLawPtr lig = TensionOnlyLaw(91.74e3, 1e3, 0.01).scaled(0.75, 1.0);
  EXPECT_NEAR(lig->evaluate(0.011, 0.0).force, -91.74 * 0.75, 1e-9);
  // The seed's rotational scale on a curve: M_R 6 Nm -> 60 Nm.
  const ForceLawPtr curve = spec_curve(5.5, 4.5, 6.0, 1.0, 1.0).scaled(10.0, 1.0);
  EXPECT_NEAR(curve->evaluate(4.5 * kDeg, 0.0).elastic, -60.0, 1e-10);
}

// ============================== describe() ==================================

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(Describe, SeedUnits) {
  const std::string lin_t = LinearLaw(63.5e3, 1.0e3, 4.0 * kMmPerM).describe(false);
  EXPECT_TRUE(contains(lin_t, "63.5 N/mm")) << lin_t;
  EXPECT_TRUE(contains(lin_t, "1 N.s/mm")) << lin_t;
  EXPECT_TRUE(contains(lin_t, "4 mm")) << lin_t;
  const std::string lin_r = LinearLaw(1.5 / kDeg, 0.026 / kDeg, 0.0).describe(true);
  EXPECT_TRUE(contains(lin_r, "1.5 Nm/deg")) << lin_r;
  EXPECT_TRUE(contains(lin_r, "0.026 Nm.s/deg")) << lin_r;
  EXPECT_TRUE(contains(lin_r, "0 deg")) << lin_r;
  const std::string bil = BilinearLaw(63.5e3, 637.5e3, 1e3).describe(false);
  EXPECT_TRUE(contains(bil, "63.5 N/mm")) << bil;
  EXPECT_TRUE(contains(bil, "637.5 N/mm")) << bil;
  const std::string rom = RangeLimit(-5.5 * kDeg, 4.5 * kDeg, 1, 1, 1, 1).describe(true);
  EXPECT_TRUE(contains(rom, "-5.5 deg")) << rom;
  EXPECT_TRUE(contains(rom, "4.5 deg")) << rom;
  const std::string rom_t = RangeLimit(-0.7 * kMmPerM, 1.1 * kMmPerM, 1, 1, 1, 1).describe(false);
  EXPECT_TRUE(contains(rom_t, "-0.7 mm")) << rom_t;
  EXPECT_TRUE(contains(rom_t, "1.1 mm")) << rom_t;
  const std::string cur = spec_curve(5.5, 4.5, 6.0, 0.026 / kDeg, 10.0).describe(true);
  EXPECT_TRUE(contains(cur, "21 points")) << cur;
  EXPECT_TRUE(contains(cur, "-5.5 deg")) << cur;
  EXPECT_TRUE(contains(cur, "6 Nm")) << cur;
  EXPECT_TRUE(contains(cur, "scale 10")) << cur;
  EXPECT_TRUE(contains(cur, "0.026 Nm.s/deg")) << cur;
  const std::string lig = TensionOnlyLaw(91.74e3, 1e3, 0.0321).describe(false);
  EXPECT_TRUE(contains(lig, "91.74 N/mm")) << lig;
  EXPECT_TRUE(contains(lig, "32.1 mm")) << lig;
}

}  // namespace
}  // namespace traction
