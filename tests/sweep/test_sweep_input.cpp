// Issue 14: the grid file refuses duplicate keys and absurd protocols at load
// (nothing is run or cached); a torn timing.csv line stays on its own line; an
// incomplete rerun removes the previous run's results.csv.
#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "traction/sim/backend.hpp"
#include "traction/sweep/sweep.hpp"

using namespace traction;
namespace fs = std::filesystem;

namespace {

std::string grid_error(const std::string& text) {
  try {
    parse_sweep_grid(text, "g.json");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::string with_protocol(const std::string& fields) {
  return R"({"models": "model1", "angles_deg": 20, "forces_N": 148, "protocols": [{)" + fields + "}]}";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(SweepGridInput, DuplicateKeysAreRefused) {
  EXPECT_NE(grid_error(R"({"angles_deg": [10], "angles_deg": [20]})").find("key 'angles_deg' appears twice"),
            std::string::npos);
  EXPECT_NE(grid_error(with_protocol(R"("dt_s": 0.01, "dt_s": 0.02)")).find("'dt_s' appears twice"),
            std::string::npos);
  EXPECT_EQ(grid_error(with_protocol(R"("dt_s": 0.01)")), "");
}

TEST(SweepGridInput, AbsurdProtocolsAreRefusedAtLoad) {
  for (const char* f :
       {R"("dt_s": 1e-300)", R"("dt_s": 1e9)", R"("ramp_s": -10)", R"("hold_s": 1e300)",
        R"("base": "intermittent", "cycles": 1e20)", R"("base": "intermittent", "cycles": 2.5)",
        R"("base": 3)", R"("settle_max_s": 3000, "dt_s": 1e-5)"}) {
    const std::string e = grid_error(with_protocol(f));
    EXPECT_NE(e.find("protocol"), std::string::npos) << f << ": " << e;
  }
  EXPECT_NE(grid_error(with_protocol(R"("dt_s": 1e-300)")).find("accepted range [1e-06, 0.1] s"),
            std::string::npos);
  EXPECT_NE(grid_error(R"({"forces_N": [1e9]})").find("traction force"), std::string::npos);
  EXPECT_NE(grid_error("{\"angles_deg\": [10,]}").find("not valid JSON"), std::string::npos);
}

TEST(SweepGridInput, StartAtRestIsANamedChoice) {
  const SweepGrid g =
      parse_sweep_grid(with_protocol(R"("start_at_rest": "on", "settle_at_rest_s": 0.75)"), "g.json");
  ASSERT_EQ(g.protocols.size(), 1u);
  EXPECT_EQ(g.protocols[0].start_at_rest, StartAtRest::on);
  EXPECT_EQ(g.protocols[0].settle_at_rest_s, 0.75);
  EXPECT_NE(grid_error(with_protocol(R"("start_at_rest": "yes")")).find("known: off, frictionless, on, auto"),
            std::string::npos);
  EXPECT_NE(grid_error(with_protocol(R"("start_at_rest": 1)")).find("must be a string"), std::string::npos);
  // Where a trial starts is one of the inputs its cached result is found by.
  SweepGrid h;
  h.protocols = {protocol_by_name("ch45")};
  h.engines = {"bullet"};
  auto a = expand_grid(h);
  ASSERT_FALSE(a.empty());
  SweepTrial b = a[0];
  b.spec.protocol.start_at_rest = StartAtRest::off;
  EXPECT_NE(sweep_key(a[0]), sweep_key(b));
}

TEST(SweepDirectory, TornTimingLineAndStaleResultsCsv) {
  register_builtin_backends();
  SweepGrid g;
  g.models = {"model1"};
  g.devices = {"inclined"};
  g.angles_deg = {20, 30};
  g.protocols = {fixed_settle_protocol("short", 0.2, 0.1, 0.1, 0.3, 0.1)};
  g.engines = {available_backends().front()};
  const auto trials = expand_grid(g);
  const fs::path dir =
      fs::temp_directory_path() / (std::string("traction_test_sweep_input_") + std::to_string(::getpid()));
  fs::remove_all(dir);
  SweepOptions o;
  o.out_dir = dir.string();
  o.jobs = 1;
  ASSERT_TRUE(run_sweep(trials, o).complete());
  ASSERT_TRUE(fs::exists(dir / "results.csv"));

  // A crash tore the last timing line; a rerun appends on a line of its own.
  { std::ofstream(dir / "timing.csv", std::ios::app) << "torn,line"; }
  fs::path record;
  for (const auto& e : fs::directory_iterator(dir / "trials")) record = e.path();
  fs::remove(record);
  ASSERT_TRUE(run_sweep(trials, o).complete());
  std::istringstream lines(slurp(dir / "timing.csv"));
  std::string line;
  bool torn_alone = false;
  while (std::getline(lines, line)) {
    if (line == "torn,line") torn_alone = true;
    EXPECT_TRUE(line == "torn,line" || line.rfind("torn", 0) != 0) << line;
  }
  EXPECT_TRUE(torn_alone) << slurp(dir / "timing.csv");

  // An incomplete rerun (cancelled at once) leaves no results.csv behind.
  fs::remove(record);
  std::atomic<bool> cancel{true};
  SweepOptions c = o;
  c.cancel = &cancel;
  EXPECT_FALSE(run_sweep(trials, c).complete());
  EXPECT_FALSE(fs::exists(dir / "results.csv"));
  fs::remove_all(dir);
}
