// The pair step's joint effect applies its second member after its first, so
// the second's applicability is checked on the model the first makes
// (src/analysis/discovery/pairs.cpp; a white-box test of the step's internal
// header), and lordosis acts on the sum law that nonlinear_rotation makes.
#include <gtest/gtest.h>

#include <numbers>

#include "../../src/analysis/discovery/discovery_steps.hpp"
#include "traction/analysis/effects.hpp"
#include "traction/parse/model_io.hpp"

using namespace traction;

namespace {
EffectPtr physiology(const std::string& name) {
  for (auto& e : physiology_effects())
    if (e->name() == name) return e;
  return nullptr;
}

constexpr const char* kMarker = "pair_order_marker";

/// Adds a tone element named kMarker (the structure a first member changes).
class AddsMarker final : public Effect {
 public:
  std::string name() const override { return "adds_marker"; }
  std::string summary() const override { return "adds a marker tone"; }
  std::string source() const override { return "test"; }
  std::vector<EffectParameter> parameters() const override { return {{"k", "", "", 0.0, 1.0, 0.0, 0.1}}; }
  void apply(ModelSpec& s, const std::vector<double>& v) const override {
    ToneSpec t;
    t.name = kMarker;
    t.stiffness = v[0];
    s.tones.push_back(t);
  }
};

/// Cannot act on a model with the marker.
class ForbidsMarker final : public Effect {
 public:
  std::string name() const override { return "forbids_marker"; }
  std::string summary() const override { return "needs a model without the marker"; }
  std::string source() const override { return "test"; }
  std::vector<EffectParameter> parameters() const override { return {{"k", "", "", 0.0, 1.0, 0.0, 0.1}}; }
  std::string applicable(const ModelSpec& s) const override {
    return const_cast<ModelSpec&>(s).find_tone(kMarker) ? "the marker is there" : "";
  }
  void apply(ModelSpec&, const std::vector<double>&) const override {}
};
}  // namespace

TEST(PairTerm, TheSecondMemberIsCheckedOnTheModelTheFirstMakes) {
  const ModelSpec s = load_model_spec("model1-ch5");
  const auto a = discovery::effect_term(std::make_shared<AddsMarker>());
  const auto b = discovery::effect_term(std::make_shared<ForbidsMarker>());
  ASSERT_EQ(a.effect->applicable(s), "");
  ASSERT_EQ(b.effect->applicable(s), "");  // each alone applies
  const std::string why = discovery::pair_term(a, b).effect->applicable(s);
  EXPECT_EQ(why, "after adds_marker: the marker is there");
  EXPECT_EQ(discovery::pair_term(b, a).effect->applicable(s), "");  // the other order applies
}

TEST(PairTerm, LordosisRecentresTheSumThatNonlinearRotationMakes) {
  const ModelSpec s = load_model_spec("model1-ch5");
  const EffectPtr nl = effect_registry().get("nonlinear_rotation");
  const EffectPtr lord = physiology("lordosis");
  ASSERT_TRUE(nl && lord);
  const auto pair = discovery::pair_term(discovery::effect_term(nl), discovery::effect_term(lord));
  ASSERT_EQ(pair.effect->applicable(s), "");
  ModelSpec t = s;
  apply_effect(t, *pair.effect, {0.5, 3.0});
  // C3-C4's theta law is a sum at rest at the 3° extension (+theta) rest angle.
  const JointSpec* j = t.find_joint("C34");
  ASSERT_TRUE(j && j->dof(Dof::theta).law);
  const auto& law = *j->dof(Dof::theta).law;
  EXPECT_EQ(law.kind(), "sum");
  const double q0 = 3.0 * std::numbers::pi / 180.0;
  EXPECT_NEAR(law.evaluate(q0, 0.0).force, 0.0, 1e-12);
  EXPECT_LT(law.evaluate(q0 + 0.01, 0.0).force, 0.0);  // restoring on either side
  EXPECT_GT(law.evaluate(q0 - 0.01, 0.0).force, 0.0);
}
