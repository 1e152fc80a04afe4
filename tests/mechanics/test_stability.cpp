// ForceLaw::bounds (traction/model/force_laws.hpp) and the stable-step rule
// (traction/mechanics/stability.hpp): exact bounds for
// each law and the contract (no evaluate() inside the interval exceeds them).
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <vector>

#include "traction/mechanics/stability.hpp"
#include "traction/model/force_laws.hpp"

namespace traction {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The contract: evaluate() at a fine grid of the interval never exceeds the bounds.
void expect_contract(const ForceLaw& law, double lo, double hi) {
  const LawBounds b = law.bounds(lo, hi);
  for (int i = 0; i <= 2000; ++i) {
    const double q = lo + (hi - lo) * i / 2000.0;
    for (double qd : {-1.0, 0.0, 1.0}) {
      const LawEval e = law.evaluate(q, qd);
      EXPECT_LE(e.stiffness, b.stiffness) << law.kind() << " at q = " << q;
      EXPECT_LE(e.damping, b.damping) << law.kind() << " at q = " << q;
    }
  }
}

TEST(LawBounds, LinearIsItsConstants) {
  const LinearLaw l(5e5, 20, 0.001);
  EXPECT_EQ(l.bounds(-kInf, kInf).stiffness, 5e5);
  EXPECT_EQ(l.bounds(-1, 1).damping, 20);
  expect_contract(l, -0.01, 0.01);
}

TEST(LawBounds, BilinearTakesTheSidesTheIntervalReaches) {
  const BilinearLaw l(3e5, 8e5, 10, 0.0);
  EXPECT_EQ(l.bounds(0.001, 0.002).stiffness, 3e5);  // tension side only
  EXPECT_EQ(l.bounds(-0.002, -0.001).stiffness, 8e5);
  EXPECT_EQ(l.bounds(-0.005, 0.005).stiffness, 8e5);
  EXPECT_EQ(l.bounds(-kInf, kInf).damping, 10);
  expect_contract(l, -0.005, 0.005);
}

TEST(LawBounds, CurveTakesTheSteepestSegmentTouched) {
  // Slopes 4, 1, 1, 3 (N·m/rad) between the table points; scale 2.
  const CurveLaw l({-0.2, -0.1, 0.0, 0.1, 0.2}, {-0.5, -0.1, 0.0, 0.1, 0.4}, 0.5, 2.0);
  EXPECT_DOUBLE_EQ(l.bounds(-0.05, 0.05).stiffness, 2.0);
  EXPECT_DOUBLE_EQ(l.bounds(0.0, 0.15).stiffness, 6.0);
  EXPECT_DOUBLE_EQ(l.bounds(-kInf, kInf).stiffness, 8.0);  // the end segments extend
  EXPECT_DOUBLE_EQ(l.bounds(-kInf, 0.0).stiffness, 8.0);
  EXPECT_EQ(l.bounds(-1, 1).damping, 0.5);
  expect_contract(l, -0.3, 0.3);
}

TEST(LawBounds, RangeLimitCountsOnlyTheLimitsTheIntervalCrosses) {
  const RangeLimit l(-0.1, 0.05, 100, 200, 1, 2);
  EXPECT_EQ(l.bounds(-0.05, 0.04).stiffness, 0.0);
  EXPECT_EQ(l.bounds(-0.2, 0.0).stiffness, 100.0);
  EXPECT_EQ(l.bounds(-0.2, 0.0).damping, 1.0);
  EXPECT_EQ(l.bounds(-0.2, 0.2).stiffness, 200.0);
  EXPECT_EQ(l.bounds(-0.2, 0.2).damping, 2.0);
  expect_contract(l, -0.2, 0.2);
}

TEST(LawBounds, SumIsTheSumOfItsParts) {
  auto a = std::make_shared<LinearLaw>(10, 1);
  auto b = std::make_shared<RangeLimit>(-0.1, 0.1, 1000, 2000, 3, 4);
  const SumLaw l({a, b});
  EXPECT_EQ(l.bounds(-0.2, 0.2).stiffness, 2010.0);
  EXPECT_EQ(l.bounds(-0.2, 0.2).damping, 5.0);
  EXPECT_EQ(l.bounds(-0.05, 0.05).stiffness, 10.0);
  expect_contract(l, -0.2, 0.2);
}

TEST(LawBounds, TensionOnlyIsZeroWhileSlack) {
  const TensionOnlyLaw l(7e4, 100, 0.05);
  EXPECT_EQ(l.bounds(0.0, 0.04).stiffness, 0.0);
  EXPECT_EQ(l.bounds(0.0, 0.06).stiffness, 7e4);
  EXPECT_EQ(l.bounds(0.0, kInf).damping, 100.0);
  expect_contract(l, 0.0, 0.1);
}

/// A law without a closed-form bound gets the sampled default, and +inf on an
/// infinite interval (so the engines take it implicitly).
class Cubic final : public ForceLaw {
 public:
  LawEval evaluate(double q, double) const override {
    LawEval e;
    e.elastic = e.force = -1e6 * q * q * q;
    e.stiffness = 3e6 * q * q;
    return e;
  }
  double energy(double q) const override { return 0.25e6 * q * q * q * q; }
  std::string kind() const override { return "cubic"; }
  std::string describe(bool) const override { return "cubic"; }
  ForceLawPtr scaled(double, double) const override { return std::make_shared<Cubic>(); }
};

TEST(LawBounds, DefaultSamplesAFiniteIntervalAndIsInfiniteOtherwise) {
  const Cubic l;
  EXPECT_DOUBLE_EQ(l.bounds(-0.1, 0.1).stiffness, 3e4);
  EXPECT_EQ(l.bounds(-kInf, 0.1).stiffness, kInf);
  EXPECT_FALSE(explicit_stable(l.bounds(-kInf, kInf).stiffness, 0, 1, 1e-3, 8));
}

TEST(StableStep, TheRuleAndItsMargin) {
  // h^2 k w + 2 h c w < 4 / margin and h c w < 2 / margin.
  EXPECT_TRUE(explicit_stable(1e3, 0, 1, 1e-2, 8));    // 0.1 * 8 = 0.8 < 4
  EXPECT_FALSE(explicit_stable(1e4, 0, 1, 1e-2, 8));   // 1 * 8 = 8 > 4
  EXPECT_TRUE(explicit_stable(1e4, 0, 1, 1e-2, 2));    // 1 * 2 < 4
  EXPECT_FALSE(explicit_stable(0, 30, 1, 1e-2, 8));    // h c w = 0.3: 2.4 > 2
  EXPECT_FALSE(explicit_stable(kInf, 0, 1, 1e-2, 1));  // unbounded: never explicit
  EXPECT_EQ(trial_span_bounds(RangeLimit(-0.3, 0.3, 1, 1, 0, 0), true).stiffness, 0.0);  // beyond 0.2 rad
  EXPECT_EQ(trial_span_bounds(RangeLimit(-0.001, 0.001, 5, 5, 0, 0), false).stiffness, 5.0);
}

}  // namespace
}  // namespace traction
