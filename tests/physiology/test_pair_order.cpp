// The pair step's joint effect applies its second member after its first, so
// the second's applicability is checked on the model the first makes
// (src/analysis/discovery/pairs.cpp; a white-box test of the step's internal
// header): nonlinear_rotation turns every theta law into a sum, on which
// lordosis cannot set a rest angle, while lordosis first and then
// nonlinear_rotation (centred on the rest angle) works.
#include <gtest/gtest.h>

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
}  // namespace

TEST(PairTerm, TheSecondMemberIsCheckedOnTheModelTheFirstMakes) {
  const ModelSpec s = load_model_spec("model1-ch5");
  const EffectPtr nl = effect_registry().get("nonlinear_rotation");
  const EffectPtr lord = physiology("lordosis");
  ASSERT_TRUE(nl && lord);
  ASSERT_EQ(nl->applicable(s), "");
  ASSERT_EQ(lord->applicable(s), "");
  const auto a = discovery::effect_term(nl), b = discovery::effect_term(lord);
  const std::string why = discovery::pair_term(a, b).effect->applicable(s);
  EXPECT_NE(why.find("after nonlinear_rotation"), std::string::npos) << why;
  const auto ok = discovery::pair_term(b, a);
  EXPECT_EQ(ok.effect->applicable(s), "");
  // That order applies: C3-C4's theta law ends as a sum that is at rest at
  // the 3° extension (+theta) rest angle.
  ModelSpec t = s;
  apply_effect(t, *ok.effect, {3.0, 0.5});
  const JointSpec* j = t.find_joint("C34");
  ASSERT_TRUE(j && j->dof(Dof::theta).law);
  EXPECT_EQ(j->dof(Dof::theta).law->kind(), "sum");
}
