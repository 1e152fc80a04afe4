// traction discover: find, name and add what a base model is missing (docs/discovery.md).
#include <cstdio>
#include <iostream>

#include "cli/model_options.hpp"
#include "cli/registry.hpp"
#include "report/discovery_report.hpp"
#include "traction/analysis/discrepancy.hpp"

namespace traction::cli {
namespace {

struct DiscoverCli {
  std::string base = "model1-ch5", data = "segment_changes.csv", out, engine = "ode", protocol = "ch45";
  double noise = 0.3;
  std::uint64_t seed = 1;
  std::vector<std::string> effects, free;
  std::vector<double> angles;
  int jobs = 2, max_effects = 3, bootstrap = 200, refine = 4;
  bool json = false;
};

void add_discover_command(CLI::App& app, const CommandContext& ctx) {
  auto o = std::make_shared<DiscoverCli>();
  CLI::App* c = app.add_subcommand(
      "discover", "find which candidate effect the base model is missing against measured data");
  c->add_option("--base", o->base, "base model")->required();
  c->add_option("--data", o->data, "measured data CSV (experiment layout)")->required();
  auto* noise =
      c->add_option("--noise-mm", o->noise, "noise SD per segment value, mm")->capture_default_str();
  c->add_option("--engine", o->engine, "physics engine")->capture_default_str();
  c->add_option("--seed", o->seed, "random seed (bootstrap)")->capture_default_str();
  c->add_option("--out", o->out, "report directory")->required();
  c->add_flag("--json", o->json, "print the summary JSON");
  c->add_option("--protocol", o->protocol, "ch45, ch3 or quick (reduced, for tests)")->capture_default_str();
  c->add_option("--effects", o->effects, "candidate effects (default: all registered)");
  c->add_option("--free", o->free,
                "base parameters to recalibrate first (calibration names, e.g. rotational_scale)");
  c->add_option("--angles", o->angles, "use only these traction angles of the data, deg");
  c->add_option("--jobs", o->jobs, "worker threads (results do not depend on it)")->capture_default_str();
  c->add_option("--max-effects", o->max_effects, "stop after naming this many")->capture_default_str();
  c->add_option("--bootstrap", o->bootstrap, "parametric bootstrap resamples")->capture_default_str();
  c->add_option("--refine", o->refine, "candidates fitted with real simulations per round")
      ->capture_default_str();
  int* rc = ctx.rc;
  std::string cmdline = ctx.command_line;
  c->callback([o, rc, noise, cmdline] {
    const ModelSpec base = load_model_spec(o->base);
    const std::string path = resolve_data_path(o->data);
    auto pts = fit_points(read_measured_csv(path));
    if (!o->angles.empty())
      std::erase_if(pts, [&](const FitPoint& p) {
        return std::none_of(o->angles.begin(), o->angles.end(),
                            [&](double a) { return std::abs(a - p.angle_deg) < 1e-9; });
      });
    DiscoveryOptions d;
    d.effects = o->effects;
    d.free = o->free;
    d.noise_mm = o->noise;
    d.seed = o->seed;
    d.max_effects = o->max_effects;
    d.bootstrap = o->bootstrap;
    d.refine_top = o->refine;
    d.predict.engine = o->engine;
    d.predict.protocol = discovery_protocol(o->protocol);
    d.predict.jobs = o->jobs;
    if (!o->json) d.log = [](const std::string& s) { std::fprintf(stderr, "%s\n", s.c_str()); };
    const DiscoveryResult r = discover(base, pts, d);
    report::DiscoveryReportInfo info{o->base, path, o->engine, o->protocol, cmdline, noise->count() > 0};
    const std::string rep = report::write_discovery_report(r, info, o->out);
    if (o->json)
      std::cout << report::discovery_json(r, info).dump(2) << "\n";
    else {
      std::printf("named:");
      for (const auto& e : r.named)
        if (!e.dropped) std::printf(" %s", e.effect.c_str());
      if (!r.ambiguous.empty()) {
        std::printf("; ambiguous:");
        for (const auto& a : r.ambiguous) std::printf(" %s", a.c_str());
      }
      std::printf("\nRMSE %.3f -> %.3f mm\nwrote %s\n", r.rmse_before.overall * 1e3,
                  r.rmse_after.overall * 1e3, rep.c_str());
    }
    *rc = 0;
  });
}

CommandRegistrar reg("discover", &add_discover_command);

}  // namespace
}  // namespace traction::cli
