// The experiment and findings studies at a reduced size (2 angles, a 4 s
// protocol, small check grids): the report directories have the expected files
// and table sizes, and the physics the checks rest on shows even at this size.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fixtures/study_test_protocol.hpp"
#include "studies/experiment.hpp"
#include "studies/experiment_targets.hpp"
#include "studies/findings.hpp"
#include "traction/sim/backend.hpp"

using namespace traction;
using namespace traction::report;
namespace fs = std::filesystem;

namespace {

std::string out_dir(const std::string& study) {
  const fs::path p = fs::path(::testing::TempDir()) / ("traction_" + study + "_small");
  fs::remove_all(p);
  return p.string();
}

std::size_t lines(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  const std::string t = s.str();
  return static_cast<std::size_t>(std::count(t.begin(), t.end(), '\n'));
}

bool has_ode() {
  register_builtin_backends();
  const auto b = available_backends();
  return std::find(b.begin(), b.end(), "ode") != b.end();
}

TEST(ExperimentStudy, SmallRunWritesTheReportAndShowsTheModelsDiffer) {
  if (!has_ode()) GTEST_SKIP() << "built without ODE";
  ExperimentStudyOptions o;
  o.models = {"model1-ch5", "model2-calibrated"};
  o.engine = "ode";
  o.use_override = true;
  o.protocol_override = test_support::short_study_protocol();
  o.angles_deg = {10, 40};
  o.out = out_dir("experiment");
  o.jobs = 2;
  const ExperimentResults res = run_experiment_trials(o);
  const std::string report = write_experiment_report(o, res);
  EXPECT_TRUE(fs::exists(report));
  for (const char* f : {"results.csv", "rmse.csv", "results.json", "rmse.svg", "c2c7_posterior_inclined.svg",
                        "lower_c4c7_posterior_sitting.svg"})
    EXPECT_TRUE(fs::exists(fs::path(o.out) / f)) << f;
  // 2 models x 2 devices x 2 angles x 2 sides x (5 segments + C27), plus the header.
  EXPECT_EQ(lines(o.out + "/results.csv"), 1u + 2 * 2 * 2 * 2 * 6);
  EXPECT_EQ(res.points.size(), 2u * 2 * 5 * 2);  // devices x sides x segments x angles
  for (const auto& m : o.models) {
    EXPECT_TRUE(std::isfinite(res.rmse.at(m).overall));
    EXPECT_EQ(res.rmse.at(m).by_group.count("inclined/posterior"), 1u);
  }
  // Model 1 (Chapter 5 parameters) has no ligaments or shear: its posterior
  // C2–C7 falls with the angle in the inclined device (seed Fig. 67).
  const double m1_10 = res.find("model1-ch5", "inclined", 10)->r.changes.c2c7.posterior;
  const double m1_40 = res.find("model1-ch5", "inclined", 40)->r.changes.c2c7.posterior;
  EXPECT_LT(m1_40, m1_10);
  // Model 2 at 40° inclined flexes: the posterior opens more than the anterior.
  const auto& m2 = res.find("model2-calibrated", "inclined", 40)->r.changes.c2c7;
  EXPECT_GT(m2.posterior, m2.anterior);

  // The radiographs' targets (docs/validation.md §7), against the trials and the data by hand.
  const MeasuredData data = read_measured_csv(resolve_data_path(o.data));
  const SpreadData spread = read_spread(fs::path(data.file).parent_path().string());
  const ExperimentTargets t = experiment_targets(o, res, data, spread);
  ASSERT_TRUE(t.available);
  ASSERT_EQ(t.models.size(), 2u);
  // Data (Tables 7/8): (post - ant) C2-C7 inclined 3.76 mm at 10 deg, 8.08 at 40.
  EXPECT_NEAR(t.data_jump.size, (3.65 + 4.43) - (1.81 + 1.95), 1e-9);
  // Table 6 SDs (ant, post) 0.27/0.16 at 10 deg, 1.29/0.19 at 40, 4 inclined subjects.
  EXPECT_NEAR(t.data_jump_se, std::sqrt((0.27 * 0.27 + 0.16 * 0.16 + 1.29 * 1.29 + 0.19 * 0.19) / 4), 1e-9);
  EXPECT_EQ(t.data_inclined_opens_more, 2);  // 1.81 > 1.15 and 3.65 > 2.55
  for (const auto& mt : t.models) {
    auto c2c7 = [&](const char* dev, double a) { return res.find(mt.model, dev, a)->r.changes.c2c7; };
    const double jump = ((c2c7("inclined", 40).posterior - c2c7("inclined", 40).anterior) -
                         (c2c7("inclined", 10).posterior - c2c7("inclined", 10).anterior)) *
                        1e3;
    EXPECT_NEAR(mt.jump.size, jump, 1e-9) << mt.model;
    int more = 0, sign = 0;
    const double ant_data[2][2] = {{-1.95, -4.43}, {+0.39, -1.28}};  // inclined, sitting at 10, 40
    for (int k = 0; k < 2; ++k) {
      const double a = k ? 40 : 10;
      more += c2c7("inclined", a).posterior > c2c7("sitting", a).posterior;
      sign += (c2c7("inclined", a).anterior > 0) == (ant_data[0][k] > 0);
      sign += (c2c7("sitting", a).anterior > 0) == (ant_data[1][k] > 0);
    }
    EXPECT_EQ(mt.inclined_opens_more, more) << mt.model;
    EXPECT_EQ(mt.anterior_sign_right, sign) << mt.model;
    EXPECT_EQ(mt.anterior_cells, 4);
    EXPECT_NEAR(mt.rmse_inclined, res.rmse.at(mt.model).by_group.at("inclined") * 1e3, 1e-12);
  }
  EXPECT_GT(t.noise_rmse.at("sitting"), 0.1);
  std::ifstream rep(report);
  std::stringstream md;
  md << rep.rdbuf();
  EXPECT_NE(md.str().find("## Against the radiographs' targets"), std::string::npos);
}

TEST(FindingsStudy, SmallRunReportsEveryCheckWithNumbers) {
  if (!has_ode()) GTEST_SKIP() << "built without ODE";
  FindingsOptions o;
  o.engine = "ode";
  o.use_override = true;
  o.protocol_override = test_support::short_study_protocol();
  o.angles_deg = {10, 40};
  o.ch3_angles_deg = {10, 40};
  o.ch3_forces = {148};
  o.hip_angles_deg = {40};
  o.sensitivity_angles_deg = {40};
  o.out = out_dir("findings");
  o.jobs = 2;
  const FindingsResult r = run_findings_study(o);
  ASSERT_EQ(r.findings.size(), 9u);
  for (std::size_t i = 0; i < r.findings.size(); ++i) {
    EXPECT_EQ(r.findings[i].number, int(i) + 1);
    EXPECT_FALSE(r.findings[i].numbers.empty()) << i + 1;
  }
  EXPECT_TRUE(fs::exists(r.report_path));
  EXPECT_TRUE(fs::exists(o.out + "/findings.json"));
  const auto j = findings_json(r);
  EXPECT_EQ(j["findings"].size(), 9u);
  EXPECT_EQ(j["all_pass"].get<bool>(), r.all_pass());
  // Physics that holds at this size: the inclined device moves the head less
  // (check 6), and the sitting subject is more sensitive to the hip (check 7).
  EXPECT_TRUE(r.findings[5].pass) << r.findings[5].numbers;
  EXPECT_TRUE(r.findings[6].pass) << r.findings[6].numbers;
}

}  // namespace
