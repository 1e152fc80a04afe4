// The discrepancy workflow's step 5b (effects that only help together) and
// the next candidate after a held-out rejection, on fake (instant, linear)
// predictors whose answers are known in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "traction/analysis/discrepancy.hpp"
#include "traction/parse/model_io.hpp"

using namespace traction;

namespace {

/// The fake's three effect features of a spec, each 0 at model1-ch5:
/// posterior ligament strength, chin share shift, C4–C5 shear compliance (mm/N).
struct Features {
  double lig = 0, chin = 0, shear = 0;
};
Features features(const ModelSpec& s) {
  static const double base_chin = load_model_spec("model1-ch5").halter.chin_fraction;
  Features f;
  for (const auto& l : s.ligaments) f.lig += l.stiffness / 91.74e3 / 5;
  f.chin = s.halter.chin_fraction - base_chin;
  for (const auto& j : s.joints)
    if (j.name == "C45" && j.dof(Dof::shear).mode == DofMode::spring)
      if (auto* l = dynamic_cast<const LinearLaw*>(j.dof(Dof::shear).law.get())) f.shear = 1.0 / l->k * 1e3;
  return f;
}

struct Coords {
  double side, a, seg;  // ±1 (posterior +), angle / 40°, segment index - 4 (-2 ... 2)
};
Coords coords(const FitPoint& p) {
  return {p.side == "posterior" ? 1.0 : -1.0, p.angle_deg / 40.0, double(p.segment[1] - '0') - 4.0};
}

/// A fake predictor's values (m) from its value in mm at each point, given the
/// spec's features and the point's coordinates.
template <class Mm>
std::vector<double> per_point(const ModelSpec& s, const std::vector<FitPoint>& pts, Mm mm) {
  const Features f = features(s);
  std::vector<double> y;
  for (const auto& p : pts) y.push_back(1e-3 * mm(f, coords(p), p));
  return y;
}

// Over the seed's grid (2 devices x 4 angles x 2 sides x 5 segments) the
// patterns side, side*seg, (a - 0.625) and seg*(a - 0.625) are mutually
// orthogonal. Ligaments and chin share each move every value a lot along
// `side` and a little along a pattern of their own; at strength 0.6 and the chin shift that matches it
// their large parts cancel, so the change is the two small patterns: neither
// effect alone can fit it (each would bring its large part), the two together
// fit it exactly. Shear is a decoy along seg*(a - 0.625). (The ligament
// feature is the mean ligament stiffness over T12's C2-C3 value, so the chin
// shift that cancels strength 0.6 is computed, not assumed.)
std::vector<double> cancelling_pair(const ModelSpec& s, const std::vector<FitPoint>& pts) {
  return per_point(s, pts, [](const Features& f, const Coords& c, const FitPoint&) {
    return (0.2 * c.side + f.lig * (100 * c.side + c.side * c.seg) +
            f.chin * (-200 * c.side + 2 * (c.a - 0.625)) + f.shear * 40 * c.seg * (c.a - 0.625));
  });
}

std::vector<FitPoint> grid(const ModelSpec& truth, double noise_mm, std::uint64_t seed,
                           const DiscoveryOptions& o) {
  SynthOptions so;
  so.noise_mm = noise_mm;
  so.seed = seed;
  so.predictor = o.predictor;
  return fit_points(synthesize(truth, so));
}

DiscoveryOptions opts(decltype(DiscoveryOptions::predictor) predictor) {
  DiscoveryOptions o;
  o.effects = {"posterior_ligaments", "halter_split", "shear_freedom"};
  o.predictor = std::move(predictor);
  o.noise_mm = 0.1;
  o.bootstrap = 50;
  return o;
}

ModelSpec with(const ModelSpec& base, std::vector<std::pair<std::string, double>> effects) {
  ModelSpec s = base;
  for (const auto& [name, v] : effects) apply_effect(s, *effect_registry().get(name), {v});
  return s;
}

}  // namespace

TEST(PairStep, NamesTwoEffectsThatOnlyHelpTogether) {
  const ModelSpec base = load_model_spec("model1-ch5");
  DiscoveryOptions o = opts(cancelling_pair);
  const double chin = 0.5 * features(with(base, {{"posterior_ligaments", 0.6}})).lig;  // cancels 100 x lig
  ASSERT_GT(chin, 0.2);
  const auto pts = grid(with(base, {{"posterior_ligaments", 0.6}, {"halter_split", chin}}), 0.1, 7, o);
  // One at a time, nothing passes: each effect alone brings its large part.
  const auto alone = discover(base, pts, o);
  EXPECT_TRUE(alone.named.empty()) << alone.named[0].effect;
  EXPECT_NE(alone.stop_reason.find("no candidate passes"), std::string::npos) << alone.stop_reason;
  o.pairs = true;
  const auto r = discover(base, pts, o);
  ASSERT_EQ(r.named.size(), 1u) << r.stop_reason;
  EXPECT_EQ(r.named[0].effect, "posterior_ligaments+halter_split");
  ASSERT_EQ(r.named[0].values.size(), 2u);
  EXPECT_NEAR(r.named[0].values[0], 0.6, 0.01);
  EXPECT_NEAR(r.named[0].values[1], chin, 0.005);
  ASSERT_EQ(r.rounds.size(), 1u);  // the fit is then consistent with the noise
  EXPECT_EQ(r.rounds[0].named, "posterior_ligaments+halter_split");
  EXPECT_FALSE(r.rounds[0].pair_candidates.empty());
  EXPECT_NE(r.rounds[0].pair_decision.find("adds to"), std::string::npos) << r.rounds[0].pair_decision;
  EXPECT_NE(r.stop_reason.find("consistent with the noise"), std::string::npos) << r.stop_reason;
  EXPECT_LT(r.rmse_after.overall, 0.15e-3);  // the noise: 0.1 mm per value
  // The named model is the truth's spec: both effects applied.
  EXPECT_NEAR(r.final_spec.halter.chin_fraction, base.halter.chin_fraction + chin, 0.005);
  EXPECT_EQ(r.final_spec.ligaments.size(), 5u);
}

TEST(PairStep, NoHiddenEffectNamesNoPair) {
  const ModelSpec base = load_model_spec("model1-ch5");
  DiscoveryOptions o = opts(cancelling_pair);
  o.pairs = true;
  o.bootstrap = 0;
  int named = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed)
    named += !discover(base, grid(base, 0.1, seed, o), o).named.empty();
  EXPECT_LE(named, 2);  // nominal 5% family-wise per step
}

namespace {
// Ligaments and shear change the values along nearly the same pattern: the
// data cannot tell them apart, and both together fit no better than either.
std::vector<double> aliased(const ModelSpec& s, const std::vector<FitPoint>& pts) {
  return per_point(s, pts, [](const Features& f, const Coords& c, const FitPoint&) {
    return (0.2 * c.side + f.lig * 2 * c.side * c.a + f.shear * 40 * c.side * c.a * (1 + 0.01 * c.seg));
  });
}
}  // namespace

TEST(PairStep, AmbiguousEffectsAreNotMergedIntoAPair) {
  const ModelSpec base = load_model_spec("model1-ch5");
  DiscoveryOptions o = opts(aliased);
  o.effects = {"posterior_ligaments", "shear_freedom"};
  o.pairs = true;
  const auto r = discover(base, grid(with(base, {{"posterior_ligaments", 0.3}}), 0.0, 1, o), o);
  EXPECT_TRUE(r.named.empty()) << r.named[0].effect;
  ASSERT_EQ(r.rounds.size(), 1u);
  EXPECT_EQ(r.rounds[0].ambiguous.size(), 2u);
  EXPECT_NE(r.rounds[0].pair_decision.find("does not earn its place"), std::string::npos)
      << r.rounds[0].pair_decision;
  EXPECT_EQ(r.ambiguous.size(), 2u);  // still reported as the round's answer
}

namespace {
// The base misses 0.3 mm (posterior +, anterior -) at 40° only. Ligaments
// (growing with the angle at every angle) fit that best in-sample but predict
// a change where there is none; shear here acts at 40° only, with a segment
// pattern that fits the gap less well in-sample but predicts every held-out
// fold.
std::vector<double> gap_at_40(const ModelSpec& s, const std::vector<FitPoint>& pts) {
  return per_point(s, pts, [](const Features& f, const Coords& c, const FitPoint& p) {
    return (0.2 * c.side + f.lig * c.side * c.a +
            f.shear * 10 * c.side * (p.angle_deg == 40 ? 1 + c.seg : 0));
  });
}

DiscoveryOptions next_candidate_opts(decltype(DiscoveryOptions::predictor) predictor) {
  DiscoveryOptions o = opts(std::move(predictor));
  o.effects = {"posterior_ligaments", "shear_freedom"};
  o.noise_mm = 0.02;
  o.max_effects = 1;
  o.holdout = {"angle", "device"};
  return o;
}

/// The base's prediction plus 0.3 mm (posterior +, anterior -) at 40° only.
std::vector<FitPoint> base_with_gap_at_40(const ModelSpec& base, const DiscoveryOptions& o) {
  auto pts = grid(base, 0.0, 1, o);
  for (auto& p : pts)
    if (p.angle_deg == 40) p.measured += 0.3e-3 * (p.side == "posterior" ? 1 : -1);
  return pts;
}
}  // namespace

TEST(HoldoutRule, ChecksTheNextCandidateWhenItRejectsTheWinner) {
  const ModelSpec base = load_model_spec("model1-ch5");
  DiscoveryOptions o = next_candidate_opts(gap_at_40);
  const auto pts = base_with_gap_at_40(base, o);
  const auto r = discover(base, pts, o);
  ASSERT_EQ(r.rounds.size(), 1u);
  ASSERT_FALSE(r.rounds[0].candidates.empty());
  EXPECT_EQ(r.rounds[0].candidates[0].effect, "posterior_ligaments");  // the in-sample winner
  EXPECT_EQ(r.rounds[0].heldout_rejected, "posterior_ligaments");
  ASSERT_EQ(r.named.size(), 1u) << r.stop_reason;
  EXPECT_EQ(r.named[0].effect, "shear_freedom");
  EXPECT_EQ(r.named[0].holdout_note.rfind("shear_freedom: ", 0), 0u)
      << r.named[0].holdout_note;  // its own verdict
  EXPECT_NE(r.named[0].holdout_note.find(": kept"), std::string::npos) << r.named[0].holdout_note;
  EXPECT_EQ(r.named[0].holdout_note.find("posterior_ligaments"), std::string::npos)
      << r.named[0].holdout_note;
  EXPECT_NE(r.rounds[0].holdout.find("posterior_ligaments: "), std::string::npos);  // the round lists both
  // Its adjusted p is reported as in the full family, not in the family with
  // the rejected winner set aside (which would halve it here).
  double p_full = -1;
  for (const auto& c : r.rounds[0].candidates)
    if (c.effect == "shear_freedom") p_full = c.p_holm;
  const auto at = r.rounds[0].decision.find("adjusted p ");
  ASSERT_NE(at, std::string::npos) << r.rounds[0].decision;
  // With the winner set aside it is the only candidate left: no runner-up (not "leads by 1e49").
  EXPECT_NE(r.rounds[0].decision.find("no runner-up to lead"), std::string::npos) << r.rounds[0].decision;
  EXPECT_GE(std::stod(r.rounds[0].decision.substr(at + 11)), p_full * (1 - 1e-3)) << r.rounds[0].decision;
  // Off: the round stops at the rejection, as before.
  o.next_after_holdout_rejection = false;
  const auto first_only = discover(base, pts, o);
  EXPECT_TRUE(first_only.named.empty());
  EXPECT_EQ(first_only.rounds[0].heldout_rejected, "posterior_ligaments");
}

namespace {
// gap_at_40 with a shear effect that grows faster than its compliance: its
// linearised fit is not its real one.
std::vector<double> gap_at_40_curved(const ModelSpec& s, const std::vector<FitPoint>& pts) {
  return per_point(s, pts, [](const Features& f, const Coords& c, const FitPoint& p) {
    return (0.2 * c.side + f.lig * c.side * c.a +
            (f.shear + 30 * f.shear * f.shear) * 10 * c.side * (p.angle_deg == 40 ? 1 + c.seg : 0));
  });
}
}  // namespace

TEST(HoldoutRule, TheNextCandidateIsNamedOnARealFit) {
  // Regression: with refine_top 1 only the round's winner had a real fit; the
  // next candidate after its held-out rejection was named on its linearised
  // fit, and the model's residuals (predicted_after, chi2_after) were that
  // linearisation's, not a simulation's.
  const ModelSpec base = load_model_spec("model1-ch5");
  DiscoveryOptions o = next_candidate_opts(gap_at_40_curved);
  o.refine_top = 1;
  const auto r = discover(base, base_with_gap_at_40(base, o), o);
  ASSERT_EQ(r.rounds.size(), 1u);
  EXPECT_EQ(r.rounds[0].heldout_rejected, "posterior_ligaments");
  ASSERT_EQ(r.named.size(), 1u) << r.stop_reason;
  EXPECT_EQ(r.named[0].effect, "shear_freedom");
  // The final model's prediction is the predictor's at the final spec.
  const auto y = gap_at_40_curved(r.final_spec, r.points);
  ASSERT_EQ(y.size(), r.predicted_after.size());
  for (std::size_t i = 0; i < y.size(); ++i) EXPECT_NEAR(r.predicted_after[i], y[i], 1e-12) << i;
}

namespace {
// Two effects along overlapping patterns, found one per round: the second
// round's fit moves the first effect's value too (the polish of the joint fit).
std::vector<double> overlapping(const ModelSpec& s, const std::vector<FitPoint>& pts) {
  return per_point(s, pts, [](const Features& f, const Coords& c, const FitPoint&) {
    return (0.2 * c.side + f.lig * 2 * c.side * c.a + f.chin * 3 * c.side * c.a * c.a +
            f.shear * 40 * c.seg * (c.a - 0.625));
  });
}
}  // namespace

TEST(DiscoveryLogic, NamedValuesAreTheFinalModels) {
  // Regression: the values reported for an effect named in an earlier round
  // were those at its naming, not the final model's.
  const ModelSpec base = load_model_spec("model1-ch5");
  DiscoveryOptions o = opts(overlapping);
  o.noise_mm = 0.02;
  const auto pts = grid(with(base, {{"posterior_ligaments", 0.6}, {"halter_split", 0.3}}), 0.0, 1, o);
  for (int refit : {0, 10}) {
    o.refit_evaluations = refit;
    const auto r = discover(base, pts, o);
    ASSERT_EQ(r.named.size(), 2u) << r.stop_reason;
    ModelSpec again = base;
    for (const auto& ne : r.named) apply_effect(again, *effect_registry().get(ne.effect), ne.values);
    EXPECT_EQ(again.halter.chin_fraction, r.final_spec.halter.chin_fraction) << "refit " << refit;
    ASSERT_EQ(again.ligaments.size(), r.final_spec.ligaments.size());
    for (std::size_t i = 0; i < again.ligaments.size(); ++i)
      EXPECT_EQ(again.ligaments[i].stiffness, r.final_spec.ligaments[i].stiffness) << "refit " << refit;
  }
}

TEST(DiscoveryLogic, BoundFlagsAreTheFinalValues) {
  // Regression: the named values are the final model's, but their on-bound
  // flags were those at naming. Ligaments alone ask for more than their upper
  // bound (1.5) in round 1; once the chin share is added in round 2 they move
  // inside it.
  const ModelSpec base = load_model_spec("model1-ch5");
  DiscoveryOptions o = opts(overlapping);
  o.effects = {"posterior_ligaments", "halter_split"};
  o.noise_mm = 0.02;
  const auto pts = grid(with(base, {{"posterior_ligaments", 1.2}, {"halter_split", 0.3}}), 0.0, 1, o);
  const auto r = discover(base, pts, o);
  ASSERT_EQ(r.named.size(), 2u) << r.stop_reason;
  ASSERT_EQ(r.rounds.size(), 2u);
  ASSERT_EQ(r.rounds[0].named, "posterior_ligaments");
  EXPECT_TRUE(r.rounds[0].candidates[0].on_bound);  // at naming: on its upper bound
  for (const auto& ne : r.named) {
    const auto ps = effect_registry().get(ne.effect)->parameters();
    ASSERT_EQ(ne.on_bound.size(), ps.size());
    ASSERT_EQ(ne.bound_side.size(), ps.size());
    for (std::size_t j = 0; j < ps.size(); ++j) {
      const double span = ps[j].upper - ps[j].lower;
      const int side = ne.values[j] <= ps[j].lower + 1e-3 * span   ? -1
                       : ne.values[j] >= ps[j].upper - 1e-3 * span ? 1
                                                                   : 0;
      EXPECT_EQ(ne.bound_side[j], side) << ne.effect << " = " << ne.values[j];
      EXPECT_EQ(ne.on_bound[j], side != 0) << ne.effect << " = " << ne.values[j];
    }
  }
  EXPECT_NEAR(r.named[0].values[0], 1.2, 0.01);  // inside its bounds
  // Its interval was profiled at naming, about the bound: the record keeps
  // that value, and says the value moved since (the reports then say so).
  ASSERT_EQ(r.named[0].values_at_naming.size(), 1u);
  EXPECT_NEAR(r.named[0].values_at_naming[0], 1.5, 1e-3);
  EXPECT_TRUE(moved_since_naming(r.named[0]));
  EXPECT_FALSE(moved_since_naming(r.named[1]));  // named last, nothing moved it
}

TEST(DiscoveryLogic, FinalBaseValuesAreTheFinalModels) {
  // Step 1's recalibration is cut short (one evaluation), so later fits move
  // the base parameter on: the result reports both, and the final value with
  // the named effects reproduces the final model.
  ModelSpec base = load_model_spec("model1-ch5");
  apply_effect(base, *effect_registry().get("posterior_ligaments"), {0.3});
  DiscoveryOptions o = opts(overlapping);
  o.effects = {"halter_split", "shear_freedom"};
  o.noise_mm = 0.02;
  o.free = {"ligament_scale"};
  o.recalibration_evaluations = 1;
  o.refit_evaluations = 10;
  const auto pts = grid(
      with(load_model_spec("model1-ch5"), {{"posterior_ligaments", 0.6}, {"halter_split", 0.3}}), 0.0, 1, o);
  const auto r = discover(base, pts, o);
  ASSERT_EQ(r.recalibrated_values.size(), 1u);
  ASSERT_EQ(r.final_base_values.size(), 1u);
  ASSERT_FALSE(r.named.empty()) << r.stop_reason;
  ModelSpec again = base;
  free_parameter(base, "ligament_scale").apply(again, r.final_base_values[0]);
  for (const auto& ne : r.named) apply_effect(again, *effect_registry().get(ne.effect), ne.values);
  EXPECT_EQ(again.halter.chin_fraction, r.final_spec.halter.chin_fraction);
  ASSERT_EQ(again.ligaments.size(), r.final_spec.ligaments.size());
  for (std::size_t i = 0; i < again.ligaments.size(); ++i)
    EXPECT_DOUBLE_EQ(again.ligaments[i].stiffness, r.final_spec.ligaments[i].stiffness);
  EXPECT_NEAR(r.final_base_values[0], 2.0, 0.02);  // 0.6 / 0.3
}
