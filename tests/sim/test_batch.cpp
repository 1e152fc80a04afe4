// Many trials on several threads give exactly the results of one thread.
#include <gtest/gtest.h>

#include <cstring>

#include "fixtures/test_engines.hpp"
#include "traction/parse/model_io.hpp"
#include "traction/sim/batch.hpp"

using namespace traction;

namespace {

/// A short protocol so the test is quick (it tests threading, not physics):
/// 0.2 s settle, 0.3 s ramp, 0.2 s hold.
Protocol short_protocol() { return fixed_settle_protocol("ch45", 0.2, 0.05, 0.05, 0.3, 0.2); }

bool bit_equal(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

class Batch : public ::testing::TestWithParam<std::string> {};

TEST_P(Batch, ThreadCountDoesNotChangeResults) {
  std::vector<TrialSpec> trials;
  const ModelPtr m = load_model("model2");
  for (const char* dev : {"sitting", "inclined"})
    for (double a : {10.0}) {
      TrialSpec t;
      t.model = m;
      t.device = load_device(dev);
      t.angle = deg2rad(a);
      t.protocol = short_protocol();
      t.engine = GetParam();
      trials.push_back(t);
    }
  BatchOptions one, two;
  one.jobs = 1;
  two.jobs = 2;
  const auto a = run_trials_or_throw(trials, one);
  const auto b = run_trials_or_throw(trials, two);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t s = 0; s < a[i].changes.segments.size(); ++s) {
      EXPECT_TRUE(bit_equal(a[i].changes.segments[s].anterior, b[i].changes.segments[s].anterior))
          << i << " " << s;
      EXPECT_TRUE(bit_equal(a[i].changes.segments[s].posterior, b[i].changes.segments[s].posterior))
          << i << " " << s;
    }
}

TEST_P(Batch, AFailingTrialIsReportedAndTheOthersRun) {
  TrialSpec good;
  good.model = load_model("model2");
  good.device = load_device("inclined");
  good.protocol = short_protocol();
  good.engine = GetParam();
  TrialSpec bad = good;
  bad.angle = deg2rad(80);  // outside the device's range, not allowed
  BatchOptions opt;
  opt.jobs = 2;
  const auto items = run_trials({good, bad}, opt);
  EXPECT_TRUE(items[0].ok());
  EXPECT_FALSE(items[1].ok());
  EXPECT_NE(items[1].error.find("outside"), std::string::npos) << items[1].error;
  EXPECT_THROW(run_trials_or_throw({bad}, opt), std::runtime_error);
}

std::vector<std::string> engines() {
  return test::fixed_step_engines();  // Simbody: tests/consistency, closed form
}

INSTANTIATE_TEST_SUITE_P(Engines, Batch, ::testing::ValuesIn(engines()));
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(Batch);

}  // namespace
