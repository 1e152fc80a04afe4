// The settle phase (docs/model-spec.md §7: "simulated under gravity with no traction until
// it is at rest"): it runs at least settle_s, goes on until no body moved
// faster than rest_speed over the whole baseline window, and stops at
// settle_max_s with a warning. Model 2 in the inclined chair at 40° is the
// case that showed why: after a fixed 2 s the head still moved at 0.5 mm/s and
// the two engines' baselines differed by 6.6 µm over C2–C7.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "fixtures/test_engines.hpp"
#include "traction/mechanics/loads.hpp"
#include "traction/mechanics/sensors.hpp"
#include "traction/model/device.hpp"
#include "traction/parse/model_io.hpp"
#include "traction/sim/backend.hpp"
#include "traction/sim/trial.hpp"

using namespace traction;

namespace {

std::vector<std::string> engines() {
  return test::fixed_step_engines();  // Simbody: tests/consistency, closed form
}

/// Settle from the reference pose (the settle rule is what is tested, so not
/// the default start at rest), then a short pull (not tested).
TrialSpec inclined_40(double settle_s, double settle_max_s) {
  TrialSpec t;
  t.model = load_model("model2");
  t.device = load_device("inclined");
  t.angle = deg2rad(40);
  t.protocol = protocol_by_name("ch45");
  t.protocol.settle_s = settle_s;
  t.protocol.settle_max_s = settle_max_s;
  t.protocol.start_at_rest = StartAtRest::off;
  t.protocol.profile.ramp_s = 0.2;
  t.protocol.profile.hold_s = 0.2;
  t.protocol.measure_window_s = 0.1;
  t.series_stride = 0;
  return t;
}

bool has_warning(const TrialResult& r, const std::string& part) {
  return std::any_of(r.warnings.begin(), r.warnings.end(),
                     [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

class Settling : public ::testing::TestWithParam<std::string> {};

TEST_P(Settling, GoesOnUntilEveryBodyIsAtRest) {
  TrialSpec t = inclined_40(0.5, 10.0);
  t.engine = GetParam();
  const TrialResult r = run_trial(t);
  EXPECT_TRUE(r.settled);
  EXPECT_LE(r.max_body_speed_settle, t.protocol.rest_speed);
  EXPECT_GT(r.settle_time_s, 2.0) << "the head is known to move at ~0.5 mm/s after 2 s";
  EXPECT_LT(r.settle_time_s, 10.0);
  EXPECT_FALSE(has_warning(r, "not at rest"));
  // It stopped at the first step that closed a full window at rest: one step
  // earlier the window still held a faster step, so a second run that is made
  // to stop one step before cannot be at rest.
  TrialSpec shorter = t;
  shorter.protocol.settle_s = shorter.protocol.settle_max_s = r.settle_time_s - t.protocol.dt;
  const TrialResult s = run_trial(shorter);
  EXPECT_FALSE(s.settled) << "settle ended later than it had to";
  EXPECT_GT(s.max_body_speed_settle, t.protocol.rest_speed);
}

TEST_P(Settling, ReachingTheCapIsAWarningThatNamesTheBody) {
  TrialSpec t = inclined_40(0.5, 1.0);
  t.engine = GetParam();
  const TrialResult r = run_trial(t);
  EXPECT_FALSE(r.settled);
  EXPECT_NEAR(r.settle_time_s, 1.0, 1e-9);
  EXPECT_GT(r.max_body_speed_settle, t.protocol.rest_speed);
  EXPECT_FALSE(r.fastest_body_settle.empty());
  EXPECT_TRUE(has_warning(r, "not at rest after settling for 1 s"));
  EXPECT_TRUE(has_warning(r, "'" + r.fastest_body_settle + "'"));
}

TEST_P(Settling, AFixedSettleRunsExactlyItsLengthWithoutAWarning) {
  TrialSpec t = inclined_40(0.5, 0.5);
  t.engine = GetParam();
  const TrialResult r = run_trial(t);
  EXPECT_NEAR(r.settle_time_s, 0.5, 1e-9);
  EXPECT_FALSE(r.settled);                      // recorded honestly ...
  EXPECT_FALSE(has_warning(r, "not at rest"));  // ... but a fixed settle was asked for
}

TEST_P(Settling, TheBaselineIsTheMeanOverTheLastWindowOfSettling) {
  // The same steps by hand: place, create, step with no pull, average the
  // disc heights of the last baseline_window_s of the settle that ran.
  TrialSpec t = inclined_40(0.5, 10.0);
  t.engine = GetParam();
  const TrialResult r = run_trial(t);
  const double dt = t.protocol.dt;
  const int n_settle = static_cast<int>(std::lround(r.settle_time_s / dt));
  const int n_base = static_cast<int>(std::lround(t.protocol.baseline_window_s / dt));
  ForceModel forces(t.model, r.scene);
  BackendOptions opt;
  opt.dt = dt;
  auto sim = make_backend(t.engine)->create(t.model, r.scene, forces, opt);
  forces.set_traction_force(0.0);
  std::vector<SidePair> sum(r.baseline.size());
  for (int k = 0; k < n_settle; ++k) {
    sim->step(forces);
    if (k < n_settle - n_base) continue;
    const auto h = disc_heights(*t.model, sim->state());
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += h[i];
  }
  for (std::size_t i = 0; i < sum.size(); ++i) {
    EXPECT_NEAR(r.baseline[i].anterior, sum[i].anterior / n_base, 1e-15) << i;
    EXPECT_NEAR(r.baseline[i].posterior, sum[i].posterior / n_base, 1e-15) << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Engines, Settling, ::testing::ValuesIn(engines()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
