// Derived model files written from a changed spec (discover --write-model):
// every built-in effect, applied to the shipped models, is written as a file
// extending the base and read back to the same spec; what a derived file
// cannot say is refused with the element named.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "traction/analysis/discrepancy.hpp"
#include "traction/analysis/effects.hpp"
#include "traction/parse/model_io.hpp"
#include "traction/parse/model_writer.hpp"

using namespace traction;

namespace {

ModelSpec write_and_read(const ModelSpec& base, const ModelSpec& changed, const std::string& extends,
                         const std::string& tag, std::string* text = nullptr) {
  DerivedModelFile f;
  f.extends = extends;
  f.name = "written-" + tag;
  f.description = "test";
  f.comment_lines = {"a comment -- with a double dash", "second line"};
  const std::string xml = derived_model_xml(base, changed, f);
  if (text) *text = xml;
  std::filesystem::create_directories(TRACTION_TEST_BINARY_DIR);
  const std::string path = std::string(TRACTION_TEST_BINARY_DIR) + "/written_" + tag + ".xml";
  std::ofstream(path) << xml;
  Diagnostics d;
  ModelSpec back = read_model_file(path, d);
  EXPECT_FALSE(d.has_errors()) << tag << "\n" << d.str();
  std::remove(path.c_str());
  return back;
}

std::vector<double> off_neutral(const Effect& e) {
  std::vector<double> v;
  for (const auto& p : e.parameters()) {
    const double far = p.step > 0 ? p.upper : p.lower;  // well inside the bounds, on the step's side
    v.push_back(p.neutral + 0.6 * (far - p.neutral));
  }
  return v;
}

}  // namespace

TEST(ModelWriter, EveryEffectRoundTripsThroughADerivedFile) {
  std::vector<EffectPtr> effects = effect_registry().all();  // the built-in and the physiology candidates
  for (const auto& e : physiology_effects()) effects.push_back(e);
  for (const char* model : {"model1-ch5", "model2"}) {
    const ModelSpec base = load_model_spec(model);
    int written = 0;
    for (const auto& e : effects) {
      if (!e->applicable(base).empty()) continue;
      ModelSpec changed = base;
      apply_effect(changed, *e, off_neutral(*e));
      ASSERT_FALSE(model_differences(base, changed).empty()) << model << " " << e->name();
      std::string xml;
      const ModelSpec back = write_and_read(base, changed, model, std::string(model) + "_" + e->name(), &xml);
      EXPECT_TRUE(model_differences(changed, back).empty())
          << model << " " << e->name() << ": " << model_differences(changed, back).front() << "\n"
          << xml;
      EXPECT_NE(xml.find("<extends model=\"" + std::string(model) + "\"/>"), std::string::npos);
      EXPECT_EQ(xml.find("-- with"), std::string::npos);  // no "--" inside a comment
      ++written;
    }
    EXPECT_GE(written, 14) << model;
  }
}

TEST(ModelWriter, SeveralEffectsTogetherAndNothingChanged) {
  const ModelSpec base = load_model_spec("model1-ch5");
  ModelSpec changed = base;
  for (const char* n :
       {"disc_stiffness_scale", "compression_stiffness", "posterior_ligaments", "cor_shift"}) {
    const auto e = effect_registry().get(n);
    apply_effect(changed, *e, off_neutral(*e));
  }
  const ModelSpec back = write_and_read(base, changed, "model1-ch5", "several");
  EXPECT_TRUE(model_differences(changed, back).empty());
  // Unchanged: a file with only <extends>.
  std::string xml;
  const ModelSpec same = write_and_read(base, base, "model1-ch5", "same", &xml);
  EXPECT_TRUE(model_differences(base, same).empty());
  EXPECT_EQ(xml.find("<joint"), std::string::npos);
}

TEST(ModelWriter, RefusesWhatADerivedFileCannotSay) {
  const ModelSpec base = load_model_spec("model2");
  ModelSpec changed = base;
  changed.bodies[1].mass *= 2;
  changed.ligaments.pop_back();
  DerivedModelFile f;
  f.extends = "model2";
  f.name = "bad";
  try {
    (void)derived_model_xml(base, changed, f);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& ex) {
    const std::string m = ex.what();
    EXPECT_NE(m.find("body " + base.bodies[1].name), std::string::npos) << m;
    EXPECT_NE(m.find("ligament " + base.ligaments.back().name + " is removed"), std::string::npos) << m;
  }
}

TEST(ModelWriter, ABlendCentredOnARestAngleRoundTrips) {
  // Regression: a theta law that is a sum of a linear law and a curve about
  // the same rest angle q0 != 0 (nonlinear_rotation after lordosis) had no
  // model-file form; it is written as one curve with that q0.
  const ModelSpec base = load_model_spec("model1-ch5");
  ModelSpec changed = base;
  for (const auto& e : physiology_effects())
    if (e->name() == "lordosis") apply_effect(changed, *e, {3.0});
  apply_effect(changed, *effect_registry().get("nonlinear_rotation"), {0.5});
  std::string xml;
  const ModelSpec back = write_and_read(base, changed, "model1-ch5", "lordotic_blend", &xml);
  EXPECT_TRUE(model_differences(changed, back).empty()) << model_differences(changed, back).front() << "\n"
                                                        << xml;
  EXPECT_NE(xml.find("law=\"curve\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("q0=\""), std::string::npos) << xml;
}
