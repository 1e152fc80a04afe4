// The held-out study on a fake, instant predictor whose answer is known in
// closed form: every value is the measurement plus a constant offset set by
// the halter's chin share, so the shipped model misses by that offset, a
// refitted share removes it exactly (in sample and held out), and a share the
// bounds cannot reach is reported on its bound.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "studies/held_out.hpp"
#include "traction/analysis/discrepancy.hpp"
#include "traction/analysis/noise.hpp"
#include "traction/parse/measured_data.hpp"

using namespace traction;
using namespace traction::report;
namespace fs = std::filesystem;

namespace {

/// Measured + (chin share − target) mm at every value.
auto offset_predictor(double target) {
  return [target](const ModelSpec& s, const std::vector<FitPoint>& pts) {
    std::vector<double> y;
    for (const auto& p : pts) y.push_back(p.measured + 1e-3 * (s.halter.chin_fraction - target));
    return y;
  };
}

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// The data's values with the study's sigmas.
std::vector<FitPoint> points_with_sigmas() {
  auto pts = fit_points(read_measured_csv(resolve_data_path("segment_changes.csv")));
  const auto dir = fs::path(resolve_data_path("segment_changes.csv")).parent_path().string();
  apply_spread_sigmas(pts, read_spread(dir));
  return pts;
}

/// Σ (offset / σ)² over the data's values.
double chi2_of_offset(double offset_m) {
  double c = 0;
  for (const auto& p : points_with_sigmas()) c += (offset_m / p.sigma) * (offset_m / p.sigma);
  return c;
}

}  // namespace

TEST(HeldOutStudy, ParsesItsRows) {
  const auto a = parse_held_out_entry("model2");
  EXPECT_EQ(a.model, "model2");
  EXPECT_TRUE(a.free.empty());
  const auto b = parse_held_out_entry("model2:rotational_scale,scale:axial");
  EXPECT_EQ(b.model, "model2");
  ASSERT_EQ(b.free.size(), 2u);
  EXPECT_EQ(b.free[1], "scale:axial");
  EXPECT_EQ(held_out_entry_text(b), "model2:rotational_scale,scale:axial");
  EXPECT_THROW(parse_held_out_entry(":rotational_scale"), std::invalid_argument);
  EXPECT_THROW(parse_held_out_entry("model2:"), std::invalid_argument);
  EXPECT_THROW(parse_held_out_entry("model2:a,,b"), std::invalid_argument);
  for (const auto& e : default_held_out_entries())
    EXPECT_EQ(held_out_entry_text(parse_held_out_entry(held_out_entry_text(e))), held_out_entry_text(e));
}

TEST(HeldOutStudy, ShippedMissesByTheOffsetAndTheRefitRemovesItHeldOutToo) {
  HeldOutOptions o;
  o.entries = {{"model2", {}, "as shipped"}, {"model2", {"halter.chin_fraction"}, "chin share refitted"}};
  o.predictor = offset_predictor(0.35);  // model2's share is 0.2: 0.15 mm too low everywhere
  o.out = (fs::path(::testing::TempDir()) / "traction_held_out_study").string();
  fs::remove_all(o.out);
  const HeldOutResult r = compute_held_out(o);
  ASSERT_EQ(r.rows.size(), 2u);
  EXPECT_EQ(r.n_values, 80u);
  const auto& shipped = r.rows[0].summary;
  EXPECT_NEAR(shipped.rmse_in_sample, 0.15e-3, 1e-12);
  EXPECT_NEAR(shipped.rmse_angle, 0.15e-3, 1e-12);  // nothing to refit: held out = in sample
  EXPECT_NEAR(shipped.rmse_device, 0.15e-3, 1e-12);
  EXPECT_NEAR(shipped.chi2_in_sample, chi2_of_offset(0.15e-3), 1e-9 * shipped.chi2_in_sample);
  EXPECT_NEAR(r.rows[0].chi2_per_dof, shipped.chi2_in_sample / 80.0, 1e-12);
  double s2 = 0, s2_sitting = 0;
  for (const auto& p : points_with_sigmas()) {
    s2 += p.sigma * p.sigma / 80;
    if (p.device == "sitting") s2_sitting += p.sigma * p.sigma / 40;
  }
  EXPECT_NEAR(r.rms_sigma, std::sqrt(s2), 1e-15);
  EXPECT_NEAR(r.rms_sigma_by_device.at("sitting"), std::sqrt(s2_sitting), 1e-15);
  const auto& fitted = r.rows[1];
  ASSERT_EQ(fitted.summary.values.size(), 1u);
  EXPECT_NEAR(fitted.summary.values[0], 0.35, 1e-4);
  EXPECT_FALSE(fitted.on_bound[0]);
  EXPECT_LT(fitted.summary.rmse_in_sample, 1e-7);
  EXPECT_LT(fitted.summary.rmse_angle, 1e-7);
  EXPECT_LT(fitted.summary.rmse_device, 1e-7);
  EXPECT_EQ(fitted.summary.folds.size(), 6u);  // four angles, two devices
  EXPECT_NEAR(fitted.chi2_per_dof, fitted.summary.chi2_in_sample / 79.0, 1e-12);

  const std::string report = write_held_out_report(o, r);
  const std::string md = slurp(report);
  EXPECT_NE(md.find("| 1 | `model2`: as shipped | (none) |"), std::string::npos) << md;
  EXPECT_NE(md.find("halter.chin_fraction 0.35"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(fs::path(o.out) / "heldout_rmse.svg"));
  EXPECT_NE(slurp(o.out + "/results.json").find("\"on_bound\": false"), std::string::npos);
  // One line per row in sample plus one per fold, after the header.
  const std::string csv = slurp(o.out + "/results.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 7);
}

TEST(HeldOutStudy, AValueBeyondTheBoundsIsReportedOnItsBound) {
  HeldOutOptions o;
  o.entries = {{"model2", {"halter.chin_fraction"}, ""}};
  o.predictor = offset_predictor(1.3);  // a share cannot exceed 1
  o.out = (fs::path(::testing::TempDir()) / "traction_held_out_study_bound").string();
  const HeldOutResult r = compute_held_out(o);
  const auto& row = r.rows[0];
  EXPECT_NEAR(row.summary.values[0], 1.0, 1e-3);
  EXPECT_TRUE(row.on_bound[0]);
  EXPECT_NEAR(row.summary.rmse_in_sample, 0.3e-3, 1e-6);
  const std::string md = slurp(write_held_out_report(o, r));
  EXPECT_NE(md.find("halter.chin_fraction is fitted to its bound [0, 1]"), std::string::npos) << md;
  EXPECT_NE(md.find("(on its bound)"), std::string::npos);
}

TEST(HeldOutStudy, AnUnknownParameterNamesTheRow) {
  HeldOutOptions o;
  o.entries = {{"model2", {"no_such_parameter"}, ""}};
  o.predictor = offset_predictor(0.2);
  try {
    compute_held_out(o);
    FAIL() << "expected a throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("held-out row 1 (model2:no_such_parameter)"), std::string::npos)
        << e.what();
  }
}
