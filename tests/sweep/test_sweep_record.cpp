// Sweep result files: written and read back identically, damage detected; and
// the first format (flat, "traction-sweep-result/1") that earlier versions
// wrote is still read, by the parser and by a resumed sweep.
#include <gtest/gtest.h>

#include <unistd.h>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fixtures/test_engines.hpp"
#include "traction/sweep/sweep.hpp"

using namespace traction;
namespace fs = std::filesystem;

namespace {

/// Two files exactly as the first format's writer wrote them.
const char* const kFormat1Ok = R"V1({
  "format": "traction-sweep-result/1",
  "key": "0123456789abcdef",
  "input.model": "model2",
  "input.angle_rad": "0.5235987755982988",
  "input.tag.note": "a \"quoted\"\tvalue",
  "status": "ok",
  "angle_deg": 29.999999999999996,
  "force_N": 148,
  "dt_s": 0.002777777777777778,
  "substeps": 16,
  "segments": ["C23", "C34"],
  "change.C23.anterior_mm": 0.1,
  "change.C23.posterior_mm": 0.2,
  "change.C34.anterior_mm": -0.030000000000000002,
  "change.C34.posterior_mm": 300.00000000000006,
  "change.c2c7.anterior_mm": 0.06999999999999999,
  "change.c2c7.posterior_mm": 0.5,
  "change.upper_c2c4.anterior_mm": 0,
  "change.upper_c2c4.posterior_mm": 0,
  "change.lower_c4c7.anterior_mm": 0,
  "change.lower_c4c7.posterior_mm": 0,
  "baseline.C23.anterior_mm": 5,
  "baseline.C23.posterior_mm": 4,
  "baseline.C34.anterior_mm": 5.5,
  "baseline.C34.posterior_mm": 4.5,
  "movement.head_displacement_mm": 0,
  "movement.c2_displacement_mm": 0,
  "movement.c2_rotation_deg": 0,
  "movement.trunk_lean_deg": -0.5729577951308232,
  "movement.left_backrest": true,
  "end_state.max_body_speed_mm_s": null,
  "end_state.fastest_body": "C0",
  "settle.time_s": 2.5,
  "settle.max_body_speed_mm_s": 0,
  "settle.fastest_body": "",
  "settle.at_rest": true,
  "warnings": ["one", "two, with a comma"],
  "checksum": "fnv1a64:f0e48ddacfe3a11a"
}
)V1";
const char* const kFormat1Error = R"V1({
  "format": "traction-sweep-result/1",
  "key": "0123456789abcdef",
  "input.model": "model2",
  "status": "error",
  "error": "simulation diverged: body C3 left the box at t = 1.5 s",
  "checksum": "fnv1a64:dbd54da98df236d2"
}
)V1";

/// The record in kFormat1Ok.
SweepRecord example_record() {
  SweepRecord r;
  r.key = "0123456789abcdef";
  r.inputs = {{"model", "model2"}, {"angle_rad", "0.5235987755982988"}, {"tag.note", "a \"quoted\"\tvalue"}};
  r.ok = true;
  r.result.angle = deg2rad(30);
  r.result.force = 148;
  r.result.dt = 1.0 / 360;
  r.result.substeps = 16;
  r.result.changes.names = {"C23", "C34"};
  r.result.changes.segments = {{1e-4, 2e-4}, {-3e-5, 0.1 + 0.2}};
  r.result.baseline = {{5e-3, 4e-3}, {5.5e-3, 4.5e-3}};
  r.result.changes.c2c7 = {7e-5, 5e-4};
  r.result.movement.trunk_lean = -0.01;
  r.result.movement.left_backrest = true;
  r.result.max_body_speed_end = NAN;
  r.result.fastest_body_end = "C0";
  r.result.settle_time_s = 2.5;
  r.result.settled = true;
  r.result.warnings = {"one", "two, with a comma"};
  return r;
}

// ---- the first format's writer, as it was (to make files of that format) ------

std::string exact(double v) {
  if (!std::isfinite(v)) return "null";
  if (v == 0) return "0";
  char b[32];
  return std::string(b, std::to_chars(b, b + sizeof b, v).ptr);
}

std::string quote(const std::string& s) {
  std::string o = "\"";
  for (const char c : s) o += c == '"' ? "\\\"" : c == '\\' ? "\\\\" : c == '\t' ? "\\t" : std::string(1, c);
  return o + "\"";
}

std::string format1(const SweepRecord& rec) {
  std::string s = "{\n";
  auto raw = [&](const std::string& k, const std::string& v) { s += "  " + quote(k) + ": " + v + ",\n"; };
  auto num = [&](const std::string& k, double v) { raw(k, exact(v)); };
  auto list = [&](const std::string& k, const std::vector<std::string>& v) {
    std::string a = "[";
    for (std::size_t i = 0; i < v.size(); ++i) a += (i ? ", " : "") + quote(v[i]);
    raw(k, a + "]");
  };
  auto side = [&](const std::string& p, const SidePair& x) {
    num(p + ".anterior_mm", x.anterior * kMmPerM);
    num(p + ".posterior_mm", x.posterior * kMmPerM);
  };
  raw("format", quote("traction-sweep-result/1"));
  raw("key", quote(rec.key));
  for (const auto& [k, v] : rec.inputs) raw("input." + k, quote(v));
  raw("status", quote(rec.ok ? "ok" : "error"));
  if (!rec.ok) {
    raw("error", quote(rec.error));
  } else {
    const TrialResult& r = rec.result;
    num("angle_deg", rad2deg(r.angle));
    num("force_N", r.force);
    num("dt_s", r.dt);
    num("substeps", r.substeps);
    list("segments", r.changes.names);
    for (std::size_t i = 0; i < r.changes.names.size(); ++i)
      side("change." + r.changes.names[i], r.changes.segments[i]);
    side("change.c2c7", r.changes.c2c7);
    side("change.upper_c2c4", r.changes.upper);
    side("change.lower_c4c7", r.changes.lower);
    for (std::size_t i = 0; i < r.baseline.size(); ++i) side("baseline." + r.changes.names[i], r.baseline[i]);
    num("movement.head_displacement_mm", r.movement.head_displacement * kMmPerM);
    num("movement.c2_displacement_mm", r.movement.c2_displacement * kMmPerM);
    num("movement.c2_rotation_deg", rad2deg(r.movement.c2_rotation));
    num("movement.trunk_lean_deg", rad2deg(r.movement.trunk_lean));
    raw("movement.left_backrest", r.movement.left_backrest ? "true" : "false");
    num("end_state.max_body_speed_mm_s", r.max_body_speed_end * kMmPerM);
    raw("end_state.fastest_body", quote(r.fastest_body_end));
    num("settle.time_s", r.settle_time_s);
    num("settle.max_body_speed_mm_s", r.max_body_speed_settle * kMmPerM);
    raw("settle.fastest_body", quote(r.fastest_body_settle));
    raw("settle.at_rest", r.settled ? "true" : "false");
    list("warnings", r.warnings);
  }
  return s + "  \"checksum\": \"fnv1a64:" + hex64(fnv1a64(s)) + "\"\n}\n";
}

TEST(SweepRecord, FormatParseFormatIsIdenticalAndAnyChangeIsDetected) {
  const SweepRecord r = example_record();
  const std::string text = format_sweep_record(r);
  SweepRecord back;
  std::string why;
  ASSERT_TRUE(parse_sweep_record(text, back, &why)) << why;
  EXPECT_EQ(back.inputs, r.inputs);
  EXPECT_EQ(back.result.warnings, r.result.warnings);
  EXPECT_EQ(format_sweep_record(back), text);
  for (std::size_t i = 0; i < text.size(); i += 7) {
    std::string bad = text;
    bad[i] = bad[i] == 'x' ? 'y' : 'x';
    EXPECT_FALSE(parse_sweep_record(bad, back)) << "change at " << i << " not detected";
  }
  EXPECT_FALSE(parse_sweep_record(text.substr(0, text.size() - 1), back));
  SweepRecord err;
  err.key = r.key;
  err.error = "simulation diverged";
  ASSERT_TRUE(parse_sweep_record(format_sweep_record(err), back, &why)) << why;
  EXPECT_FALSE(back.ok);
  EXPECT_EQ(back.error, err.error);
}

/// The same number within an ulp or two (lengths go through mm in the files).
void expect_near_rel(double a, double b) { EXPECT_NEAR(a, b, 4e-16 * std::abs(b)) << a << " vs " << b; }

TEST(SweepRecordFormat1, FilesOfTheFirstFormatAreRead) {
  const SweepRecord want = example_record();
  ASSERT_EQ(format1(want), kFormat1Ok) << "the test's copy of the first writer is not faithful";
  SweepRecord r;
  std::string why;
  ASSERT_TRUE(parse_sweep_record(kFormat1Ok, r, &why)) << why;
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.key, want.key);
  EXPECT_EQ(r.inputs, want.inputs);
  EXPECT_EQ(r.result.model, "model2");  // from the inputs
  expect_near_rel(r.result.angle, want.result.angle);
  EXPECT_EQ(r.result.force, 148);
  EXPECT_EQ(r.result.substeps, 16);
  EXPECT_EQ(r.result.changes.names, want.result.changes.names);
  for (std::size_t i = 0; i < 2; ++i) {
    expect_near_rel(r.result.changes.segments[i].posterior, want.result.changes.segments[i].posterior);
    expect_near_rel(r.result.baseline[i].anterior, want.result.baseline[i].anterior);
  }
  expect_near_rel(r.result.changes.c2c7.posterior, want.result.changes.c2c7.posterior);
  expect_near_rel(r.result.movement.trunk_lean, want.result.movement.trunk_lean);
  EXPECT_TRUE(r.result.movement.left_backrest);
  EXPECT_TRUE(std::isnan(r.result.max_body_speed_end));
  EXPECT_EQ(r.result.fastest_body_end, "C0");
  EXPECT_TRUE(r.result.settled);
  EXPECT_EQ(r.result.warnings, want.result.warnings);
  // Written again it is a file of the current format with the same content.
  SweepRecord again;
  ASSERT_TRUE(parse_sweep_record(format_sweep_record(r), again, &why)) << why;
  EXPECT_EQ(again.inputs, r.inputs);
  EXPECT_EQ(again.result.changes.segments[1].posterior, r.result.changes.segments[1].posterior);
  EXPECT_EQ(again.result.baseline[1].posterior, r.result.baseline[1].posterior);
  EXPECT_EQ(again.result.warnings, r.result.warnings);
  // Damage is still detected, and so is an error record read.
  std::string bad = kFormat1Ok;
  bad[bad.find("0.2,")] = '9';
  EXPECT_FALSE(parse_sweep_record(bad, r, &why));
  EXPECT_EQ(why, "checksum mismatch");
  ASSERT_TRUE(parse_sweep_record(kFormat1Error, r, &why)) << why;
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "simulation diverged: body C3 left the box at t = 1.5 s");
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SweepRecordFormat1, AResumedSweepKeepsFilesOfTheFirstFormat) {
  SweepGrid g;
  g.devices = {"inclined", "sitting"};
  g.angles_deg = {30};
  g.protocols = {fixed_settle_protocol("short", 0.5, 0.1, 0.1, 1.0, 0.5)};
  g.engines = {test::fixed_step_engines().front()};
  const auto trials = expand_grid(g);
  const fs::path dir = fs::temp_directory_path() / ("traction_test_sweep_v1_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  SweepOptions o;
  o.out_dir = dir.string();
  const SweepSummary first = run_sweep(trials, o);
  ASSERT_TRUE(first.complete());
  const std::string csv = slurp(dir / "results.csv");
  for (const auto& rec : first.records) {  // as an earlier version would have left them
    std::ofstream(dir / "trials" / (rec.key + ".json"), std::ios::binary) << format1(rec);
    ASSERT_NE(slurp(dir / "trials" / (rec.key + ".json")).find("traction-sweep-result/1"), std::string::npos);
  }
  fs::remove(dir / "results.csv");
  const SweepSummary resumed = run_sweep(trials, o);
  EXPECT_EQ(resumed.computed, 0);
  EXPECT_EQ(resumed.corrupted, 0);
  EXPECT_EQ(resumed.skipped, static_cast<int>(trials.size()));
  EXPECT_EQ(slurp(dir / "results.csv"), csv);
  fs::remove_all(dir);
}

}  // namespace
