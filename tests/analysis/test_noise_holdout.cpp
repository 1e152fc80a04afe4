// The data's own noise (per-value sigmas from the subjects' spread), the
// held-out folds, and the held-out rule of the naming step on a fake, instant
// predictor (no engine).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "traction/analysis/discrepancy.hpp"
#include "traction/analysis/noise.hpp"
#include "traction/parse/model_io.hpp"

using namespace traction;

namespace {

std::string data_dir() { return std::string(TRACTION_SOURCE_MODELS_DIR) + "/data"; }

std::vector<FitPoint> seed_grid() {
  return fit_points(read_measured_csv(resolve_data_path("segment_changes.csv")));
}

}  // namespace

TEST(NoiseFromSpread, ReadsTheSeedsTables) {
  const SpreadData s = read_spread(data_dir());
  EXPECT_EQ(s.rows.size(), 16u);
  EXPECT_EQ(s.subjects_in_mean.at("inclined"), 4);
  EXPECT_EQ(s.subjects_in_mean.at("sitting"), 5);
  for (const auto& r : s.rows) {
    if (r.device == "inclined" && r.side == "posterior" && r.angle_deg == 20) {
      EXPECT_NEAR(r.sd_table6, 0.97e-3, 1e-12);
      EXPECT_NEAR(r.sd_table14, 2.50 * 0.317 * 1e-3, 1e-12);  // 31.7% of 2.50 mm
    }
    if (r.side == "anterior") {
      EXPECT_EQ(r.sd_table14, 0.0);  // Table 14 is posterior only
    }
  }
}

TEST(NoiseFromSpread, PooledOverTheAngles) {
  // Per device and side, the rule's SD (the larger of Tables 6 and 14 at each
  // angle) pooled as the root mean square over the four angles.
  const SpreadData s = read_spread(data_dir());
  NoiseRule pooled;
  pooled.pool_angles = true;
  auto pts = seed_grid();
  const std::string words = apply_spread_sigmas(pts, s, pooled);
  EXPECT_NE(words.find("pooled over the angles"), std::string::npos) << words;
  const double ant = std::sqrt((0.27 * 0.27 + 1.40 * 1.40 + 1.46 * 1.46 + 1.29 * 1.29) / 4) * 1e-3;
  const double post = std::sqrt((0.16 * 0.16 + 0.97 * 0.97 + 0.79 * 0.79 + 0.19 * 0.19) / 4) * 1e-3;
  EXPECT_NEAR(rule_sd(s, "inclined", "anterior", 10, pooled), ant, 1e-12);
  EXPECT_NEAR(rule_sd(s, "inclined", "anterior", 10, NoiseRule{}), 0.27e-3, 1e-12);  // per angle
  for (const auto& p : pts)
    if (p.device == "inclined") {
      // Every angle of a side gets the same sigma: SD / sqrt(5) / sqrt(4 subjects).
      EXPECT_NEAR(p.sigma, (p.side == "anterior" ? ant : post) / std::sqrt(5.0) / 2.0, 1e-12)
          << p.side << " " << p.angle_deg;
    }
}

TEST(NoiseFromSpread, TheRule) {
  const SpreadData s = read_spread(data_dir());
  auto pts = seed_grid();
  const std::string words = apply_spread_sigmas(pts, s);
  EXPECT_NE(words.find("sqrt(5)"), std::string::npos) << words;
  for (const auto& p : pts) {
    if (p.device == "inclined" && p.side == "anterior" && p.angle_deg == 20) {
      EXPECT_NEAR(p.sigma, 1.40e-3 / std::sqrt(5.0) / std::sqrt(4.0), 1e-12);  // 0.313 mm
    }
    if (p.device == "inclined" && p.side == "posterior" && p.angle_deg == 10) {
      EXPECT_NEAR(p.sigma, 0.05e-3, 1e-15);  // 0.16 / sqrt(5) / 2 = 0.036 mm: the floor
    }
    if (p.device == "sitting" && p.side == "posterior" && p.angle_deg == 40) {
      EXPECT_NEAR(p.sigma, 1.77e-3 / 5.0, 1e-12);  // Table 6's 1.77 > Table 14's 1.08; n = 5
    }
  }
  // The larger of the two tables' spreads wins; the floor is a parameter.
  SpreadRow row{"inclined", "posterior", 10, 0.1e-3, 0.9e-3, 3};
  EXPECT_NEAR(spread_sigma(row, 4), 0.9e-3 / std::sqrt(5.0) / 2.0, 1e-15);
  NoiseRule high;
  high.floor_mm = 0.5;
  EXPECT_NEAR(spread_sigma(row, 4, high), 0.5e-3, 1e-15);
  // A point outside the seed's grid has no spread.
  std::vector<FitPoint> odd{{"inclined", "posterior", "C45", 25.0, 0.0, 1e-3}};
  EXPECT_THROW(apply_spread_sigmas(odd, s), std::invalid_argument);
}

TEST(Holdout, LeaveOneAngleOutAndCrossDeviceFolds) {
  const auto pts = seed_grid();
  const auto folds = holdout_folds(pts, {"angle", "device"});
  ASSERT_EQ(folds.size(), 6u);
  std::set<int> angle_tests;
  for (int k = 0; k < 4; ++k) {
    const auto& f = folds[k];
    EXPECT_EQ(f.scheme, "angle");
    EXPECT_EQ(f.test.size(), 20u);
    EXPECT_EQ(f.train.size(), 60u);
    for (int i : f.test) {
      EXPECT_EQ(pts[i].angle_deg, 10.0 * (k + 1)) << f.name;
      EXPECT_TRUE(angle_tests.insert(i).second);  // each point held out once
    }
    for (int i : f.train) EXPECT_NE(pts[i].angle_deg, 10.0 * (k + 1));
  }
  EXPECT_EQ(angle_tests.size(), pts.size());
  EXPECT_EQ(folds[0].name, "10 deg");
  EXPECT_EQ(folds[4].name, "inclined from sitting");
  EXPECT_EQ(folds[5].name, "sitting from inclined");
  for (int i : folds[5].test) EXPECT_EQ(pts[i].device, "sitting");
  for (int i : folds[5].train) EXPECT_EQ(pts[i].device, "inclined");
  EXPECT_THROW(holdout_folds(pts, {"segment"}), std::invalid_argument);
  std::vector<FitPoint> one_angle;
  for (const auto& p : pts)
    if (p.angle_deg == 10) one_angle.push_back(p);
  EXPECT_THROW(holdout_folds(one_angle, {"angle"}), std::invalid_argument);
  EXPECT_NO_THROW(holdout_folds(one_angle, {"device"}));
}

namespace {

// A fake, instant predictor: the posterior ligaments' strength moves every
// value in proportion to the angle (posterior opens, anterior closes).
std::vector<double> fake_predict(const ModelSpec& s, const std::vector<FitPoint>& pts) {
  double lig = 0;
  for (const auto& l : s.ligaments) lig += l.stiffness / 91.74e3 / 5;
  std::vector<double> y;
  for (const auto& p : pts) {
    const double side = p.side == "posterior" ? 1 : -1;
    y.push_back(1e-3 * (0.2 * side + lig * side * p.angle_deg / 40.0));
  }
  return y;
}

DiscoveryOptions fake_opts() {
  DiscoveryOptions o;
  o.effects = {"posterior_ligaments"};
  o.predictor = fake_predict;
  o.noise_mm = 0.02;
  o.bootstrap = 50;
  o.max_effects = 1;
  return o;
}

/// The base's prediction plus `gap_mm` x side at the angles in `at` only.
std::vector<FitPoint> data_with_gap(const ModelSpec& base, double gap_mm, std::set<double> at) {
  auto pts = seed_grid();
  const auto y = fake_predict(base, pts);
  for (std::size_t i = 0; i < pts.size(); ++i)
    pts[i].measured =
        y[i] + (at.count(pts[i].angle_deg) ? 1e-3 * gap_mm * (pts[i].side == "posterior" ? 1 : -1) : 0);
  return pts;
}

}  // namespace

TEST(HoldoutRule, RejectsAnEffectThatOnlyImprovesTheFit) {
  // The data differ from the base at 40° only. Ligaments (a change growing with
  // the angle) fit that in-sample, so the in-sample rule names them; but fitted
  // on three angles they predict a change at the held-out angles where there
  // is none, and nothing at 40° when 40° is held out: the held-out χ² rises.
  const ModelSpec base = load_model_spec("model1-ch5");
  const auto pts = data_with_gap(base, 0.3, {40});
  DiscoveryOptions o = fake_opts();
  const auto in_sample = discover(base, pts, o);
  ASSERT_EQ(in_sample.named.size(), 1u) << in_sample.stop_reason;
  EXPECT_EQ(in_sample.named[0].effect, "posterior_ligaments");
  o.holdout = {"angle", "device"};
  const auto r = discover(base, pts, o);
  EXPECT_TRUE(r.named.empty());
  ASSERT_EQ(r.rounds.size(), 1u);
  EXPECT_EQ(r.rounds[0].heldout_rejected, "posterior_ligaments");
  EXPECT_NE(r.stop_reason.find("held-out rule rejects posterior_ligaments"), std::string::npos)
      << r.stop_reason;
  ASSERT_GE(r.holdout.size(), 2u);
  EXPECT_EQ(r.holdout[0].model, "base");
  EXPECT_EQ(r.holdout[1].model, "base + posterior_ligaments");
  EXPECT_GT(r.holdout[1].chi2_angle, r.holdout[0].chi2_angle);
  // Cross-device transfer cannot tell here (both devices share the gap), and a
  // gain in one scheme does not buy a loss in another.
  EXPECT_LT(r.holdout[1].chi2_device, r.holdout[0].chi2_device);
  EXPECT_LT(r.holdout[1].chi2_in_sample, r.holdout[0].chi2_in_sample);  // better in-sample
  // The base has no free parameters: its held-out prediction is its prediction.
  EXPECT_NEAR(r.holdout[0].rmse_angle, r.holdout[0].rmse_in_sample, 1e-15);
  // Reported but not applied: the name stands.
  o.holdout_rule = false;
  const auto off = discover(base, pts, o);
  ASSERT_EQ(off.named.size(), 1u);
  EXPECT_FALSE(off.holdout.empty());
}

TEST(HoldoutRule, KeepsAnEffectThatPredicts) {
  // The same size of gap, but growing with the angle at every angle, as the
  // ligaments do: fitted on any three angles they predict the fourth.
  const ModelSpec base = load_model_spec("model1-ch5");
  auto pts = seed_grid();
  ModelSpec truth = base;
  apply_effect(truth, *effect_registry().get("posterior_ligaments"), {0.3});
  const auto y = fake_predict(truth, pts);
  for (std::size_t i = 0; i < pts.size(); ++i) pts[i].measured = y[i];
  DiscoveryOptions o = fake_opts();
  o.holdout = {"angle", "device"};
  const auto r = discover(base, pts, o);
  ASSERT_EQ(r.named.size(), 1u) << r.stop_reason;
  EXPECT_NEAR(r.named[0].values[0], 0.3, 1e-3);
  EXPECT_NE(r.named[0].holdout_note.find("kept"), std::string::npos) << r.named[0].holdout_note;
  ASSERT_GE(r.holdout.size(), 2u);
  EXPECT_LT(r.holdout[1].rmse_angle, 0.05 * r.holdout[0].rmse_angle);
  EXPECT_LT(r.holdout[1].rmse_device, 0.05 * r.holdout[0].rmse_device);
  for (const auto& f : r.holdout[1].folds)
    EXPECT_NEAR(f.values[0], 0.3, 1e-3) << f.name;  // refitted per fold
}

TEST(HoldoutRule, PerValueSigmasAreUsed) {
  const ModelSpec base = load_model_spec("model1-ch5");
  auto pts = data_with_gap(base, 0.1, {10, 20, 30, 40});
  for (auto& p : pts) p.sigma = p.device == "inclined" ? 0.05e-3 : 0.2e-3;
  DiscoveryOptions o = fake_opts();
  o.point_sigmas = true;
  o.sigma_rule = "test sigmas";
  o.max_effects = 0;
  const auto r = discover(base, pts, o);
  EXPECT_EQ(r.sigma_rule, "test sigmas");
  // chi2 = 40 values x (0.1/0.05)^2 + 40 x (0.1/0.2)^2
  EXPECT_NEAR(r.chi2_before, 40 * 4.0 + 40 * 0.25, 1e-6);
  EXPECT_NEAR(r.noise_mm, std::sqrt((0.05 * 0.05 + 0.2 * 0.2) / 2), 1e-12);
  pts[3].sigma = 0;
  EXPECT_THROW(discover(base, pts, o), std::invalid_argument);
}

TEST(HoldoutRule, ValidateHoldoutRefitsTheFreeParameters) {
  // A base parameter recalibrated per fold: ligament_scale on a model whose
  // ligaments are there (posterior_ligaments applied at 0.3), data at 0.6.
  ModelSpec base = load_model_spec("model1-ch5");
  apply_effect(base, *effect_registry().get("posterior_ligaments"), {0.3});
  auto pts = seed_grid();
  ModelSpec truth = load_model_spec("model1-ch5");
  apply_effect(truth, *effect_registry().get("posterior_ligaments"), {0.6});
  const auto y = fake_predict(truth, pts);
  for (std::size_t i = 0; i < pts.size(); ++i) pts[i].measured = y[i];
  DiscoveryOptions o = fake_opts();
  o.free = {"ligament_scale"};
  o.recalibration_evaluations = 8;
  const HoldoutSummary h = validate_holdout(base, pts, o);
  ASSERT_EQ(h.values.size(), 1u);
  EXPECT_NEAR(h.values[0], 2.0, 1e-3);
  EXPECT_EQ(h.folds.size(), 6u);
  EXPECT_LT(h.rmse_angle, 1e-6);
  EXPECT_LT(h.rmse_device, 1e-6);
}
