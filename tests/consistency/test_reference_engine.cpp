// The fixed-step engines against an error-controlled reference:
// Simbody (Runge-Kutta-Merson at accuracy kRefAccuracy) as the reference,
// Bullet and ODE at dt = 1/360 (the seed's), 1/720 and 1/1440 s. For each
// configuration it prints each engine's largest end-of-trial difference from
// the reference at each dt and the order of convergence those show, and
// checks that at the seed's dt every engine is within the consistency
// tolerance of the reference (5 µm or 1%, as test_consistency.cpp), and that
// halving dt twice does not increase the error (convergence toward the
// reference, not toward something else).
//
// CI runs the configuration below on a short protocol (1 s fixed settle,
// 0.5 s ramp to 148 N, 0.5 s hold: 2 s simulated), chosen for time: Simbody
// is stability-limited at ~1e-5 s steps on model 2, ~100 s CPU per ch45
// trial (docs/engines.md "Simbody"). The trial does not end at rest, so the
// comparison is of a moving state (a stricter test of the integration than a
// rest pose) and at-rest is not required. The full set of compare-engines'
// configurations on the ch45 protocol is
//   traction compare-engines --reference simbody --ref-accuracy 1e-8
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "traction/parse/model_io.hpp"
#include "traction/sim/engine_convergence.hpp"

using namespace traction;

namespace {

constexpr double kRefAccuracy = 1e-8;

struct Config {
  std::string model, device;
  double angle_deg;
  bool short_protocol = true;
};

void PrintTo(const Config& c, std::ostream* os) {
  *os << c.model << " " << c.device << " " << c.angle_deg << " deg";
}

std::string name_of(const ::testing::TestParamInfo<Config>& p) {
  std::string n = p.param.model + "_" + p.param.device + "_" + std::to_string(int(p.param.angle_deg));
  for (char& c : n)
    if (!isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

bool built(const std::string& e) {
  const auto v = available_backends();
  return std::find(v.begin(), v.end(), e) != v.end();
}

class ReferenceEngine : public ::testing::TestWithParam<Config> {};

TEST_P(ReferenceEngine, FixedStepEnginesConvergeToTheReference) {
  register_builtin_backends();
  if (!built("simbody")) GTEST_SKIP() << "built without Simbody";
  const std::vector<std::string> fixed = fixed_step_backends();
  if (fixed.empty()) GTEST_SKIP() << "no fixed-step engine";
  const Config& c = GetParam();
  TrialSpec t;
  t.model = load_model(c.model);
  t.device = load_device(c.device);
  t.angle = deg2rad(c.angle_deg);
  t.force = 148;
  t.protocol = c.short_protocol ? fixed_settle_protocol("reference-short", 1.0, 0.25, 0.25, 0.5, 0.5)
                                : protocol_by_name("ch45");
  const AgreementTolerance tol;  // 5 µm or 1%, rest below 1 mm/s
  const ConvergenceReport r = convergence_against_reference(t, fixed, "simbody", kRefAccuracy,
                                                            {1.0 / 360, 1.0 / 720, 1.0 / 1440}, tol);
  const TrialResult& ref = r.reference_result;
  std::printf(
      "[ %s ] simbody at %g: %.1f s wall, settled %.2f s, end speed %.4f mm/s; mutual at 1/360 %.4f um at "
      "%s\n",
      r.label.c_str(), kRefAccuracy, ref.wall_time_s, ref.settle_time_s, ref.max_body_speed_end * 1e3,
      r.mutual_m * 1e6, r.mutual_worst.c_str());
  if (!c.short_protocol) {
    EXPECT_TRUE(ref.settled) << "reference baseline not at rest";
    EXPECT_LE(ref.max_body_speed_end, tol.rest_speed) << "reference did not come to rest";
  }
  const auto qref = comparison_quantities(ref);
  double mag = 0.0;
  for (const auto& q : qref) mag = std::max(mag, std::abs(q.second));
  for (const EngineConvergence& e : r.engines) {
    std::printf("[ %s ] %s error (um) at dt 1/360, 1/720, 1/1440:", r.label.c_str(), e.engine.c_str());
    for (const auto& p : e.points)
      std::printf(" %.4f (%s, series %.2e)", p.max_err_m * 1e6, p.worst.c_str(), p.series_rel);
    std::printf("; orders");
    for (double o : e.orders) std::printf(" %.2f", o);
    std::printf("\n");
    ASSERT_EQ(e.points.size(), 3u);
    if (!c.short_protocol) {
      for (const auto& p : e.points)
        EXPECT_TRUE(p.at_rest) << e.engine << " at dt " << p.dt << " not at rest";
    }
    // At the seed's dt: within the consistency tolerance of the reference.
    EXPECT_LE(e.points[0].max_err_m, std::max(tol.abs_m, tol.rel * mag))
        << e.engine << " at 1/360 s is " << e.points[0].max_err_m * 1e6 << " um from the reference";
    // Toward the reference as dt shrinks: the error at 1/1440 is no larger
    // than at 1/360.
    EXPECT_LE(e.points[2].max_err_m, e.points[0].max_err_m)
        << e.engine << " does not approach the reference as dt shrinks";
  }
}

std::vector<Config> ci_configs() { return {{"model2", "inclined", 30, true}}; }

INSTANTIATE_TEST_SUITE_P(CI, ReferenceEngine, ::testing::ValuesIn(ci_configs()), name_of);

}  // namespace
