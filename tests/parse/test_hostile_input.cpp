// Issue 14: hostile input gives a clear error (file, line, value, range) and
// never a crash, a hang or a silent nonsense model. Each test is one of the
// issue's reproducers.
#include <gtest/gtest.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "traction/model/plausibility.hpp"
#include "traction/parse/measured_data.hpp"
#include "traction/parse/model_io.hpp"

using namespace traction;
namespace fs = std::filesystem;

namespace {

fs::path dir() {
  const fs::path d = fs::path(TRACTION_TEST_BINARY_DIR) / "hostile";
  fs::create_directories(d);
  return d;
}

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = dir() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

/// Reads + validates a model file; returns all diagnostics as text.
Diagnostics check(const std::string& path) { return validate_file(path); }

bool has_error(const Diagnostics& d, const std::string& needle) {
  for (const auto& i : d.items())
    if (i.severity == Severity::error && i.str().find(needle) != std::string::npos) return true;
  return false;
}

std::string derived(const std::string& body, const std::string& base = "model1") {
  return "<traction version=\"1\" name=\"x\"><extends model=\"" + base + "\"/>" + body + "</traction>";
}

std::string chain_urdf(int links) {
  std::ostringstream s;
  s << "<robot name=\"chain\">\n<link name=\"l0\"/>\n";
  for (int i = 1; i < links; ++i)
    s << "<link name=\"l" << i
      << "\"><inertial><origin xyz=\"0 0 0\" rpy=\"0 0 0\"/><mass value=\"0.2\"/>"
         "<inertia ixx=\"1e-4\" iyy=\"1e-4\" izz=\"1e-4\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n"
      << "<joint name=\"j" << i << "\" type=\"revolute\"><parent link=\"l" << i - 1 << "\"/><child link=\"l"
      << i
      << "\"/><origin xyz=\"0 0 0.0001\" rpy=\"0 0 0\"/><axis xyz=\"1 0 0\"/>"
         "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";
  s << "</robot>\n";
  return s.str();
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// CPU seconds of this process since `c0` (the wall time depends on the machine's load).
double cpu_since(std::clock_t c0) { return double(std::clock() - c0) / CLOCKS_PER_SEC; }

std::string errors_of(const Diagnostics& d) {
  std::string s;
  for (const auto& i : d.items())
    if (i.severity == Severity::error && s.size() < 2000) s += i.str() + "\n";
  return s;
}

}  // namespace

// 1. An <extends> chain deeper than the limit: an error, no stack overflow.
TEST(HostileInput, ExtendsChainDeeperThanTheLimitIsAnError) {
  const int n = 3000;
  for (int i = 0; i < n; ++i)
    write(std::string("ext") + std::to_string(i) + ".xml",
          std::string("<traction version=\"1\" name=\"e") + std::to_string(i) + "\"><extends model=\"" +
              (i + 1 < n ? std::string("ext") + std::to_string(i + 1) : std::string("model1")) +
              "\"/></traction>");
  const Diagnostics d = check((dir() / "ext0.xml").string());
  EXPECT_TRUE(has_error(d, "more than 64 levels deep")) << d.str().substr(0, 2000);
}

// ... and a chain at the limit loads: 63 derived files over model1 (64 files,
// the deepest read at depth 64) compile to model1 with every level's change;
// one more level is refused, naming the limit.
TEST(HostileInput, ExtendsChainAtTheLimitLoads) {
  const auto chain = [](const std::string& prefix, int n) {
    for (int i = 0; i < n; ++i)
      write(prefix + std::to_string(i) + ".xml",
            "<traction version=\"1\" name=\"" + prefix + std::to_string(i) + "\"><extends model=\"" +
                (i + 1 < n ? prefix + std::to_string(i + 1) : std::string("model1")) +
                "\"/><parameter name=\"p" + std::to_string(i) + "\" value=\"" + std::to_string(i) +
                "\"/></traction>");
    return (dir() / (prefix + "0.xml")).string();
  };
  const std::string top = chain("ok", 63);
  const Diagnostics d = check(top);
  EXPECT_FALSE(d.has_errors()) << errors_of(d);
  const ModelPtr m = load_model(top);
  EXPECT_EQ(m->name(), "ok0");
  EXPECT_EQ(m->spec().bodies.size(), load_model("model1")->spec().bodies.size());
  EXPECT_EQ(m->spec().parameters.size(), load_model("model1")->spec().parameters.size() + 63);
  const Diagnostics over = check(chain("over", 64));
  EXPECT_TRUE(has_error(over, "more than 64 levels deep")) << errors_of(over);
}

// 2. Absurd but finite geometry is refused at load, with the range.
TEST(HostileInput, AnchorShiftBeyondTheRangeIsAnError) {
  const auto d = check(write("shift.xml", derived("<joint name=\"C56\" anchor_shift=\"1e300 0 mm\"/>")));
  EXPECT_TRUE(has_error(d, "anchor_shift")) << d.str();
  EXPECT_TRUE(has_error(d, "accepted range [-100, 100] mm")) << d.str();
  EXPECT_TRUE(has_error(d, "shift.xml:1")) << d.str();
  const auto d2 = check(write("shift1m.xml", derived("<joint name=\"C56\" anchor_shift=\"1000 0 mm\"/>")));
  EXPECT_TRUE(has_error(d2, "anchor shift")) << d2.str();
}

TEST(HostileInput, JointOriginFarAwayIsAnError) {
  std::string u = chain_urdf(3);
  u.replace(u.find("0 0 0.0001"), 10, "0 1.8e19 0");
  const auto d = check(write("far.urdf", u));
  EXPECT_TRUE(has_error(d, "position")) << d.str();
}

// 6. Sensor depth and link mass out of range.
TEST(HostileInput, SensorDepthAndTinyMassAreErrors) {
  const auto d =
      check(write("depth.xml", derived("<sensor name=\"C23\" upper=\"C2\" lower=\"C3\" depth=\"1e12 mm\" "
                                       "upper_height=\"14 mm\" lower_height=\"14 mm\"/>")));
  EXPECT_TRUE(has_error(d, "attribute 'depth'")) << d.str();
  std::string u = chain_urdf(3);
  u.replace(u.find("0.2"), 3, "1e-9");
  const auto d2 = check(write("tiny.urdf", u));
  EXPECT_TRUE(has_error(d2, "body mass")) << d2.str();
  EXPECT_TRUE(has_error(d2, "link 'l1'") || has_error(d2, "body 'l1'")) << d2.str();
}

// 7. <set> needs a unit of the parameter's dimension.
TEST(HostileInput, SetWithoutUnitOrWithTheWrongUnitIsAnError) {
  const auto a = check(write("set1.xml", derived("<set name=\"C45.axial.k_neg\" value=\"700\"/>", "model2")));
  EXPECT_TRUE(has_error(a, "has no unit")) << a.str();
  const auto b =
      check(write("set2.xml", derived("<set name=\"C45.axial.k_neg\" value=\"700 Nm/deg\"/>", "model2")));
  EXPECT_TRUE(has_error(b, "expected a linear stiffness")) << b.str();
  const auto c =
      check(write("set3.xml", derived("<set name=\"C45.axial.k_neg\" value=\"700 N/mm\"/>", "model2")));
  EXPECT_FALSE(c.has_errors()) << c.str();
  EXPECT_EQ(parameter_dimension(load_model("model2")->spec(), "C45.theta.k"), Dimension::rot_stiffness);
}

// 8. XML strictness: one root, no undefined entities, UTF-8, our words.
TEST(HostileInput, SecondRootUndefinedEntityAndInvalidUtf8AreErrors) {
  const auto a = check(write("roots.xml", derived("") + "\n<traction version=\"1\" name=\"y\"/>"));
  EXPECT_TRUE(has_error(a, "a second root element")) << a.str();
  EXPECT_TRUE(has_error(a, "roots.xml:2")) << a.str();
  const auto b = check(
      write("entity.xml", "<traction version=\"1\" name=\"x&foo;\"><extends model=\"model1\"/></traction>"));
  EXPECT_TRUE(has_error(b, "undefined entity '&foo;'")) << b.str();
  const auto c = check(
      write("utf8.xml", "<traction version=\"1\" name=\"x\xff\xfe\"><extends model=\"model1\"/></traction>"));
  EXPECT_TRUE(has_error(c, "not valid UTF-8")) << c.str();
  const auto e = check(
      write("broken.xml", "<traction version=\"1\" name=\"x\">\n<extends model=\"model1\">\n</traction>"));
  EXPECT_TRUE(has_error(e, "malformed XML")) << e.str();
  EXPECT_EQ(e.str().find("XML_ERROR"), std::string::npos) << e.str();
  EXPECT_EQ(e.str().find("ErrorID"), std::string::npos) << e.str();
}

TEST(HostileInput, LongNamesAreAnError) {
  const auto d = check(write(
      "long.xml", derived(std::string("<parameter name=\"") + std::string(300, 'a') + "\" value=\"1\"/>")));
  EXPECT_TRUE(has_error(d, "at most 256")) << d.str();
}

TEST(HostileInput, DeviceLimitsMustBeFiniteAndPlausible) {
  std::ifstream in(fs::path(TRACTION_SOURCE_MODELS_DIR) / "devices" / "inclined.xml");
  std::stringstream s;
  s << in.rdbuf();
  std::string t = s.str();
  t.replace(t.find("angle_max=\"40 deg\""), 18, "angle_max=\"inf deg\"");
  const auto d = check(write("inf_device.xml", t));
  EXPECT_TRUE(has_error(d, "angle_max")) << d.str();
  EXPECT_EQ(d.str().find("nan"), std::string::npos) << d.str();
}

// 4. A 20,000-link chain is refused (the body limit) and 100,000 <parameter>
// elements load. Wall and CPU times are printed, not asserted (the machine's
// load varies).
TEST(HostileInput, LargeFilesAreLinear) {
  const std::string big_path = write("chain20000.urdf", chain_urdf(20000));
  auto t0 = std::chrono::steady_clock::now();
  auto c0 = std::clock();
  const auto big = check(big_path);
  EXPECT_TRUE(has_error(big, "at most 10000 bodies")) << errors_of(big);
  std::printf("20000-link chain: rejected in %.3f s wall, %.3f s CPU\n", seconds_since(t0), cpu_since(c0));
  std::ostringstream p;
  for (int i = 0; i < 100000; ++i) p << "<parameter name=\"p" << i << "\" value=\"" << i << " mm\"/>\n";
  const std::string params_path = write("params.xml", derived(p.str()));
  t0 = std::chrono::steady_clock::now();
  c0 = std::clock();
  const auto params = check(params_path);
  EXPECT_FALSE(params.has_errors()) << errors_of(params);
  std::printf("100000 <parameter> elements: validated in %.3f s wall, %.3f s CPU\n", seconds_since(t0),
              cpu_since(c0));
}

// 9. The measured-data CSV.
namespace {
std::string csv_error(const std::string& text) {
  try {
    read_measured_csv(write("data.csv", text));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}
const char* kHead = "position,side,segment,angle_deg,change_mm\n";
}  // namespace

TEST(HostileInput, MeasuredCsvRejectsDuplicatesConflictsAndNonsense) {
  const std::string row = "inclined,anterior,C23,10,-0.33\n";
  EXPECT_NE(csv_error(kHead + row + row).find("given twice (first on line 2, same value)"),
            std::string::npos);
  EXPECT_NE(csv_error(kHead + row + "inclined,anterior,C23,10,40\n").find("with another value"),
            std::string::npos);
  EXPECT_NE(
      csv_error(kHead + std::string("inclined,anterior,C23,10,1e300\n")).find("outside the accepted range"),
      std::string::npos);
  EXPECT_NE(csv_error(kHead + std::string("inclined,anterior,C99,10,1\n")).find("data.csv:2"),
            std::string::npos);
  EXPECT_NE(csv_error("").find("empty"), std::string::npos);
  EXPECT_NE(csv_error(kHead).find("nothing to compare"), std::string::npos);
  EXPECT_EQ(csv_error(std::string("\xEF\xBB\xBF") + kHead + row), "");  // a BOM is fine
}

TEST(HostileInput, PlausibilityTableIsInEnumOrder) {
  const auto& t = plausibility_table();
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(static_cast<std::size_t>(t[i].quantity), i) << t[i].name;
    EXPECT_LE(t[i].min, t[i].warn_min) << t[i].name;
    EXPECT_LE(t[i].warn_min, t[i].warn_max) << t[i].name;
    EXPECT_LE(t[i].warn_max, t[i].max) << t[i].name;
  }
  EXPECT_NE(plausibility_error(Quantity::time_step, 1e-300).find("[1e-06, 0.1] s"), std::string::npos)
      << plausibility_error(Quantity::time_step, 1e-300);
  EXPECT_EQ(plausibility_error(Quantity::time_step, 1.0 / 360), "");
  EXPECT_NE(plausibility_warning(Quantity::body_mass, 0.005), "");
}

// Near the physical range: a value just inside it loads with a warning that
// names the value, the usual band and the accepted range; just outside it is
// an error. (anchor shift: usual 30 mm, accepted 100 mm; body mass: usual from
// 0.01 kg, accepted from 0.001 kg; device force: usual 500 N, accepted 2000 N.)
TEST(HostileInput, NearTheRangeIsAWarningNotAnError) {
  const auto warnings_of = [](const Diagnostics& d) {
    std::string s;
    for (const auto& i : d.items())
      if (i.severity == Severity::warning && i.message.find("is unusual") != std::string::npos)
        s += i.str() + "\n";
    return s;
  };
  const auto shift =
      check(write("near_shift.xml", derived("<joint name=\"C56\" anchor_shift=\"99 0 mm\"/>")));
  EXPECT_FALSE(shift.has_errors()) << errors_of(shift);
  EXPECT_NE(
      warnings_of(shift).find("near_shift.xml:1: warning: joint 'C56': attribute 'anchor_shift' (anchor "
                              "shift): 99 mm is unusual (usual range [-30, 30] mm, accepted [-100, 100] mm)"),
      std::string::npos)
      << shift.str();
  const auto over =
      check(write("over_shift.xml", derived("<joint name=\"C56\" anchor_shift=\"101 0 mm\"/>")));
  EXPECT_TRUE(has_error(over, "101 mm is outside the accepted range [-100, 100] mm")) << over.str();

  std::ifstream model1(fs::path(TRACTION_SOURCE_MODELS_DIR) / "model1.urdf");
  std::stringstream m1;
  m1 << model1.rdbuf();
  std::string u = m1.str();
  u.replace(u.find("<mass value=\"1.98\"/>"), 20, "<mass value=\"0.002\"/>");
  const auto light = check(write("near_mass.urdf", u));
  EXPECT_FALSE(light.has_errors()) << errors_of(light);
  EXPECT_NE(warnings_of(light).find("mass (body mass): 0.002 kg is unusual (usual range [0.01, 200] kg"),
            std::string::npos)
      << light.str();

  std::ifstream in(fs::path(TRACTION_SOURCE_MODELS_DIR) / "devices" / "inclined.xml");
  std::stringstream s;
  s << in.rdbuf();
  std::string t = s.str();
  const auto at = t.find("force_max=\"");
  ASSERT_NE(at, std::string::npos);
  t.replace(at, t.find('"', at + 11) + 1 - at, "force_max=\"1990 N\"");
  const auto dev = check(write("near_force.xml", t));
  EXPECT_FALSE(dev.has_errors()) << errors_of(dev);
  EXPECT_NE(warnings_of(dev).find("force_max (traction force): 1990 N is unusual (usual range [0, 500] N"),
            std::string::npos)
      << dev.str();
  // The table's boundaries: the accepted bound itself is a warning, beyond it an error.
  EXPECT_EQ(plausibility_error(Quantity::anchor_shift, 0.1), "");
  EXPECT_NE(plausibility_warning(Quantity::anchor_shift, 0.1), "");
  EXPECT_NE(plausibility_error(Quantity::anchor_shift, 0.1000001), "");
  EXPECT_EQ(plausibility_warning(Quantity::anchor_shift, 0.1000001), "");  // an error, not also a warning
}

// The shipped models and devices are inside every range, without warnings
// from the plausibility table.
TEST(HostileInput, ShippedFilesArePlausible) {
  for (const auto& e : fs::recursive_directory_iterator(TRACTION_SOURCE_MODELS_DIR)) {
    const auto ext = e.path().extension();
    if (ext != ".urdf" && ext != ".xml") continue;
    const auto d = check(e.path().string());
    EXPECT_FALSE(d.has_errors()) << d.str();
    for (const auto& i : d.items()) EXPECT_EQ(i.message.find("is unusual"), std::string::npos) << i.str();
  }
}
