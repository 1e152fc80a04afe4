// traction compare-engines: the same trials on every built engine, side by side.
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/model_options.hpp"
#include "report/trial_output.hpp"
#include "traction/parse/model_io.hpp"
#include "traction/sim/engine_comparison.hpp"

namespace traction::cli {

namespace {

struct CompareOptions {
  std::vector<std::string> models{"model1", "model2"}, devices{"sitting", "inclined"}, engines;
  std::vector<double> angles{10, 20, 30, 40}, forces{148};
  std::string protocol = "ch45";
  double abs_um = 5, rel = 0.01, rest_mm_s = 1.0;
  bool json = false;
};

int compare(const CompareOptions& o) {
  const std::vector<std::string> engines = o.engines.empty() ? available_backends() : o.engines;
  if (engines.size() < 2)
    throw std::runtime_error("compare-engines needs two engines; this build has " +
                             std::to_string(engines.size()));
  AgreementTolerance tol;
  tol.abs_m = o.abs_um * 1e-6;
  tol.rel = o.rel;
  tol.rest_speed = o.rest_mm_s * 1e-3;
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  int failures = 0, n = 0;
  const int total = int(o.models.size() * o.devices.size() * o.angles.size() * o.forces.size());
  if (!o.json)
    std::printf("%-34s %10s %8s %-18s %9s  %-23s %-23s %-23s %s\n", "configuration", "max diff", "rel",
                "where", "series", "settled s", "end speed mm/s", "wall s", "ok");
  for (const auto& model_name : o.models) {
    ModelOptions mo;
    mo.model = model_name;
    const ModelPtr model = mo.build();
    for (const auto& dev : o.devices) {
      const DeviceSpec device = load_device(dev);
      for (double a : o.angles)
        for (double f : o.forces) {
          TrialSpec t;
          t.model = model;
          t.device = device;
          t.angle = deg2rad(a);
          t.force = f;
          t.protocol = protocol_by_name(o.protocol);
          ProgressLine progress("compare-engines " + std::to_string(++n) + "/" + std::to_string(total));
          const auto c = compare_engines(t, engines, tol, [&](double fr, double ts) { progress(fr, ts); });
          failures += c.ok() ? 0 : 1;
          std::string settles, speeds, walls;
          nlohmann::ordered_json runs = nlohmann::ordered_json::array();
          for (const auto& r : c.runs) {
            char b[64];
            // '!' marks a settle that reached settle_max_s without coming to rest.
            std::snprintf(b, sizeof b, "%s%s %.2f%s", settles.empty() ? "" : ", ", r.engine.c_str(),
                          r.result.settle_time_s, r.result.settled ? "" : "!");
            settles += b;
            std::snprintf(b, sizeof b, "%s%s %.3g", speeds.empty() ? "" : ", ", r.engine.c_str(),
                          r.result.max_body_speed_end * 1e3);
            speeds += b;
            std::snprintf(b, sizeof b, "%s%s %.2f", walls.empty() ? "" : ", ", r.engine.c_str(),
                          r.result.wall_time_s);
            walls += b;
            runs.push_back(report::summary_json(r.result));
          }
          if (o.json) {
            out.push_back({{"configuration", c.label},
                           {"max_diff_um", c.max_diff_m * 1e6},
                           {"max_rel", c.max_rel},
                           {"where", c.worst},
                           {"series_max_rel", c.series_max_rel},
                           {"within_tolerance", c.within_tolerance},
                           {"at_rest", c.at_rest},
                           {"runs", runs}});
          } else {
            std::printf("%-34s %7.2f um %8.4f %-18s %9.4f  %-23s %-23s %-23s %s\n", c.label.c_str(),
                        c.max_diff_m * 1e6, c.max_rel, c.worst.c_str(), c.series_max_rel, settles.c_str(),
                        speeds.c_str(), walls.c_str(),
                        c.ok() ? "yes" : (c.within_tolerance ? "NOT AT REST" : "NO"));
            std::fflush(stdout);
          }
        }
    }
  }
  if (o.json)
    std::cout << out.dump(2) << "\n";
  else
    std::printf(
        "%d of %d configurations within %.1f um or %.1f%% and at rest (< %.3g mm/s over the last second)\n",
        total - failures, total, o.abs_um, o.rel * 100, o.rest_mm_s);
  return failures == 0 ? 0 : 2;
}

}  // namespace

void add_compare_engines_command(CLI::App& app, int& rc) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* c = app.add_subcommand("compare-engines", "run configurations on every built engine and compare");
  c->add_option("--models", o->models, "models")->capture_default_str();
  c->add_option("--devices", o->devices, "devices")->capture_default_str();
  c->add_option("--angles", o->angles, "traction angles, deg")->capture_default_str();
  c->add_option("--forces", o->forces, "traction forces, N")->capture_default_str();
  c->add_option("--engines", o->engines, "engines (default: every built engine)");
  c->add_option("--protocol", o->protocol, "protocol")->capture_default_str();
  c->add_option("--tol-um", o->abs_um, "absolute tolerance, um")->capture_default_str();
  c->add_option("--tol-rel", o->rel, "relative tolerance")->capture_default_str();
  c->add_option("--rest-mm-s", o->rest_mm_s,
                "largest body speed over the last second that counts as rest, mm/s")
      ->capture_default_str();
  c->add_flag("--json", o->json, "print JSON");
  c->callback([o, &rc] { rc = compare(*o); });
}

}  // namespace traction::cli
