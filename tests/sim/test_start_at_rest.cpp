// Start at rest (Protocol::start_at_rest, docs/theory.md "Start at rest"): an
// engine started at the core's static equilibrium stays there, and a trial
// that starts there gives the settle's rest pose and results where the rest
// pose is unique (no friction: the sitting device), with a settle that only
// confirms rest. With friction the default starts at a rest pose of its own.
#include <gtest/gtest.h>

#include <cstdio>

#include <algorithm>
#include <cmath>
#include <string>

#include "fixtures/test_engines.hpp"
#include "traction/mechanics/equilibrium.hpp"
#include "traction/mechanics/loads.hpp"
#include "traction/model/device.hpp"
#include "traction/parse/model_io.hpp"
#include "traction/sim/backend.hpp"
#include "traction/sim/trial.hpp"

using namespace traction;

namespace {

class StartAtRestEngines : public ::testing::TestWithParam<std::string> {};

/// The largest body speed and CoM displacement over `seconds` with no
/// traction, for an engine started at the static equilibrium (poses and
/// friction anchors) of `model` in `device` at `angle_deg`.
struct Drift {
  double max_speed = 0.0;  ///< m/s
  double max_move = 0.0;   ///< m
};
Drift drift_from_rest(const std::string& engine, const std::string& model, const std::string& device,
                      double angle_deg, double seconds) {
  const ModelPtr m = load_model(model);
  Scene sc = place(*m, load_device(device), deg2rad(angle_deg));
  {
    const ForceModel f(m, sc);
    const Equilibrium eq = solve_equilibrium(f, sc.initial_poses);
    EXPECT_TRUE(eq.converged) << eq.message;
    sc.initial_poses = eq.poses;
    sc.initial_anchors = eq.anchors;
  }
  ForceModel forces(m, sc);
  BackendOptions opt;
  auto sim = make_backend(engine)->create(m, sc, forces, opt);
  Drift d;
  const int n = static_cast<int>(std::lround(seconds / opt.dt));
  for (int k = 0; k < n; ++k) {
    sim->step(forces);
    for (int b = 0; b < m->body_count(); ++b) {
      const BodyState& B = sim->state().bodies[b];
      d.max_speed = std::max(d.max_speed, B.v.norm());
      d.max_move = std::max(d.max_move, (B.pose.p - sc.initial_poses[b].p).norm());
    }
  }
  return d;
}

// Both engines realise the core's laws, so the core's equilibrium is theirs:
// what is left is rounding and ODE's constraint residual (CFM 1e-14). The
// bounds are 1/1000 of the settle's rest speed (0.01 mm/s) and of the 1 µm
// the rest pose is asked to agree to. (Bullet stays within 1e-13 m/s; ODE
// within 1.6e-10 m/s once its PR and PU couples are seeded, ode_simulation.cpp;
// before the PR seed, its first step kicked a vertebra to 0.03 mm/s.)
TEST_P(StartAtRestEngines, AnEngineStartedAtTheSolvedPoseStaysThere) {
  const Drift d = drift_from_rest(GetParam(), "model2", "sitting", 30, 1.0);
  std::printf("[ %s ] started at the solved pose: largest speed %.2e m/s, largest move %.2e m in 1 s\n",
              GetParam().c_str(), d.max_speed, d.max_move);
  EXPECT_LT(d.max_speed, 1e-8);
  EXPECT_LT(d.max_move, 1e-9);
}

TEST_P(StartAtRestEngines, WithFrictionTheSolvedAnchorsHoldTheSolvedPose) {
  // The inclined chair: the back and the forearms lean on planes with
  // friction, so the friction springs carry load at rest; started with the
  // solve's anchors (not at the contact points) the engine stays put.
  const Drift d = drift_from_rest(GetParam(), "model2", "inclined", 30, 1.0);
  EXPECT_LT(d.max_speed, 1e-8);
  EXPECT_LT(d.max_move, 1e-9);
}

TrialSpec sitting_trial(const std::string& engine, StartAtRest how) {
  TrialSpec t;
  t.model = load_model("model2");
  t.device = load_device("sitting");
  t.angle = deg2rad(30);
  t.force = 148;
  t.engine = engine;
  t.protocol = protocol_by_name("ch45");
  t.protocol.start_at_rest = how;
  t.series_stride = 0;
  return t;
}

TEST_P(StartAtRestEngines, WithoutFrictionATrialGivesTheSettlesRestAndResultsAfterASettleOfAtMostOneSecond) {
  const TrialResult from_ref = run_trial(sitting_trial(GetParam(), StartAtRest::off));
  const TrialResult at_rest = run_trial(sitting_trial(GetParam(), StartAtRest::frictionless));
  EXPECT_FALSE(from_ref.rest_solve.used);
  ASSERT_TRUE(at_rest.rest_solve.used);
  EXPECT_TRUE(at_rest.settled);
  EXPECT_TRUE(at_rest.warnings.empty());
  EXPECT_LE(at_rest.settle_time_s, 1.0);
  EXPECT_GT(from_ref.settle_time_s, 2.0);
  // Issue 16's targets: the rest pose within 1 µm, every segment's change
  // (and C2-C7's) within 1e-4 mm. Measured: 0.53-0.59 µm (the settle stops at
  // 0.01 mm/s, a little short of the equilibrium) and 4e-6 mm.
  ASSERT_EQ(at_rest.poses_baseline.size(), from_ref.poses_baseline.size());
  for (std::size_t b = 0; b < at_rest.poses_baseline.size(); ++b)
    EXPECT_LT((at_rest.poses_baseline[b].p - from_ref.poses_baseline[b].p).norm(), 1e-6) << b;
  for (std::size_t i = 0; i < at_rest.changes.segments.size(); ++i) {
    EXPECT_NEAR(at_rest.changes.segments[i].anterior, from_ref.changes.segments[i].anterior, 1e-7) << i;
    EXPECT_NEAR(at_rest.changes.segments[i].posterior, from_ref.changes.segments[i].posterior, 1e-7) << i;
  }
  EXPECT_NEAR(at_rest.changes.c2c7.anterior, from_ref.changes.c2c7.anterior, 1e-7);
  EXPECT_NEAR(at_rest.changes.c2c7.posterior, from_ref.changes.c2c7.posterior, 1e-7);
}

/// A short pull: the settle is what the next test looks at.
void shorten_pull(Protocol& p) {
  p.profile.ramp_s = 0.2;
  p.profile.hold_s = 0.2;
  p.measure_window_s = 0.1;
}

/// Every segment's changes bit-identical.
void expect_identical_changes(const TrialResult& a, const TrialResult& b) {
  ASSERT_EQ(a.changes.segments.size(), b.changes.segments.size());
  for (std::size_t i = 0; i < a.changes.segments.size(); ++i) {
    EXPECT_EQ(a.changes.segments[i].anterior, b.changes.segments[i].anterior) << i;
    EXPECT_EQ(a.changes.segments[i].posterior, b.changes.segments[i].posterior) << i;
  }
}

TEST_P(StartAtRestEngines, WithFrictionTheDefaultStartsAtARestPoseOfItsOwn) {
  // The inclined chair has friction (mu 0.5): the rest pose depends on the
  // path. "frictionless" leaves the trial exactly as "off"; the default
  // ("auto") starts at the solved rest pose, exactly as "on", and only
  // confirms rest (docs/performance.md: its results are within 7 µm of the
  // settle's in the inclined chair on every shipped model, 10-40°).
  TrialSpec t = sitting_trial(GetParam(), StartAtRest::off);
  t.device = load_device("inclined");
  shorten_pull(t.protocol);
  const TrialResult off = run_trial(t);
  EXPECT_GT(off.settle_time_s, 2.0);
  t.protocol.start_at_rest = StartAtRest::frictionless;
  const TrialResult frictionless = run_trial(t);
  EXPECT_FALSE(frictionless.rest_solve.used);
  EXPECT_EQ(frictionless.settle_time_s, off.settle_time_s);
  expect_identical_changes(frictionless, off);
  t.protocol.start_at_rest = StartAtRest::on;
  const TrialResult on = run_trial(t);
  EXPECT_TRUE(on.rest_solve.used);
  EXPECT_TRUE(on.settled);
  EXPECT_LE(on.settle_time_s, 1.0);
  t.protocol = protocol_by_name("ch45");
  shorten_pull(t.protocol);
  ASSERT_EQ(t.protocol.start_at_rest, StartAtRest::automatic);
  const TrialResult dflt = run_trial(t);
  EXPECT_TRUE(dflt.rest_solve.used);
  EXPECT_EQ(dflt.settle_time_s, on.settle_time_s);
  expect_identical_changes(dflt, on);
}

TEST(StartAtRestProtocol, AFixedSettleKeepsItsLengthAndStartUnlessAskedForOn) {
  register_builtin_backends();
  TrialSpec t = sitting_trial("bullet", StartAtRest::frictionless);
  t.protocol = fixed_settle_protocol("short", 0.5, 0.1, 0.1, 0.2, 0.2);
  const TrialResult r = run_trial(t);
  EXPECT_FALSE(r.rest_solve.used);
  EXPECT_NEAR(r.settle_time_s, 0.5, 1e-9);
  t.protocol.start_at_rest = StartAtRest::automatic;  // the default keeps a fixed settle too
  EXPECT_FALSE(run_trial(t).rest_solve.used);
  t.protocol.start_at_rest = StartAtRest::on;
  const TrialResult s = run_trial(t);
  EXPECT_TRUE(s.rest_solve.used);
  EXPECT_NEAR(s.settle_time_s, 0.5, 1e-9);  // still the fixed settle asked for
  EXPECT_TRUE(s.settled);
}

TEST(StartAtRestProtocol, NamesRoundTripAndUnknownNamesAreRefused) {
  for (StartAtRest s : {StartAtRest::off, StartAtRest::frictionless, StartAtRest::on, StartAtRest::automatic})
    EXPECT_EQ(start_at_rest_from_name(start_at_rest_name(s)), s);
  EXPECT_EQ(protocol_by_name("ch45").start_at_rest, StartAtRest::automatic);
  try {
    start_at_rest_from_name("yes");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("known: off, frictionless, on, auto"), std::string::npos)
        << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Engines, StartAtRestEngines, ::testing::ValuesIn(test::fixed_step_engines()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
