// traction sweep GRID.json --jobs N --out DIR: a grid of trials, one result
// file per trial, resumable after any interruption (see docs/sweep.md).
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "cli/model_options.hpp"
#include "cli/registry.hpp"
#include "traction/sweep/sweep.hpp"

namespace traction::cli {

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_signal(int sig) {
  if (g_stop.exchange(true)) {  // the second one: stop now
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
}

std::string clock(double s) {
  if (s < 0) return "?";
  const long t = std::lround(s);
  char b[32];
  if (t >= 3600)
    std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  else
    std::snprintf(b, sizeof b, "%ld:%02ld", t / 60, t % 60);
  return b;
}

/// A bar on a terminal, redrawn in place; a line per tenth on a log.
class ProgressBar {
 public:
  ~ProgressBar() {
    if (drawn_ && tty_) std::fputc('\n', stderr);
  }
  void operator()(const SweepProgress& p) {
    const double f = p.total > 0 ? double(p.done) / p.total : 1.0;
    const int tenth = static_cast<int>(f * 10);
    if (!tty_ && tenth == last_tenth_ && p.done != p.total) return;
    last_tenth_ = tenth;
    char bar[31];
    const int fill = static_cast<int>(f * 30);
    for (int i = 0; i < 30; ++i) bar[i] = i < fill ? '#' : '.';
    bar[30] = 0;
    std::fprintf(stderr, "%ssweep [%s] %d/%d trials (%d from disk%s), elapsed %s, remaining %s%s",
                 tty_ ? "\r" : "", bar, p.done, p.total, p.skipped,
                 p.failed ? (", " + std::to_string(p.failed) + " failed").c_str() : "",
                 clock(p.elapsed_s).c_str(), p.remaining_s < 0 ? "?" : ("~" + clock(p.remaining_s)).c_str(),
                 tty_ ? "\x1b[K" : "\n");
    std::fflush(stderr);
    drawn_ = true;
  }
  void message(const std::string& m) {
    std::fprintf(stderr, "%straction: %s\n", drawn_ && tty_ ? "\n" : "", m.c_str());
    drawn_ = false;
  }

 private:
  bool tty_ = isatty(2);
  bool drawn_ = false;
  int last_tenth_ = -1;
};

struct SweepCliOptions {
  std::string grid, out = "results/sweep";
  int jobs = 1;
  bool list = false, quiet = false, json = false;
};

/// --json of --list: one object per trial.
nlohmann::ordered_json list_json(const std::vector<SweepTrial>& trials) {
  auto a = nlohmann::ordered_json::array();
  for (const auto& t : trials) {
    nlohmann::ordered_json x;
    x["key"] = sweep_key(t);
    x["model"] = t.spec.model->name();
    x["device"] = t.spec.device.name;
    x["angle_deg"] = rad2deg(t.spec.angle);
    x["force_N"] = t.spec.force;
    x["protocol"] = t.spec.protocol.name;
    x["engine"] = t.spec.engine;
    for (const auto& [k, v] : t.tags) x["tags"][k] = v;
    a.push_back(x);
  }
  return a;
}

/// --json of a sweep: its counts and the results file (null when not written).
nlohmann::ordered_json summary_json(const SweepSummary& s, const std::string& out) {
  nlohmann::ordered_json j;
  j["out"] = out;
  j["trials"] = s.total;
  j["computed"] = s.computed;
  j["from_earlier_runs"] = s.skipped;
  j["failed"] = s.failed;
  j["recomputed_invalid"] = s.corrupted;
  j["not_run"] = s.not_run;
  j["cancelled"] = s.cancelled;
  j["complete"] = s.complete();
  j["elapsed_s"] = s.elapsed_s;
  j["results_csv"] =
      s.csv_path.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(s.csv_path);
  return j;
}

int run(const SweepCliOptions& o) {
  const auto trials = expand_grid(read_sweep_grid(o.grid));
  if (o.list && o.json) {
    std::cout << list_json(trials).dump(2) << "\n";
    return 0;
  }
  if (o.list) {
    for (const auto& t : trials)
      std::printf("%s  %s %s %g deg %g N %s %s %s\n", sweep_key(t).c_str(), t.spec.model->name().c_str(),
                  t.spec.device.name.c_str(), rad2deg(t.spec.angle), t.spec.force,
                  t.spec.protocol.name.c_str(), t.spec.engine.c_str(),
                  t.tags.empty() ? "" : t.tags[0].second.c_str());
    return 0;
  }
  ProgressBar bar;
  SweepOptions opt;
  opt.out_dir = o.out;
  opt.jobs = o.jobs;
  opt.cancel = &g_stop;
  if (!o.quiet) opt.progress = [&](const SweepProgress& p) { bar(p); };
  opt.log = [&](const std::string& m) { bar.message(m); };
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const SweepSummary s = run_sweep(trials, opt);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (o.json) std::cout << summary_json(s, o.out).dump(2) << "\n" << std::flush;  // the messages: stderr
  if (s.cancelled) {
    bar.message("interrupted: " + std::to_string(s.skipped + s.computed) + " of " + std::to_string(s.total) +
                " trials done; run the same command again to finish");
    return 130;
  }
  if (!o.json)
    std::printf("%d trials: %d computed, %d from earlier runs%s%s; %.1f s\n", s.total, s.computed, s.skipped,
                s.corrupted ? (", " + std::to_string(s.corrupted) + " invalid files recomputed").c_str() : "",
                s.failed ? (", " + std::to_string(s.failed) + " failed (see results.csv)").c_str() : "",
                s.elapsed_s);
  if (!s.complete()) {
    std::fprintf(stderr, "traction: error: %d trials could not be run; results.csv not written\n", s.not_run);
    return 1;
  }
  if (!o.json) std::printf("wrote %s\n", s.csv_path.c_str());
  return s.failed ? 3 : 0;  // exit codes: cli/usage_errors.hpp
}

void add_sweep_command(CLI::App& app, const CommandContext& ctx) {
  auto o = std::make_shared<SweepCliOptions>();
  CLI::App* c =
      app.add_subcommand("sweep", "run a grid of trials from a JSON file; resumable (docs/sweep.md)");
  c->add_option("grid", o->grid, "grid file (JSON)")->required()->check(CLI::ExistingFile);
  c->add_option("--out", o->out, "result directory (trials/, results.csv, timing.csv)")
      ->capture_default_str();
  c->add_option("--jobs,-j", o->jobs, "worker threads (0: one per core; results do not depend on it)")
      ->check(jobs_number())
      ->capture_default_str();
  c->add_flag("--list", o->list, "print the grid's trials and their keys, run nothing");
  c->add_flag("--quiet,-q", o->quiet, "no progress bar");
  c->add_flag(
      "--json", o->json,
      "print the counts (trials, computed, from earlier runs, failed) and the results file as JSON on "
      "stdout (with --list: the trials)");
  int* rc = ctx.rc;
  c->callback([o, rc] { *rc = run(*o); });
}

CommandRegistrar sweep_registrar("sweep", &add_sweep_command);

}  // namespace
}  // namespace traction::cli
