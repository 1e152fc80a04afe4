// One bad input per validation rule. Each test writes a copy of a shipped file
// with one change and asserts that the message names the element and the
// file:line of the change ("model2-....urdf:253: error: joint 'C45': ...").
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "traction/parse/model_io.hpp"

using namespace traction;
namespace fs = std::filesystem;

namespace {

std::string read_text(const std::string& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int line_of(const std::string& text, std::size_t pos) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

/// A copy of a shipped file with edits, written under the test binary dir.
class Variant {
 public:
  Variant(const std::string& name, const std::string& shipped = "model2.urdf")
      : text_(read_text(std::string(TRACTION_SOURCE_MODELS_DIR) + "/" + shipped)) {
    const fs::path dir = fs::path(TRACTION_TEST_BINARY_DIR) / "validation_tmp";
    fs::create_directories(dir);
    path_ = (dir / (name + fs::path(shipped).extension().string())).string();
  }
  /// Replaces the first occurrence of `from` (at or after `after`) by `to`;
  /// returns the line of the change.
  int replace(const std::string& from, const std::string& to, const std::string& after = "") {
    const std::size_t start = after.empty() ? 0 : text_.find(after);
    EXPECT_NE(start, std::string::npos) << after;
    const std::size_t pos = text_.find(from, start);
    EXPECT_NE(pos, std::string::npos) << "'" << from << "' not in the file";
    if (pos == std::string::npos) return -1;
    text_.replace(pos, from.size(), to);
    return line_of(text_, pos);
  }
  int line(const std::string& what) const { return line_of(text_, text_.find(what)); }
  Diagnostics validate(bool strict = false) {
    std::ofstream(path_) << text_;
    return validate_file(path_, LoadOptions{strict});
  }
  const std::string& path() const { return path_; }

 private:
  std::string text_, path_;
};

/// Asserts a diagnostic "path:line: severity: ..." naming `element` and saying `what`.
void expect_diag(const Diagnostics& d, const std::string& path, int line, const std::string& element,
                 const std::string& what, Severity sev = Severity::error) {
  const std::string where =
      path + ":" + std::to_string(line) + (sev == Severity::error ? ": error: " : ": warning: ");
  for (const auto& item : d.items()) {
    const std::string s = item.str();
    if (item.severity == sev && s.rfind(where, 0) == 0 && s.find(element) != std::string::npos &&
        s.find(what) != std::string::npos)
      return;
  }
  ADD_FAILURE() << "no diagnostic starting '" << where << "' with '" << element << "' and '" << what
                << "' in:\n"
                << d.str();
}

}  // namespace

TEST(Validation, TheShippedModel2IsClean) { EXPECT_TRUE(Variant("clean").validate().items().empty()); }

TEST(Validation, MalformedXml) {
  Variant v("malformed");
  const int line = v.replace("<traction version=\"1\">", "<traction version=\"1\"");
  const Diagnostics d = v.validate();
  ASSERT_EQ(d.error_count(), 1u) << d.str();
  EXPECT_NE(d.str().find("malformed XML"), std::string::npos) << d.str();
  EXPECT_GE(d.items()[0].loc.line, line);
}

TEST(Validation, UnknownElementWarnsAndIsAnErrorWhenStrict) {
  Variant v("unknown-element");
  const int line = v.replace("<sensor name=\"C23\"", "<sensr name=\"C23\"");
  const Diagnostics d = v.validate();
  EXPECT_FALSE(d.has_errors()) << d.str();
  expect_diag(d, v.path(), line, "traction", "unknown element <sensr>", Severity::warning);
  expect_diag(v.validate(true), v.path(), line, "traction", "unknown element <sensr>");
}

TEST(Validation, UnknownAttributeWarnsAndIsAnErrorWhenStrict) {
  Variant v("unknown-attribute");
  const int line = v.replace("k_neg=\"784.6 N/mm\"", "k_neg=\"784.6 N/mm\" stifness=\"1 N/mm\"");
  expect_diag(v.validate(), v.path(), line, "joint 'C45'", "unknown attribute 'stifness'", Severity::warning);
  expect_diag(v.validate(true), v.path(), line, "joint 'C45'", "unknown attribute 'stifness'");
}

TEST(Validation, MissingRequiredValue) {
  Variant v("missing-damping");
  const int line = v.replace("k_neg=\"784.6 N/mm\" damping=\"1.0 N.s/mm\"", "k_neg=\"784.6 N/mm\"");
  expect_diag(v.validate(), v.path(), line, "joint 'C45'", "missing required attribute 'damping'");
}

TEST(Validation, AValueWithoutAUnit) {
  Variant v("no-unit");
  const int line = v.replace("k_neg=\"784.6 N/mm\"", "k_neg=\"784.6\"");
  expect_diag(v.validate(), v.path(), line, "joint 'C45'", "has no unit");
}

TEST(Validation, AValueWithTheWrongUnit) {
  Variant v("wrong-unit");
  const int line = v.replace("k_neg=\"784.6 N/mm\"", "k_neg=\"784.6 Nm/deg\"");
  expect_diag(v.validate(), v.path(), line, "joint 'C45'", "expected a linear stiffness");
}

TEST(Validation, NegativeCompressionStiffness) {
  Variant v("negative-stiffness");
  const int line = v.replace("k_neg=\"784.6 N/mm\"", "k_neg=\"-784.6 N/mm\"");
  const Diagnostics d = v.validate();
  expect_diag(d, v.path(), line, "joint 'C45'", "compression stiffness (k_neg) must be > 0, got -784.6 N/mm");
  EXPECT_EQ(d.error_count(), 1u) << d.str();  // no follow-on errors
}

// Refused where the text is read (units.cpp), with the text and the expected
// dimension, and nothing else follows from it.
TEST(Validation, NonFiniteStiffness) {
  for (const char* value : {"nan", "inf", "-inf"}) {
    Variant v(std::string(value) + "-stiffness");
    const int line = v.replace("k=\"10 Nm/rad\"", "k=\"" + std::string(value) + " Nm/rad\"");
    const Diagnostics d = v.validate();
    expect_diag(d, v.path(), line, "joint 'hip'",
                "attribute 'k': '" + std::string(value) +
                    " Nm/rad' is not a finite number; expected a rotational stiffness (e.g. Nm/deg)");
    EXPECT_EQ(d.error_count(), 1u) << d.str();
  }
}

TEST(Validation, NegativeDamping) {
  Variant v("negative-damping");
  const int line =
      v.replace("damping=\"1.0 N.s/mm\"", "damping=\"-1.0 N.s/mm\"", "<joint name=\"C56\" group");
  expect_diag(v.validate(), v.path(), line, "joint 'C56'", "damping (damping) must be >= 0");
}

TEST(Validation, NegativeMass) {
  Variant v("negative-mass");
  v.replace("<mass value=\"0.23\"/>", "<mass value=\"-0.23\"/>", "<link name=\"C5\">");
  expect_diag(v.validate(), v.path(), v.line("<link name=\"C5\">"), "body 'C5'", "mass must be > 0");
}

TEST(Validation, NegativeInertia) {
  Variant v("negative-inertia");
  v.replace("ixx=\"0.0469\"", "ixx=\"-0.0469\"");
  expect_diag(v.validate(), v.path(), v.line("<link name=\"C0\">"), "body 'C0'", "inertia Ixx must be >= 0");
}

TEST(Validation, RomLowerBoundAboveUpper) {
  Variant v("rom-inverted");
  const int line =
      v.replace("<rom min=\"-5.5 deg\" max=\"4.5 deg\"/>", "<rom min=\"5.5 deg\" max=\"4.5 deg\"/>");
  expect_diag(v.validate(), v.path(), line, "joint 'C23'",
              "lower bound min 5.5 deg is above upper bound max 4.5 deg");
}

TEST(Validation, CurveMomentDecreasing) {
  Variant v("curve-moment");
  const int line = v.replace("moment=\"-1.", "moment=\"-9.", "<curve name=\"C23_theta\">");  // at -3 deg
  expect_diag(v.validate(), v.path(), line, "curve 'C23_theta'", "moment must be non-decreasing");
}

TEST(Validation, CurveAnglesNotIncreasing) {
  Variant v("curve-angle");
  const int line =
      v.replace("<point angle=\"-3 deg\"", "<point angle=\"-4 deg\"", "<curve name=\"C23_theta\">");
  expect_diag(v.validate(), v.path(), line, "curve 'C23_theta'", "angles must be strictly increasing");
}

TEST(Validation, UndefinedCurve) {
  Variant v("curve-undefined");
  const int line = v.replace("curve=\"C34_theta\"", "curve=\"C99_theta\"");
  expect_diag(v.validate(), v.path(), line, "joint 'C34'", "curve 'C99_theta' is not defined");
}

TEST(Validation, SensorNamesAMissingBody) {
  Variant v("sensor-body");
  const int line = v.replace("upper=\"C3\" lower=\"C4\"", "upper=\"C3\" lower=\"C9\"");
  expect_diag(v.validate(), v.path(), line, "sensor 'C34'", "lower body 'C9' does not exist");
}

TEST(Validation, LigamentNamesAMissingBody) {
  Variant v("ligament-body");
  const int line = v.replace("body_a=\"C4\" body_b=\"C5\"", "body_a=\"C4\" body_b=\"C55\"");
  expect_diag(v.validate(), v.path(), line, "ligament 'C45'", "body_b body 'C55' does not exist");
}

TEST(Validation, ContactNamesAMissingBody) {
  Variant v("contact-body");
  const int line = v.replace("body=\"trunk\" at=\"-0.260 0.800 m\"", "body=\"torso\" at=\"-0.260 0.800 m\"");
  expect_diag(v.validate(), v.path(), line, "contact 'back_lower'", "body 'torso' does not exist");
}

TEST(Validation, JointNamesAMissingBody) {
  Variant v("joint-body");
  v.replace("<parent link=\"C5\"/>", "<parent link=\"C55\"/>");
  expect_diag(v.validate(), v.path(), v.line("<joint name=\"C45\" type"), "joint 'C45'",
              "parent body 'C55' does not exist");
}

TEST(Validation, BodyWithTwoParents) {
  Variant v("two-parents");
  const int line = v.replace(
      "  <traction version=\"1\">",
      "  <joint name=\"extra\" type=\"fixed\"><parent link=\"trunk\"/><child link=\"C5\"/></joint>\n"
      "  <traction version=\"1\">");
  expect_diag(v.validate(), v.path(), line, "joint 'extra'", "body 'C5' has two parents: joint 'C56'");
}

TEST(Validation, JointsFormingALoop) {
  Variant v("loop");
  v.replace("<parent link=\"trunk\"/>\n    <child link=\"C7\"/>",
            "<parent link=\"C6\"/>\n    <child link=\"C7\"/>");
  expect_diag(v.validate(), v.path(), v.line("<joint name=\"C67\" type"), "joint 'C67'",
              "joints form a loop: C7T1 -> C67");
}

TEST(Validation, ExactlyOneBaseBody) {
  Variant v("two-bases");
  v.replace(
      "  <link name=\"trunk\">",
      "  <link name=\"stray\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" "
      "ixz=\"0\" iyz=\"0\"/></inertial></link>\n  <link name=\"trunk\">");
  expect_diag(
      v.validate(), v.path(), v.line("<robot name"), "model 'model2'",
      "exactly one base body is required (a body that is no joint's child), found 2: lower_body, stray");
}

TEST(Validation, UnknownVersion) {
  Variant v("version");
  const int line = v.replace("<traction version=\"1\">", "<traction version=\"7\">");
  expect_diag(v.validate(), v.path(), line, "traction", "unsupported format version '7' (supported: 1)");
}

TEST(Validation, DofTheJointTypeDoesNotHave) {
  Variant v("dof-kind");
  const int line = v.replace("<joint name=\"hip\" group=\"hip\">",
                             "<joint name=\"hip\" group=\"hip\"><dof name=\"shear\" mode=\"free\"/>");
  expect_diag(v.validate(), v.path(), line, "joint 'hip'", "dof 'shear' does not exist on a revolute joint");
}

TEST(Validation, TractionJointNotInTheUrdf) {
  Variant v("joint-unknown");
  const int line = v.replace("<joint name=\"hip\" group=\"hip\">", "<joint name=\"hips\" group=\"hip\">");
  const Diagnostics d = v.validate();
  expect_diag(d, v.path(), line, "joint 'hips'", "no such joint in the model");
  expect_diag(d, v.path(), v.line("<joint name=\"hip\" type"), "joint 'hip'", "its DOFs are free",
              Severity::warning);
}

TEST(Validation, EveryProblemIsReportedAtOnce) {
  Variant v("many");
  v.replace("k_neg=\"784.6 N/mm\"", "k_neg=\"-784.6 N/mm\"");
  v.replace("upper=\"C3\" lower=\"C4\"", "upper=\"C3\" lower=\"C9\"");
  v.replace("<mass value=\"0.23\"/>", "<mass value=\"-0.23\"/>");
  v.replace("<rom min=\"-5.5 deg\" max=\"4.5 deg\"/>", "<rom min=\"5.5 deg\" max=\"4.5 deg\"/>");
  EXPECT_EQ(v.validate().error_count(), 4u) << v.validate().str();
}

TEST(Validation, DeviceValuesAndVersion) {
  Variant v("device", "devices/inclined.xml");
  const int l1 = v.replace("stiffness=\"20000 N/m\"", "stiffness=\"-20000 N/m\"");
  const int l2 = v.replace("friction=\"0.5\"", "friction=\"0.5 N\"", "name=\"armrest\"");
  const int l3 = v.replace("<device version=\"1\"", "<device version=\"3\"");
  const Diagnostics d = v.validate();
  expect_diag(d, v.path(), l1, "plane 'backrest'", "stiffness must be > 0, got -20 N/mm");
  expect_diag(d, v.path(), l2, "plane", "must be a plain number");
  expect_diag(d, v.path(), l3, "device", "unsupported format version '3' (supported: 1)");
}

TEST(Validation, DerivedModelNamingAnUnknownScaleGroup) {
  Variant v("derived", "model1-ch5.xml");
  const int line = v.replace("<extends model=\"model1\"/>",
                             "<extends model=\"model1\"/><scale group=\"necks\" factor=\"2\"/>");
  expect_diag(v.validate(), v.path(), line, "scale", "rotational");  // lists the groups
}

TEST(Validation, CodeBuiltSpecsAreValidatedToo) {
  ModelSpec s;
  s.name = "coded";
  BodySpec a, b;
  a.name = "ground";
  a.is_base = true;
  b.name = "ground";  // twice
  b.mass = -1;
  s.bodies = {a, b};
  JointSpec j;
  j.name = "j";
  j.parent = "ground";
  j.child = "nowhere";
  j.group = "spine";
  j.kind = "planar";
  auto law = std::make_shared<LinearLaw>(1.0, 0.0);
  law->k = -5000;  // laws' members are public: validate checks them again
  j.dof(Dof::axial).mode = DofMode::spring;
  j.dof(Dof::axial).law = law;
  j.dof(Dof::theta).mode = DofMode::spring;  // no law
  s.joints = {j};
  Diagnostics d;
  Model::validate(s, d);
  const std::string all = d.str();
  for (const char* m :
       {"<code>: error: body 'ground': name is used twice", "body 'ground': mass must be > 0",
        "joint 'j': child body 'nowhere' does not exist",
        "joint 'j': dof 'axial': stiffness must be > 0, got -5 N/mm",
        "joint 'j': dof 'theta': mode 'spring' needs a force law", "halter body 'C0' does not exist"})
    EXPECT_NE(all.find(m), std::string::npos) << m << "\nin:\n" << all;
  EXPECT_THROW(Model::compile(s), ModelError);
}

TEST(Validation, ModelErrorListsEveryDiagnostic) {
  Variant v("throws");
  v.replace("k_neg=\"784.6 N/mm\"", "k_neg=\"-784.6 N/mm\"");
  v.validate();
  try {
    load_model(v.path());
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.diagnostics().error_count(), 1u);
    const std::string what = e.what();
    EXPECT_NE(what.find(v.path() + ":"), std::string::npos) << what;
    EXPECT_NE(what.find("joint 'C45'"), std::string::npos) << what;
  }
}
