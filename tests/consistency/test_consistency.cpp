// Cross-engine consistency: Model 1 and Model 2, both devices,
// 10/20/30/40° at 148 N, on every built engine. Every segment and side must
// agree within 5 µm or 1% of its magnitude, whichever is larger, and every
// trial must have settled at rest before traction (no body faster than
// 0.01 mm/s over the baseline window: the protocol's rest_speed) and end at
// rest (no body faster than 1 mm/s over its last second).
//
// The engines are the fixed-step ones (Bullet, ODE). Simbody, the
// error-controlled reference, is checked against them in
// test_reference_engine.cpp; it joins this grid too with
// TRACTION_CONSISTENCY_SIMBODY=1 (about 100 s CPU per trial at its default
// accuracy, so not in CI; the same grid with Simbody is
// `traction compare-engines --engines bullet,ode,simbody`).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ostream>

#include "traction/parse/model_io.hpp"
#include "traction/sim/engine_comparison.hpp"

using namespace traction;

namespace {

struct Config {
  std::string model, device;
  double angle_deg;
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

std::vector<Config> configs() {
  std::vector<Config> v;
  for (const char* m : {"model1", "model2"})
    for (const char* d : {"sitting", "inclined"})
      for (double a : {10.0, 20.0, 30.0, 40.0}) v.push_back({m, d, a});
  return v;
}

class Consistency : public ::testing::TestWithParam<Config> {};

TEST_P(Consistency, EnginesAgreeAtTheEndOfTheTrial) {
  register_builtin_backends();
  // The error-controlled reference (Simbody) only when asked for: minutes per trial.
  const char* with_simbody = std::getenv("TRACTION_CONSISTENCY_SIMBODY");
  const auto engines =
      with_simbody && std::string(with_simbody) == "1" ? available_backends() : fixed_step_backends();
  if (engines.size() < 2) GTEST_SKIP() << "needs two engines, this build has " << engines.size();
  const Config& c = GetParam();
  TrialSpec t;
  t.model = load_model(c.model);
  t.device = load_device(c.device);
  t.angle = deg2rad(c.angle_deg);
  t.force = 148;
  t.protocol = protocol_by_name("ch45");
  const AgreementTolerance tol;  // 5 µm or 1%, rest below 1 mm/s
  const ConfigurationAgreement a = compare_engines(t, engines, tol);
  std::printf("[ %s ] max diff %.3f um (%.4f rel) at %s; series max rel %.4f; end speeds", a.label.c_str(),
              a.max_diff_m * 1e6, a.max_rel, a.worst.c_str(), a.series_max_rel);
  for (const auto& r : a.runs)
    std::printf(" %s %.4f mm/s (%.2f s)", r.engine.c_str(), r.result.max_body_speed_end * 1e3,
                r.result.wall_time_s);
  std::printf("\n");
  for (const auto& r : a.runs) {
    // Both ends of the change at rest: the baseline (settling) and the hold.
    EXPECT_TRUE(r.result.settled) << r.engine << " baseline not at rest: " << r.result.fastest_body_settle
                                  << " at " << r.result.max_body_speed_settle * 1e3 << " mm/s after "
                                  << r.result.settle_time_s << " s";
    EXPECT_LE(r.result.max_body_speed_end, tol.rest_speed) << r.engine << " did not come to rest";
  }
  EXPECT_TRUE(a.within_tolerance) << "largest difference " << a.max_diff_m * 1e6 << " um at " << a.worst;
}

INSTANTIATE_TEST_SUITE_P(Grid, Consistency, ::testing::ValuesIn(configs()), name_of);

}  // namespace
