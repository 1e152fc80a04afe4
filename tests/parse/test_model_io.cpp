// Loading the shipped models and devices: every file loads cleanly, the values
// read are the spec's, and the sensor geometry gives 4.0 mm discs exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "traction/parse/model_io.hpp"

using namespace traction;

namespace {

const std::string kModels = TRACTION_SOURCE_MODELS_DIR;
const std::vector<std::string> kShippedModels{"model1", "model1-ch5", "model1-modified", "model2"};
constexpr double kDeg = 3.14159265358979323846 / 180.0;

const JointSpec& joint(const ModelPtr& m, const std::string& n) { return m->joint(m->joint_index(n)); }
const BodySpec& body(const ModelPtr& m, const std::string& n) { return m->body(m->body_index(n)); }

template <class Law>
const Law& law_of(const ModelPtr& m, const std::string& j, Dof d) {
  const auto* l = dynamic_cast<const Law*>(joint(m, j).dof(d).law.get());
  if (!l) throw std::runtime_error(j + " " + dof_name(d) + ": unexpected law");
  return *l;
}

std::filesystem::path temp_dir(const std::string& name) {
  const auto p = std::filesystem::path(TRACTION_TEST_BINARY_DIR) / "model_io_tmp" / name;
  std::filesystem::create_directories(p);
  return p;
}

void write(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

}  // namespace

TEST(ModelIo, EveryShippedModelReadsWithoutAnyDiagnostic) {
  for (const auto& name : kShippedModels) {
    Diagnostics d;
    const ModelSpec s = read_model_file(resolve_model_path(name), d);
    Model::validate(s, d);
    EXPECT_TRUE(d.items().empty()) << name << ":\n" << d.str();  // urdfdom ignored <traction> silently
    EXPECT_EQ(s.name, name);
    EXPECT_NO_THROW(load_model(name)) << name;
  }
}

TEST(ModelIo, EveryShippedDeviceLoads) {
  for (const char* name : {"sitting", "inclined"}) {
    EXPECT_TRUE(validate_file(resolve_device_path(name)).items().empty()) << name;
    EXPECT_EQ(load_device(name).name, name);
  }
}

TEST(ModelIo, ListsTheShippedFiles) {
  const auto models = list_models();
  for (const auto& n : kShippedModels)
    EXPECT_NE(std::find(models.begin(), models.end(), n), models.end()) << n;
  const auto devices = list_devices();
  EXPECT_NE(std::find(devices.begin(), devices.end(), "sitting"), devices.end());
  EXPECT_NE(std::find(devices.begin(), devices.end(), "inclined"), devices.end());
  EXPECT_EQ(file_kind(kModels + "/model2.urdf"), FileKind::model);
  EXPECT_EQ(file_kind(kModels + "/model1-ch5.xml"), FileKind::model);
  EXPECT_EQ(file_kind(kModels + "/devices/inclined.xml"), FileKind::device);
}

TEST(ModelIo, SensorsReadFourMillimetresAtTheReferencePose) {
  for (const auto& name : kShippedModels) {
    const ModelPtr m = load_model(name);
    ASSERT_EQ(m->spec().sensors.size(), 5u) << name;
    for (const auto& s : m->spec().sensors) {
      EXPECT_NEAR((s.ai_ref - s.as_ref).norm(), 0.004, 1e-9) << name << " " << s.name;
      EXPECT_NEAR((s.pi_ref - s.ps_ref).norm(), 0.004, 1e-9) << name << " " << s.name;
      EXPECT_GT(s.ai_ref.x(), s.pi_ref.x());  // anterior is +y
    }
  }
}

TEST(ModelIo, BodiesAreTheSpecs) {
  const ModelPtr m = load_model("model2");
  EXPECT_EQ(m->body_count(), 14);
  EXPECT_EQ(m->body(m->base_body()).name, "lower_body");
  EXPECT_DOUBLE_EQ(body(m, "C0").mass, 4.69);
  EXPECT_NEAR(body(m, "C0").inertia[0], 469.0e-4, 1e-15);
  EXPECT_NEAR(body(m, "trunk").inertia[1], 14090.8e-4, 1e-12);
  const std::vector<std::pair<std::string, double>> z{{"C7", 1.1400},  {"C6", 1.15815}, {"C5", 1.17555},
                                                      {"C4", 1.19305}, {"C3", 1.21105}, {"C2", 1.2302},
                                                      {"C1", 1.2450}};
  for (const auto& [n, zz] : z) {
    EXPECT_NEAR(body(m, n).com_ref.x(), -0.185, 1e-12) << n;
    EXPECT_NEAR(body(m, n).com_ref.y(), zz, 1e-12) << n;
  }
  EXPECT_NEAR((body(m, "C0").com_ref - Vec2(-0.130, 1.300)).norm(), 0, 1e-12);
  EXPECT_NEAR((body(m, "trunk").com_ref - Vec2(-0.170, 0.950)).norm(), 0, 1e-12);
  EXPECT_NEAR((body(m, "forearm_r").com_ref - Vec2(0.040, 0.740)).norm(), 0, 1e-12);
  EXPECT_NEAR(body(m, "upper_limb_l").x_ref, -0.19, 1e-12);
  EXPECT_NEAR(m->moving_mass(), 45.26, 1e-9);
}

TEST(ModelIo, Model1WeldsC0ToC2AndHasTwoDofsPerSpineJoint) {
  const ModelPtr m = load_model("model1");
  for (const char* n : {"C01", "C12", "C7T1"}) {
    EXPECT_EQ(joint(m, n).kind, "fixed") << n;
    EXPECT_EQ(joint(m, n).group, "fixed") << n;
  }
  for (const char* n : {"C23", "C34", "C45", "C56", "C67"}) {
    const JointSpec& j = joint(m, n);
    EXPECT_EQ(j.group, "spine");
    EXPECT_EQ(j.dof(Dof::shear).mode, DofMode::locked) << n;
    EXPECT_EQ(j.dof(Dof::axial).mode, DofMode::spring) << n;
    EXPECT_EQ(j.dof(Dof::theta).mode, DofMode::spring) << n;
    // COR at the upper vertebra's centre of mass [seed §3.2.4]
    EXPECT_NEAR((j.anchor_ref - body(m, j.child).com_ref).norm(), 0, 1e-12) << n;
    EXPECT_NEAR(law_of<LinearLaw>(m, n, Dof::theta).k, 1.5 / kDeg, 1e-9);
    EXPECT_NEAR(law_of<LinearLaw>(m, n, Dof::theta).c, 0.026 / kDeg, 1e-12);
    EXPECT_DOUBLE_EQ(law_of<LinearLaw>(m, n, Dof::axial).c, 1000.0);
  }
  EXPECT_DOUBLE_EQ(law_of<LinearLaw>(m, "C34", Dof::axial).k, 69800.0);
  const RangeLimit& rom = *joint(m, "C45").dof(Dof::theta).rom;
  EXPECT_NEAR(rom.q_min, -11.1 * kDeg, 1e-12);
  EXPECT_NEAR(rom.q_max, 8.9 * kDeg, 1e-12);
  EXPECT_NEAR(rom.k_lo, 100 * 1.5 / kDeg, 1e-6);  // 100 x the DOF's stiffness [docs/model-spec.md §4]
  EXPECT_NEAR(joint(m, "C23").dof(Dof::axial).rom->q_min, -0.0007, 1e-15);
  EXPECT_NEAR(joint(m, "C23").dof(Dof::axial).rom->q_max, 0.0011, 1e-15);
  EXPECT_TRUE(m->spec().ligaments.empty());
}

TEST(ModelIo, Model2JointsAndLawsAreTheSpecs) {
  const ModelPtr m = load_model("model2");
  for (const char* n : {"C01", "C12"}) {
    EXPECT_EQ(joint(m, n).kind, "revolute");
    EXPECT_EQ(joint(m, n).dof(Dof::shear).mode, DofMode::locked);
    EXPECT_EQ(joint(m, n).dof(Dof::axial).mode, DofMode::locked);
    EXPECT_EQ(joint(m, n).dof(Dof::theta).mode, DofMode::spring);
  }
  EXPECT_NEAR(joint(m, "C01").anchor_ref.y(), 1.2600, 1e-12);
  EXPECT_NEAR(joint(m, "C12").anchor_ref.y(), 1.2400, 1e-12);
  // COR at the disc centre: midway between C4's inferior and C5's superior endplate.
  EXPECT_NEAR(joint(m, "C45").anchor_ref.y(), (1.17555 + 0.00665) + 0.002, 1e-12);
  const auto& ax = law_of<BilinearLaw>(m, "C45", Dof::axial);
  EXPECT_DOUBLE_EQ(ax.k_pos, 66800.0);
  EXPECT_DOUBLE_EQ(ax.k_neg, 784600.0);
  const auto& sh = law_of<BilinearLaw>(m, "C23", Dof::shear);
  EXPECT_DOUBLE_EQ(sh.k_pos, 62000.0);
  EXPECT_DOUBLE_EQ(sh.k_neg, 50000.0);
  EXPECT_NEAR(joint(m, "C23").dof(Dof::shear).rom->q_max, 0.0015, 1e-15);
  // Curve: M_R (exp(2|q|/q_R) - 1) / (exp(2) - 1), x 10, at table points.
  const auto& th = law_of<CurveLaw>(m, "C34", Dof::theta);
  EXPECT_DOUBLE_EQ(th.scale, 10.0);
  EXPECT_NEAR(th.moment(-8.3 * kDeg), -6.0, 1e-6);
  EXPECT_NEAR(th.moment(6.7 * kDeg), 6.0, 1e-6);
  EXPECT_NEAR(th.moment(3.0 * kDeg), 6.0 * (std::exp(2 * 3.0 / 6.7) - 1) / (std::exp(2.0) - 1), 1e-6);
  EXPECT_NEAR(th.moment(0.0), 0.0, 1e-15);
  EXPECT_NEAR(law_of<CurveLaw>(m, "C01", Dof::theta).moment(12.5 * kDeg), 2.0, 1e-6);
  for (std::size_t i = 1; i < th.q_table().size(); ++i)
    EXPECT_LE(th.q_table()[i] - th.q_table()[i - 1], 0.5 * kDeg + 1e-12);
  // ROM limit of a curve: 100 x its (scaled) tangent at the bound.
  const RangeLimit& rom = *joint(m, "C34").dof(Dof::theta).rom;
  const auto& q = th.q_table();
  const auto& mm = th.m_table();
  EXPECT_NEAR(rom.k_lo, 100 * 10 * (mm[1] - mm[0]) / (q[1] - q[0]), 1e-6);
  EXPECT_NEAR(rom.c_hi, 0.026 / kDeg, 1e-12);
}

TEST(ModelIo, Model2LigamentsAndParameters) {
  const ModelPtr m = load_model("model2");
  const auto& s = m->spec();
  ASSERT_EQ(s.ligaments.size(), 5u);
  const LigamentSpec& c23 = s.ligaments[0];
  EXPECT_EQ(c23.body_a, "C2");
  EXPECT_EQ(c23.body_b, "C3");
  EXPECT_NEAR(c23.stiffness, 91740.0 * 0.75, 1e-9);
  EXPECT_NEAR(s.ligaments[4].stiffness, 84860.0 * 0.75, 1e-9);
  EXPECT_DOUBLE_EQ(c23.damping, 1000.0);
  EXPECT_NEAR((c23.point_a_ref - Vec2(-0.185 - 0.046, 1.2302)).norm(), 0, 1e-12);
  EXPECT_NEAR((c23.point_b_ref - Vec2(-0.185 - 0.054, 1.21105)).norm(), 0, 1e-12);
  ASSERT_EQ(s.parameters.size(), 2u);
  EXPECT_EQ(s.parameters[0].name, "rotational_scale");
  EXPECT_DOUBLE_EQ(s.parameters[0].value, 10.0);
  EXPECT_DOUBLE_EQ(s.parameters[1].value, 0.75);
}

TEST(ModelIo, BodyJointsContactsAndHalter) {
  const ModelPtr m = load_model("model2");
  const JointSpec& hip = joint(m, "hip");
  EXPECT_EQ(hip.group, "hip");
  EXPECT_NEAR((hip.anchor_ref - Vec2(-0.090, 0.700)).norm(), 0, 1e-12);
  EXPECT_DOUBLE_EQ(law_of<LinearLaw>(m, "hip", Dof::theta).k, 10.0);
  // 50 N·m·s/rad: changed from the spec's chosen 5 (docs/chosen-values.md).
  EXPECT_DOUBLE_EQ(law_of<LinearLaw>(m, "hip", Dof::theta).c, 50.0);
  EXPECT_NEAR(hip.dof(Dof::theta).rom->q_min, -20 * kDeg, 1e-12);
  EXPECT_EQ(joint(m, "shoulder_l").group, "shoulder");
  EXPECT_EQ(joint(m, "elbow_r").group, "elbow");
  EXPECT_NEAR((joint(m, "elbow_r").anchor_ref - Vec2(-0.170, 0.760)).norm(), 0, 1e-12);
  const auto& c = m->spec().contacts;
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0].plane, "backrest");
  EXPECT_NEAR((c[1].point_ref - Vec2(-0.260, 0.800)).norm(), 0, 1e-12);
  EXPECT_EQ(c[3].body, "forearm_r");
  const HalterSpec& h = m->spec().halter;
  EXPECT_EQ(h.body, "C0");
  EXPECT_EQ(h.mode, HalterMode::split);
  EXPECT_DOUBLE_EQ(h.chin_fraction, 0.2);  // [chosen], changed from 0.5: docs/chosen-values.md
  EXPECT_NEAR((h.chin_ref - Vec2(-0.050, 1.200)).norm(), 0, 1e-12);
  EXPECT_NEAR((h.occiput_ref - Vec2(-0.220, 1.280)).norm(), 0, 1e-12);
  EXPECT_NEAR((h.apex_ref - Vec2(-0.140, 1.550)).norm(), 0, 1e-12);
}

TEST(ModelIo, DerivedModelsChangeOnlyWhatTheySay) {
  const ModelPtr ch5 = load_model("model1-ch5");
  EXPECT_NEAR(law_of<LinearLaw>(ch5, "C56", Dof::theta).k, 14 / kDeg, 1e-9);
  EXPECT_NEAR(ch5->joint(ch5->joint_index("C56")).dof(Dof::theta).rom->k_hi, 1400 / kDeg, 1e-6);
  EXPECT_DOUBLE_EQ(law_of<LinearLaw>(ch5, "C56", Dof::axial).k, 68000.0);  // from model1
  const ModelPtr mod = load_model("model1-modified");
  const ModelPtr base = load_model("model1");
  EXPECT_DOUBLE_EQ(law_of<LinearLaw>(mod, "C67", Dof::axial).k, 26000.0);
  EXPECT_NEAR(law_of<LinearLaw>(mod, "C23", Dof::theta).k, 25 / kDeg, 1e-9);
  const RangeLimit& ax = *mod->joint(mod->joint_index("C23")).dof(Dof::axial).rom;
  EXPECT_NEAR(ax.q_min, -0.005, 1e-15);
  EXPECT_NEAR(ax.q_max, 0.002, 1e-15);
  EXPECT_DOUBLE_EQ(mod->joint(mod->joint_index("C45")).dof(Dof::theta).rom->q_max, 0.0);
  const Vec2 shift = joint(mod, "C45").anchor_ref - joint(base, "C45").anchor_ref;
  EXPECT_NEAR(shift.x(), 0.005, 1e-12);  // moved forward [chosen]
  EXPECT_NEAR(shift.y(), 0.0, 1e-12);
  EXPECT_EQ(mod->name(), "model1-modified");
}

TEST(ModelIo, ExtendsWithScaleAndSet) {
  const auto dir = temp_dir("extends");
  write(dir / "stiff.xml",
        "<traction version=\"1\" name=\"stiff\">\n"
        "  <extends model=\"model2\"/>\n"
        "  <scale group=\"rotational\" factor=\"2\"/>\n"
        "  <set name=\"C45.axial.k_neg\" value=\"700 N/mm\"/>\n"
        "</traction>\n");
  Diagnostics d;
  const ModelSpec s = read_model_file((dir / "stiff.xml").string(), d);
  ASSERT_FALSE(d.has_errors()) << d.str();
  const ModelPtr m = Model::compile(s);
  EXPECT_EQ(m->name(), "stiff");
  EXPECT_DOUBLE_EQ(law_of<CurveLaw>(m, "C23", Dof::theta).scale, 20.0);
  EXPECT_DOUBLE_EQ(law_of<BilinearLaw>(m, "C45", Dof::axial).k_neg, 700000.0);
}

TEST(ModelIo, ToneResistsOneSideOrBoth) {
  const auto dir = temp_dir("tone");
  auto file = [&](const std::string& resists) {
    write(dir / "t.xml",
          "<traction version=\"1\" name=\"t\">\n"
          "  <extends model=\"model2\"/>\n"
          "  <tone name=\"head_tone\" body=\"C0\" reference=\"trunk\" stiffness=\"1 Nm/deg\" "
          "damping=\"0.2 Nm.s/deg\"" +
              resists +
              "/>\n"
              "</traction>\n");
    return (dir / "t.xml").string();
  };
  Diagnostics d;
  EXPECT_EQ(read_model_file(file(""), d).tones.at(0).resists, ToneSide::both);
  EXPECT_EQ(read_model_file(file(" resists=\"extension\""), d).tones.at(0).resists, ToneSide::extension);
  EXPECT_EQ(read_model_file(file(" resists=\"flexion\""), d).tones.at(0).resists, ToneSide::flexion);
  ASSERT_FALSE(d.has_errors()) << d.str();
  const Diagnostics bad = validate_file(file(" resists=\"sideways\""));
  ASSERT_TRUE(bad.has_errors());
  EXPECT_NE(bad.str().find("t.xml:3"), std::string::npos) << bad.str();
  EXPECT_NE(bad.str().find("sideways"), std::string::npos) << bad.str();
  EXPECT_NE(bad.str().find("extension"), std::string::npos) << bad.str();
}

TEST(ModelIo, ExtendsCycleIsReported) {
  const auto dir = temp_dir("cycle");
  write(dir / "a.xml", "<traction version=\"1\" name=\"a\">\n  <extends model=\"b\"/>\n</traction>\n");
  write(dir / "b.xml", "<traction version=\"1\" name=\"b\">\n  <extends model=\"a\"/>\n</traction>\n");
  const Diagnostics d = validate_file((dir / "a.xml").string());
  EXPECT_TRUE(d.has_errors());
  EXPECT_NE(d.str().find("cycle"), std::string::npos) << d.str();
}

TEST(ModelIo, SearchPathPrefersTractionModelPath) {
  const auto dir = temp_dir("search");
  std::filesystem::copy_file(kModels + "/model1.urdf", dir / "mine.urdf",
                             std::filesystem::copy_options::overwrite_existing);
  ::setenv("TRACTION_MODEL_PATH", (dir.string() + ":/nonexistent").c_str(), 1);
  EXPECT_EQ(model_search_path().front(), dir.string());
  EXPECT_EQ(resolve_model_path("mine"), (dir / "mine.urdf").string());
  EXPECT_NE(resolve_model_path("model2").find("model2.urdf"), std::string::npos);  // then the source tree
  ::unsetenv("TRACTION_MODEL_PATH");
  try {
    resolve_model_path("no-such-model");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("looked for"), std::string::npos) << e.what();
  }
  EXPECT_NE(resolve_device_path("inclined").find("devices/inclined.xml"), std::string::npos);
}

TEST(ModelIo, DevicesAreTheSpecs) {
  const DeviceSpec sit = load_device("sitting"), inc = load_device("inclined");
  EXPECT_FALSE(sit.recline_by_angle);
  EXPECT_TRUE(inc.recline_by_angle);
  EXPECT_EQ(sit.pull, PullMode::rotated_forward);
  EXPECT_EQ(inc.pull, PullMode::vertical);
  for (const DeviceSpec* d : {&sit, &inc}) {
    EXPECT_NEAR((d->vertex_ref - Vec2(-0.230, 1.120)).norm(), 0, 1e-12);
    EXPECT_DOUBLE_EQ(d->pulley_distance,
                     0.0);  // fixed direction [chosen], changed from 0.5 m: docs/chosen-values.md
    EXPECT_NEAR(d->angle_min, 10 * kDeg, 1e-12);
    EXPECT_NEAR(d->angle_max, 40 * kDeg, 1e-12);
    EXPECT_DOUBLE_EQ(d->force_min, 60.0);
    EXPECT_DOUBLE_EQ(d->force_max, 200.0);
    ASSERT_EQ(d->planes.size(), 2u);
    EXPECT_EQ(d->planes[0].name, "backrest");
    EXPECT_NEAR((d->planes[0].normal - Vec2(1, 0)).norm(), 0, 1e-15);
    EXPECT_DOUBLE_EQ(d->planes[0].point.x(), -0.260);
    EXPECT_DOUBLE_EQ(d->planes[1].point.y(), 0.720);
    EXPECT_DOUBLE_EQ(d->planes[1].stiffness, 20000.0);
    EXPECT_DOUBLE_EQ(d->planes[1].damping, 500.0);
  }
  EXPECT_DOUBLE_EQ(sit.planes[0].friction, 0.0);
  EXPECT_DOUBLE_EQ(inc.planes[1].friction, 0.5);
}
