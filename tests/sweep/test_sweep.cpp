// Sweeps: result files byte-identical whatever the thread count, resumable,
// corrupted files detected and recomputed.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "fixtures/test_engines.hpp"
#include "traction/parse/model_io.hpp"
#include "traction/sweep/sweep.hpp"

using namespace traction;
namespace fs = std::filesystem;

namespace {

/// As test_batch.cpp: 0.5 s settle, 1 s ramp, 0.5 s hold.
Protocol short_protocol() { return fixed_settle_protocol("short", 0.5, 0.1, 0.1, 1.0, 0.5); }

std::vector<std::string> engines() {
  return test::fixed_step_engines();  // Simbody: tests/consistency, closed form
}

/// Model 2 in both devices on every engine, and a stiffer variant.
SweepGrid small_grid() {
  SweepGrid g;
  g.devices = {"inclined", "sitting"};
  g.angles_deg = {40};
  g.protocols = {short_protocol()};
  g.engines = engines();
  g.variants = {ParameterVariant{}, ParameterVariant{{{"axial", 2.0}}, {}}};
  return g;
}

std::string temp_dir(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("traction_test_sweep_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  return p.string();
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// trials/*.json and results.csv by name.
std::map<std::string, std::string> result_files(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir + "/trials"))
    out[e.path().filename().string()] = slurp(e.path());
  out["results.csv"] = slurp(dir + "/results.csv");
  return out;
}

void expect_same_files(const std::map<std::string, std::string>& a,
                       const std::map<std::string, std::string>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, content] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(content == b.at(name)) << name << " differs";
  }
}

class Sweep : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    trials_ = new std::vector<SweepTrial>(expand_grid(small_grid()));
    ref_dir_ = new std::string(temp_dir("ref"));
    SweepOptions o;
    o.out_dir = *ref_dir_;
    o.jobs = 1;
    ref_ = new SweepSummary(run_sweep(*trials_, o));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*ref_dir_);
    delete trials_;
    delete ref_dir_;
    delete ref_;
  }
  static std::vector<SweepTrial>* trials_;
  static std::string* ref_dir_;
  static SweepSummary* ref_;
};
std::vector<SweepTrial>* Sweep::trials_ = nullptr;
std::string* Sweep::ref_dir_ = nullptr;
SweepSummary* Sweep::ref_ = nullptr;

TEST_F(Sweep, ReferenceRunIsCompleteAndRecordsMatchTheTrials) {
  const std::size_t n = 2 * 2 * engines().size();
  ASSERT_EQ(trials_->size(), n);
  EXPECT_EQ(ref_->total, static_cast<int>(n));
  EXPECT_EQ(ref_->computed, static_cast<int>(n));
  EXPECT_EQ(ref_->failed, 0);
  EXPECT_TRUE(ref_->complete());
  ASSERT_EQ(ref_->records.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    const SweepRecord& r = ref_->records[i];
    EXPECT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.key, sweep_key((*trials_)[i]));
    EXPECT_EQ(r.result.engine, (*trials_)[i].spec.engine);
    EXPECT_EQ(r.result.device, (*trials_)[i].spec.device.name);
    EXPECT_EQ(r.result.changes.names.size(), 5u);
    EXPECT_GT(r.result.changes.c2c7.posterior, 0.0) << "traction separates the discs";
  }
  EXPECT_TRUE(fs::exists(*ref_dir_ + "/results.csv"));
  EXPECT_TRUE(fs::exists(*ref_dir_ + "/timing.csv"));
}

TEST_F(Sweep, TwoThreadsGiveByteIdenticalFiles) {
  const std::string dir = temp_dir("two");
  SweepOptions o;
  o.out_dir = dir;
  o.jobs = 2;
  const SweepSummary s = run_sweep(*trials_, o);
  EXPECT_EQ(s.computed, ref_->total);
  expect_same_files(result_files(*ref_dir_), result_files(dir));
  fs::remove_all(dir);
}

TEST_F(Sweep, ARestartSkipsWhatIsDone) {
  SweepOptions o;
  o.out_dir = *ref_dir_;
  o.jobs = 2;
  const auto before = result_files(*ref_dir_);
  const SweepSummary s = run_sweep(*trials_, o);
  EXPECT_EQ(s.computed, 0);
  EXPECT_EQ(s.skipped, ref_->total);
  expect_same_files(before, result_files(*ref_dir_));
}

TEST_F(Sweep, CorruptedFilesAreDetectedAndRecomputed) {
  const std::string dir = temp_dir("corrupt");
  fs::copy(*ref_dir_, dir, fs::copy_options::recursive);
  const auto ref = result_files(*ref_dir_);
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir + "/trials")) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 4u);
  {  // a torn write: the first half only
    const std::string c = slurp(files[0]);
    std::ofstream(files[0], std::ios::binary | std::ios::trunc) << c.substr(0, c.size() / 2);
  }
  {  // one digit changed in the middle
    std::string c = slurp(files[1]);
    const std::size_t p = c.find("_mm\": ") + 7;
    c[p] = c[p] == '1' ? '2' : '1';
    std::ofstream(files[1], std::ios::binary | std::ios::trunc) << c;
  }
  std::ofstream(files[2], std::ios::binary | std::ios::trunc) << "";  // empty
  std::ofstream(dir + "/trials/" + files[3].filename().string() + ".tmp.999.0")
      << "{ half";  // a stale temporary
  SweepOptions o;
  o.out_dir = dir;
  o.jobs = 2;
  std::vector<std::string> log;
  o.log = [&](const std::string& m) { log.push_back(m); };
  const SweepSummary s = run_sweep(*trials_, o);
  EXPECT_EQ(s.corrupted, 3);
  EXPECT_EQ(s.computed, 3);
  EXPECT_EQ(log.size(), 3u);
  for (const auto& m : log) EXPECT_NE(m.find("invalid"), std::string::npos) << m;
  expect_same_files(ref, result_files(dir));
  fs::remove_all(dir);
}

TEST_F(Sweep, ACancelledSweepResumesToTheSameResults) {
  const std::string dir = temp_dir("cancel");
  std::atomic<bool> stop{false};
  SweepOptions o;
  o.out_dir = dir;
  o.jobs = 2;
  o.cancel = &stop;
  o.progress = [&](const SweepProgress& p) {
    if (p.done >= 2) stop = true;
  };
  const SweepSummary a = run_sweep(*trials_, o);
  EXPECT_TRUE(a.cancelled);
  EXPECT_LT(a.computed, a.total);
  EXPECT_FALSE(fs::exists(dir + "/results.csv"));
  SweepOptions again;
  again.out_dir = dir;
  again.jobs = 1;
  const SweepSummary b = run_sweep(*trials_, again);
  EXPECT_TRUE(b.complete());
  EXPECT_EQ(b.skipped, a.computed);
  EXPECT_EQ(b.skipped + b.computed, b.total);
  expect_same_files(result_files(*ref_dir_), result_files(dir));
  fs::remove_all(dir);
}

TEST_F(Sweep, ASecondSweepOnTheSameDirectoryIsRefused) {
  const std::string dir = temp_dir("locked");
  fs::create_directories(dir);
  const int fd = ::open((dir + "/.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  SweepOptions o;
  o.out_dir = dir;
  try {
    run_sweep(*trials_, o);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("another sweep"), std::string::npos) << e.what();
  }
  ::close(fd);
  fs::remove_all(dir);
}

TEST(SweepKey, StableForTheSameInputsAndDifferentOtherwise) {
  SweepGrid g;
  g.protocols = {short_protocol()};
  g.engines = {"bullet"};
  g.angles_deg = {10, 20};
  g.variants = {ParameterVariant{}, ParameterVariant{{{"hip", 2.0}}, {}}};
  const auto a = expand_grid(g), b = expand_grid(g);
  ASSERT_EQ(a.size(), 4u);
  std::set<std::string> keys;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(sweep_key(a[i]), sweep_key(b[i]));
    keys.insert(sweep_key(a[i]));
  }
  EXPECT_EQ(keys.size(), 4u);
  // The scaled variant's model has a different print; the same model read twice does not.
  EXPECT_EQ(model_fingerprint(*load_model("model2")), model_fingerprint(*load_model("model2")));
  EXPECT_NE(model_fingerprint(*a[0].spec.model), model_fingerprint(*a[2].spec.model));
  EXPECT_NE(model_fingerprint(*load_model("model1")), model_fingerprint(*load_model("model1-ch5")));
  EXPECT_NE(device_fingerprint(load_device("sitting")), device_fingerprint(load_device("inclined")));
  // Regression: muscles, tones and the halter's pretension change the results, so the print.
  const ModelSpec m3 = load_model_spec("model3");
  const std::string p3 = model_fingerprint(*Model::compile(m3));
  for (const auto& [name, value] :
       std::vector<std::pair<std::string, double>>{{"muscle.follower.gain", 0.9},
                                                   {"muscle.follower.preload", 10.0},
                                                   {"tone.head_tone.k", 10.0},
                                                   {"halter.pretension", 30.0}}) {
    ModelSpec changed = m3;
    set_parameter(changed, name, value);
    EXPECT_NE(model_fingerprint(*Model::compile(changed)), p3) << name;
  }
  SweepTrial t = a[0];
  t.spec.protocol.dt *= 0.5;
  EXPECT_NE(sweep_key(t), sweep_key(a[0]));
}

TEST(SweepGrid, PointsSayWhereEachTrialStandsAndVariantsAreCompiledOnce) {
  SweepGrid g;
  g.models = {"model1", "model2"};
  g.variants = {ParameterVariant{}, ParameterVariant{{{"hip", 2.0}}, {}}};
  g.devices = {"inclined", "sitting"};
  g.angles_deg = {10, 20, 30};
  g.forces_N = {100, 148};
  g.protocols = {short_protocol()};
  g.engines = {"bullet", "ode"};
  const auto trials = expand_grid(g);
  const auto points = grid_points(g);
  ASSERT_EQ(points.size(), 2u * 2 * 2 * 3 * 2 * 2);
  ASSERT_EQ(trials.size(), points.size());
  std::set<const Model*> models;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const GridPoint& p = points[i];
    const TrialSpec& t = trials[i].spec;
    EXPECT_EQ(t.model->name(), load_model_spec(g.models[p.model]).name);
    EXPECT_EQ(trials[i].tags.front().second, g.variants[p.variant].label());
    EXPECT_EQ(t.device.name, g.devices[p.device]);
    EXPECT_EQ(t.angle, deg2rad(g.angles_deg[p.angle]));
    EXPECT_EQ(t.force, g.forces_N[p.force]);
    EXPECT_EQ(t.engine, g.engines[p.engine]);
    models.insert(t.model.get());
  }
  EXPECT_EQ(models.size(), 4u);  // one compiled model per model and variant, shared by its trials
  // Engines vary fastest, models slowest.
  EXPECT_EQ(points[1].engine, 1u);
  EXPECT_EQ(points[2].force, 1u);
  EXPECT_EQ(points.back().model, 1u);
}

}  // namespace
