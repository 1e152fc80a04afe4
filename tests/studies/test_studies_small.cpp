// The ch3-sweep, hip-stiffness and stiffness-sensitivity studies at a reduced
// size (2 angles, 1–2 forces, a 4 s protocol): the report directory has the
// expected files and table sizes, and each study shows a physics property it
// must show even at this size.
//
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fixtures/study_test_protocol.hpp"
#include "fixtures/test_engines.hpp"
#include "studies/ch3_sweep.hpp"
#include "studies/hip_stiffness.hpp"
#include "studies/stiffness_sensitivity.hpp"
#include "traction/sim/backend.hpp"

using namespace traction;
using namespace traction::report;
namespace fs = std::filesystem;

namespace {

std::string out_dir(const std::string& study, const std::string& engine) {
  const fs::path p = fs::path(::testing::TempDir()) / ("traction_studies_small_" + study + "_" + engine);
  fs::remove_all(p);
  return p.string();
}

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::size_t lines(const std::string& path) {
  const std::string s = slurp(path);
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

void expect_files(const std::string& dir, const std::vector<std::string>& files) {
  for (const auto& f : files) EXPECT_TRUE(fs::exists(fs::path(dir) / f)) << dir << "/" << f;
}

class StudiesSmall : public ::testing::TestWithParam<std::string> {};

TEST_P(StudiesSmall, Ch3Sweep) {
  Ch3SweepOptions o;
  o.engine = GetParam();
  o.protocol_override = test_support::short_study_protocol();
  o.angles_deg = {10, 40};
  o.forces = {60, 200};
  o.jobs = 2;
  o.write_trials = false;
  o.out = out_dir("ch3", o.engine);
  int calls = 0;
  const Ch3SweepResult r = compute_ch3_sweep(o, [&](double, const std::string&) { ++calls; });
  EXPECT_EQ(calls, 8);
  ASSERT_EQ(r.cells.size(), 8u);
  ASSERT_EQ(r.check1.size(), 4u);
  EXPECT_EQ(r.model, "model1");
  const std::string report = write_ch3_sweep_report(o, r);
  expect_files(o.out,
               {"report.md", "results.csv", "results.json", "check1.csv", "heatmap_anterior.svg",
                "heatmap_posterior.svg", "heatmap_difference.svg", "c2c7_posterior_inclined_vs_force.svg",
                "c2c7_anterior_sitting_vs_force.svg", "difference_posterior_vs_force.svg"});
  EXPECT_EQ(lines(o.out + "/results.csv"), 1 + 8 * 2 * (r.segment_names.size() + 1));
  EXPECT_EQ(lines(o.out + "/check1.csv"), 1 + 4u);
  const std::string md = slurp(report);
  EXPECT_NE(md.find("check 1"), std::string::npos);
  EXPECT_NE(md.find("(custom)"), std::string::npos);
  EXPECT_NE(slurp(o.out + "/heatmap_posterior.svg").find("<svg"), std::string::npos);
  // A larger pull opens the back of the neck more, in both devices at 10°.
  for (const char* dev : {"inclined", "sitting"})
    EXPECT_GT(r.find(dev, 10, 200)->changes.c2c7.posterior, r.find(dev, 10, 60)->changes.c2c7.posterior)
        << dev;
}

TEST_P(StudiesSmall, HipStiffness) {
  HipStiffnessOptions o;
  o.engine = GetParam();
  o.protocol_override = test_support::short_study_protocol();
  o.angles_deg = {10, 40};
  o.hip_percent = {30, 100};
  o.jobs = 2;
  o.write_trials = false;
  o.out = out_dir("hip", o.engine);
  const HipStiffnessResult r = compute_hip_stiffness(o);
  ASSERT_EQ(r.cells.size(), 8u);
  ASSERT_EQ(r.sensitivity.size(), 2u);
  EXPECT_DOUBLE_EQ(r.hip_k_base, 10.0);
  write_hip_stiffness_report(o, r);
  expect_files(o.out, {"report.md", "results.csv", "results.json", "hip_sitting_c2c7_posterior.svg",
                       "hip_inclined_c2c7_anterior.svg", "hip_sitting_upper_lower_posterior.svg",
                       "trunk_lean.svg", "sensitivity.svg"});
  EXPECT_EQ(lines(o.out + "/results.csv"), 1 + 8 * 2 * (r.segment_names.size() + 3));
  EXPECT_NE(slurp(o.out + "/report.md").find("check 7"), std::string::npos);
  // A looser hip lets the sitting subject lean forward more and changes the
  // sitting result.
  const auto* soft = r.find("sitting", 30, 40);
  const auto* stiff = r.find("sitting", 100, 40);
  EXPECT_LT(soft->movement.trunk_lean, stiff->movement.trunk_lean);
  EXPECT_GT(r.sensitivity_of("sitting")->sensitivity, 1e-5);  // > 0.01 mm
}

TEST_P(StudiesSmall, StiffnessSensitivity) {
  StiffnessSensitivityOptions o;
  o.engine = GetParam();
  o.protocol_override = test_support::short_study_protocol();
  o.angles_deg = {30};
  o.jobs = 2;
  o.write_trials = false;
  o.out = out_dir("stiff", o.engine);
  const StiffnessSensitivityResult r = compute_stiffness_sensitivity(o);
  ASSERT_EQ(r.rows.size(), 2u * (1 + 4 * 2));
  ASSERT_EQ(r.effects.size(), 2u * 4);
  ASSERT_EQ(r.top_group.size(), 2u);
  const std::string report = write_stiffness_sensitivity_report(o, r);
  expect_files(o.out, {"report.md", "results.csv", "results.json", "posterior_c2c7_change_inclined_30.svg",
                       "percent_change_sitting_30.svg"});
  EXPECT_EQ(lines(o.out + "/results.csv"), 1 + 18 * 4u);
  const std::string md = slurp(report);
  EXPECT_NE(md.find("Table 16"), std::string::npos);
  EXPECT_NE(md.find("Table 17"), std::string::npos);
  EXPECT_NE(md.find("check 8"), std::string::npos);
  for (const char* dev : {"inclined", "sitting"}) {
    const auto* base = r.baseline(dev, 30);
    EXPECT_NEAR(base->change.posterior_c2c7, 0.0, 1e-15);
    // Stiffer in tension/compression: less axial separation; softer: more.
    EXPECT_LT(r.find(dev, 30, "axial", 1.3)->axial_mean_c2c7, base->axial_mean_c2c7) << dev;
    EXPECT_GT(r.find(dev, 30, "axial", 0.7)->axial_mean_c2c7, base->axial_mean_c2c7) << dev;
  }
}

std::vector<std::string> engines() {
  return test::fixed_step_engines();  // Simbody: tests/consistency, closed form
}

INSTANTIATE_TEST_SUITE_P(Engines, StudiesSmall, ::testing::ValuesIn(engines()));
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(StudiesSmall);

}  // namespace
