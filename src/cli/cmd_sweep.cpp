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

#include "cli/registry.hpp"
#include "traction/sweep/sweep.hpp"

namespace traction::cli {

namespace {

using nlohmann::json;

std::atomic<bool> g_stop{false};

extern "C" void on_signal(int sig) {
  if (g_stop.exchange(true)) {  // the second one: stop now
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
}

[[noreturn]] void bad(const std::string& what) { throw std::invalid_argument("sweep grid: " + what); }

/// A list from either a list or a single value.
json as_list(const json& v) { return v.is_array() ? v : json::array({v}); }

std::vector<std::string> strings(const json& v, const char* key) {
  std::vector<std::string> out;
  for (const auto& e : as_list(v)) {
    if (!e.is_string()) bad(std::string("'") + key + "' must hold strings, got " + e.dump());
    out.push_back(e.get<std::string>());
  }
  return out;
}

std::vector<double> numbers(const json& v, const char* key) {
  std::vector<double> out;
  for (const auto& e : as_list(v)) {
    if (!e.is_number()) bad(std::string("'") + key + "' must hold numbers, got " + e.dump());
    out.push_back(e.get<double>());
  }
  return out;
}

std::vector<std::pair<std::string, double>> assignments(const json& v, const char* what) {
  if (!v.is_object()) bad(std::string(what) + " must be an object of NAME: NUMBER, got " + v.dump());
  std::vector<std::pair<std::string, double>> out;
  for (const auto& [k, x] : v.items()) {  // sorted by name: a canonical order
    if (!x.is_number()) bad(std::string(what) + " '" + k + "' must be a number, got " + x.dump());
    out.emplace_back(k, x.get<double>());
  }
  return out;
}

Protocol protocol_from(const json& v) {
  if (v.is_string()) return protocol_by_name(v.get<std::string>());
  if (!v.is_object()) bad("a protocol is a name or an object, got " + v.dump());
  Protocol p = protocol_by_name(v.value("base", std::string("ch45")));
  p.name = v.value("name", p.name);
  for (const auto& [k, x] : v.items()) {
    if (k == "base" || k == "name") continue;
    if (!x.is_number()) bad("protocol field '" + k + "' must be a number");
    const double d = x.get<double>();
    if (k == "dt_s")
      p.dt = d;
    else if (k == "settle_s")
      p.settle_s = d;
    else if (k == "settle_max_s")
      p.settle_max_s = d;
    else if (k == "rest_speed_m_s")
      p.rest_speed = d;
    else if (k == "baseline_window_s")
      p.baseline_window_s = d;
    else if (k == "measure_window_s")
      p.measure_window_s = d;
    else if (k == "ramp_s")
      p.profile.ramp_s = d;
    else if (k == "hold_s")
      p.profile.hold_s = d;
    else if (k == "on_s")
      p.profile.on_s = d;
    else if (k == "period_s")
      p.profile.period_s = d;
    else if (k == "cycles")
      p.profile.cycles = static_cast<int>(d);
    else
      bad("unknown protocol field '" + k +
          "' (known: base, name, dt_s, settle_s, settle_max_s, rest_speed_m_s, "
          "baseline_window_s, "
          "measure_window_s, ramp_s, hold_s, on_s, period_s, cycles)");
  }
  if (!(p.dt > 0)) bad("protocol '" + p.name + "': dt_s must be > 0");
  return p;
}

SweepGrid read_grid(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read grid file '" + path + "'");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw std::runtime_error("grid file '" + path + "': " + e.what());
  }
  if (!j.is_object()) bad("the file must hold one JSON object");
  SweepGrid g;
  for (const auto& [k, v] : j.items()) {
    if (k == "models")
      g.models = strings(v, "models");
    else if (k == "devices")
      g.devices = strings(v, "devices");
    else if (k == "engines")
      g.engines = strings(v, "engines");
    else if (k == "angles_deg")
      g.angles_deg = numbers(v, "angles_deg");
    else if (k == "forces_N")
      g.forces_N = numbers(v, "forces_N");
    else if (k == "protocols" || k == "protocol") {
      g.protocols.clear();
      for (const auto& p : as_list(v)) g.protocols.push_back(protocol_from(p));
    } else if (k == "scales") {
      g.variants.clear();
      for (const auto& s : as_list(v)) g.variants.push_back({assignments(s, "a scale"), {}});
    } else if (k == "parameters") {
      g.variants.clear();
      for (const auto& s : as_list(v)) {
        if (!s.is_object()) bad("'parameters' holds objects {\"scale\": {...}, \"set\": {...}}");
        ParameterVariant pv;
        for (const auto& [pk, pvv] : s.items()) {
          if (pk == "scale")
            pv.scales = assignments(pvv, "a scale");
          else if (pk == "set")
            pv.sets = assignments(pvv, "a set");
          else
            bad("unknown field '" + pk + "' in a parameter variant (known: scale, set)");
        }
        g.variants.push_back(pv);
      }
    } else if (k == "substeps") {
      if (!v.is_number_integer()) bad("'substeps' must be an integer");
      g.substeps = v.get<int>();
    } else if (k == "allow_out_of_range") {
      if (!v.is_boolean()) bad("'allow_out_of_range' must be true or false");
      g.allow_out_of_range = v.get<bool>();
    } else if (k == "description" || k == "comment") {
    } else {
      bad("unknown field '" + k +
          "' (known: models, scales, parameters, devices, angles_deg, forces_N, "
          "protocols, engines, substeps, allow_out_of_range, description)");
    }
  }
  return g;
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
  bool list = false, quiet = false;
};

int run(const SweepCliOptions& o) {
  const auto trials = expand_grid(read_grid(o.grid));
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
  if (s.cancelled) {
    bar.message("interrupted: " + std::to_string(s.skipped + s.computed) + " of " + std::to_string(s.total) +
                " trials done; run the same command again to finish");
    return 130;
  }
  std::printf("%d trials: %d computed, %d from earlier runs%s%s; %.1f s\n", s.total, s.computed, s.skipped,
              s.corrupted ? (", " + std::to_string(s.corrupted) + " invalid files recomputed").c_str() : "",
              s.failed ? (", " + std::to_string(s.failed) + " failed (see results.csv)").c_str() : "",
              s.elapsed_s);
  if (!s.complete()) {
    std::fprintf(stderr, "traction: error: %d trials could not be run; results.csv not written\n", s.not_run);
    return 1;
  }
  std::printf("wrote %s\n", s.csv_path.c_str());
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
      ->capture_default_str();
  c->add_flag("--list", o->list, "print the grid's trials and their keys, run nothing");
  c->add_flag("--quiet,-q", o->quiet, "no progress bar");
  int* rc = ctx.rc;
  c->callback([o, rc] { *rc = run(*o); });
}

CommandRegistrar sweep_registrar("sweep", &add_sweep_command);

}  // namespace
}  // namespace traction::cli
