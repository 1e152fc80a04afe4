// The naming rule (step 5 of the discrepancy workflow) and its recovery ceiling,
// against closed forms (include/traction/naming.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "traction/analysis/discrepancy.hpp"
#include "traction/analysis/naming.hpp"

using namespace traction;

namespace {

NamingRule fixed_noise() {
  NamingRule r;
  r.estimate_dispersion = false;
  return r;
}

// Two candidates u = e1 and v = (c, √(1-c²), 0), data y = mean·e1 + N(0, I),
// known noise: u is named when a = y·u has a² >= q (the Holm point) and
// a² - b² >= lead, b = y·v = c a + √(1-c²) z. Integrates N(a; mean, 1) ·
// P((c a + √(1-c²) z)² <= a² - lead) over |a| >= √q (Simpson).
double named_probability(double mean, double cosine, double q, double lead) {
  const double s = std::sqrt(1.0 - cosine * cosine);
  auto phi = [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); };
  auto f = [&](double a) {
    const double x = a * a - lead;
    if (x <= 0) return 0.0;
    const double r = std::sqrt(x);
    const double pb =
        s > 0 ? phi((r - cosine * a) / s) - phi((-r - cosine * a) / s) : double(std::abs(cosine * a) <= r);
    return std::exp(-0.5 * (a - mean) * (a - mean)) / std::sqrt(2.0 * M_PI) * pb;
  };
  auto simpson = [&](double lo, double hi) {
    const int n = 20000;
    const double h = (hi - lo) / n;
    double sum = f(lo) + f(hi);
    for (int i = 1; i < n; ++i) sum += f(lo + i * h) * (i % 2 ? 4 : 2);
    return sum * h / 3.0;
  };
  const double r = std::sqrt(q);
  return simpson(r, std::abs(mean) + 12.0) + simpson(-std::abs(mean) - 12.0, -r);
}

CeilingCandidate axis(const std::string& name, int dim, int n) {
  CeilingCandidate c;
  c.name = name;
  c.change.assign(std::size_t(n), 0.0);
  c.change[std::size_t(dim)] = 1.0;
  c.amplitude_min = -1e3, c.amplitude_max = 1e3;
  return c;
}

}  // namespace

TEST(NamingRule, NamesTheClearLeader) {
  const auto d = naming_decision(100.0, 0, {60.0, 95.0}, {1, 1}, {false, false}, 80, fixed_noise());
  EXPECT_EQ(d.named, 0);
  EXPECT_NEAR(d.lrt[0], 40.0, 1e-12);
  EXPECT_NEAR(d.aicc[1] - d.aicc[0], 35.0, 1e-12);
}

TEST(NamingRule, ReportsTheAmbiguitySetWhenTheLeadIsUnderTwo) {
  const auto d =
      naming_decision(100.0, 0, {60.0, 61.0, 99.0}, {1, 1, 1}, {false, false, false}, 80, fixed_noise());
  EXPECT_EQ(d.named, -1);
  ASSERT_EQ(d.ambiguous.size(), 2u);
  EXPECT_EQ(d.ambiguous[0], 0);
  EXPECT_EQ(d.ambiguous[1], 1);
}

TEST(NamingRule, NamesNothingWhenNothingPassesHolm) {
  // p = P(χ²₁ > 4) = 0.0455 passes alone, not after Holm over two candidates.
  const auto one = naming_decision(100.0, 0, {96.0}, {1}, {false}, 80, fixed_noise());
  EXPECT_EQ(one.named, 0);
  const auto two = naming_decision(100.0, 0, {96.0, 99.9}, {1, 1}, {false, false}, 80, fixed_noise());
  EXPECT_TRUE(two.passing.empty());
  EXPECT_EQ(two.named, -1);
}

TEST(NamingRule, DispersionScalesTheStatistics) {
  // Best fit χ² 18 on 10 - 1 degrees of freedom: φ = 2 halves the LRT.
  const auto d = naming_decision(30.0, 0, {18.0, 30.0}, {1, 1}, {false, false}, 10);
  EXPECT_NEAR(d.phi, 2.0, 1e-12);
  EXPECT_NEAR(d.lrt[0], 6.0, 1e-12);
  EXPECT_NEAR(naming_decision(30.0, 0, {18.0, 30.0}, {1, 1}, {false, false}, 10, fixed_noise()).lrt[0], 12.0,
              1e-12);
}

TEST(RecoveryCeiling, MatchesTheClosedFormForTwoEffects) {
  // Truth sqrt(λ) e1; the other candidate orthogonal or at |cos| 0.9 (where the
  // ΔAICc >= 2 lead decides most misses).
  const int n = 3, draws = 40000;
  const double q = chi2_quantile(1.0 - 0.05 / 2.0, 1);
  for (double cosine : {0.0, 0.9}) {
    for (double lambda : {0.0, 10.0, 20.0, 40.0}) {
      if (lambda == 0.0 && cosine != 0.0) continue;
      std::vector<double> truth(n, 0.0);
      truth[0] = std::sqrt(lambda);
      CeilingCandidate other = axis("b", 1, n);
      other.change = {cosine, std::sqrt(1 - cosine * cosine), 0.0};
      const auto r =
          recovery_ceiling({axis("a", 0, n), other}, lambda > 0 ? 0 : -1, truth, draws, 7, fixed_noise());
      const double expect = lambda > 0 ? named_probability(std::sqrt(lambda), cosine, q, 2.0)
                                       : 2.0 * named_probability(0.0, 0.0, q, 2.0);  // either name is false
      const double se = std::sqrt(expect * (1 - expect) / draws);
      EXPECT_NEAR(r.rate(lambda > 0 ? 0 : -1), expect, 4 * se) << "cos " << cosine << ", lambda " << lambda;
      EXPECT_EQ(r.draws, draws);
      EXPECT_EQ(r.named[0] + r.named[1] + r.ambiguous_with_truth + r.ambiguous_without_truth + r.none, draws);
    }
  }
}

TEST(RecoveryCeiling, BoundaryCorrectedTestHasItsNominalSize) {
  // One one-sided candidate, no effect: named when a >= z(0.95) = 1.645, i.e. in 5%.
  const int n = 4, draws = 40000;
  CeilingCandidate c = axis("one-sided", 2, n);
  c.amplitude_min = 0.0;
  c.on_bound_null = true;
  const auto r = recovery_ceiling({c}, -1, {}, draws, 11, fixed_noise());
  EXPECT_NEAR(r.rate(-1), 0.05, 4 * std::sqrt(0.05 * 0.95 / draws));
}

TEST(RecoveryCeiling, CollinearEffectsLowerTheCeiling) {
  // Truth along e1; a twin at |cos| c. The ceiling falls as c grows and equals
  // the orthogonal case at c = 0.
  const int n = 3, draws = 20000;
  std::vector<double> truth{std::sqrt(40.0), 0.0, 0.0};
  double last = 1.0;
  for (double cosine : {0.0, 0.8, 0.9, 0.95}) {
    CeilingCandidate twin = axis("twin", 1, n);
    twin.change = {cosine, std::sqrt(1 - cosine * cosine), 0.0};
    const double rate =
        recovery_ceiling({axis("truth", 0, n), twin}, 0, truth, draws, 3, fixed_noise()).rate(0);
    EXPECT_LT(rate, last + 1e-12) << "cos " << cosine;
    last = rate;
  }
  EXPECT_LT(last, 0.8);  // cos 0.95 at λ 40: expected lead λ(1 - c²) = 3.9
}

TEST(RecoveryCeiling, DeterministicAndChecksItsInput) {
  const int n = 3;
  std::vector<double> truth{4.0, 0.0, 0.0};
  const auto a = recovery_ceiling({axis("a", 0, n), axis("b", 1, n)}, 0, truth, 500, 5);
  const auto b = recovery_ceiling({axis("a", 0, n), axis("b", 1, n)}, 0, truth, 500, 5);
  EXPECT_EQ(a.named, b.named);
  EXPECT_EQ(a.none, b.none);
  EXPECT_THROW(recovery_ceiling({axis("a", 0, n), axis("b", 1, 4)}, 0, truth, 10, 1), std::invalid_argument);
  CeilingCandidate bad = axis("bad", 0, n);
  bad.amplitude_min = 1.0, bad.amplitude_max = 0.0;
  EXPECT_THROW(recovery_ceiling({bad}, 0, truth, 10, 1), std::invalid_argument);
}
