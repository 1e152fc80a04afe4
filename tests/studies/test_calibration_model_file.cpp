// The model file `traction calibrate --write-model` writes reads back to the
// fitted spec: a `<set>` carries the unit of its parameter's dimension (the
// reader refuses a bare number for a dimensional value), group scales are
// `<scale>`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "report/calibration_report.hpp"
#include "traction/analysis/calibration.hpp"
#include "traction/parse/model_io.hpp"
#include "traction/parse/model_writer.hpp"

using namespace traction;

TEST(CalibrationModelFile, EveryKindOfFreeParameterReadsBack) {
  const std::string base_path = std::string(TRACTION_SOURCE_MODELS_DIR) + "/model3-elements.xml";
  CalibrationProblem pb;
  pb.base = load_model_spec(base_path);
  const std::vector<std::pair<std::string, double>> fitted{
      {"rotational_scale", 2.5},      {"tone.head_tone.k", 140.0},       {"tone.head_tone.c", 12.0},
      {"muscle.follower.gain", 0.45}, {"muscle.follower.preload", 30.0}, {"halter.pretension", 12.0},
      {"halter.chin_fraction", 0.1},  {"halter.occiput_z", 1.27},        {"hip.theta.k", 7.5}};
  CalibrationResult r;
  for (const auto& [name, value] : fitted) {
    pb.free.push_back(free_parameter(pb.base, name));
    r.names.push_back(name);
    r.values.push_back(value);
    r.initial.push_back(pb.free.back().initial);
    r.lower.push_back(pb.free.back().lower);
    r.upper.push_back(pb.free.back().upper);
    r.std_errors.push_back(0.1);
    r.at_bound.push_back(false);
  }
  report::CalibrationRunInfo info;
  info.model = base_path;
  info.data = "test";
  info.engine = "none";
  info.protocol = "none";
  const std::string xml = report::calibrated_model_xml("fitted", pb, r, info);
  EXPECT_NE(xml.find("value=\"140 Nm/rad\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("value=\"12 N\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("value=\"0.1\""), std::string::npos) << xml;  // dimensionless: a plain number

  const auto dir = std::filesystem::path(TRACTION_TEST_BINARY_DIR) / "calibration_model_file";
  std::filesystem::create_directories(dir);
  const auto path = (dir / "fitted.xml").string();
  std::ofstream(path) << xml;
  Diagnostics d;
  const ModelSpec back = read_model_file(path, d);
  ASSERT_FALSE(d.has_errors()) << d.str() << "\n" << xml;
  const ModelSpec expected = apply_parameters(pb.base, pb.free, r.values);
  const auto diffs = model_differences(expected, back);
  EXPECT_TRUE(diffs.empty()) << diffs.front() << "\n" << xml;
}
