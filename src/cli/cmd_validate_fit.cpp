// traction validate-fit: held-out checks of a model with free parameters
// (leave one angle out, cross-device transfer; docs/discovery.md).
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/discovery_options.hpp"
#include "cli/registry.hpp"
#include "report/atomic_file.hpp"
#include "report/holdout_json.hpp"
#include "traction/analysis/discrepancy.hpp"

namespace traction::cli {
namespace {

struct ValidateFitCli : DiscoveryCli {
  std::string out;
  bool json = false;
};

nlohmann::ordered_json summary_json(const HoldoutSummary& h, const DiscoveryOptions& d,
                                    const ValidateFitCli& o) {
  nlohmann::ordered_json j;
  j["model"] = h.model;
  j["data"] = o.data_path();
  j["engine"] = o.engine;
  j["protocol"] = o.protocol;
  j["noise"] = d.point_sigmas ? d.sigma_rule : std::to_string(d.noise_mm) + " mm per value";
  j.update(report::holdout_summary_json(h));
  return j;
}

void add_validate_fit_command(CLI::App& app, const CommandContext& ctx) {
  auto o = std::make_shared<ValidateFitCli>();
  CLI::App* c = app.add_subcommand(
      "validate-fit", "held-out checks of a fitted model: leave one angle out and cross-device transfer");
  o->add_to(*c, "--model");
  c->add_option("--out", o->out, "also write the summary JSON to this file");
  c->add_flag("--json", o->json, "print the summary JSON");
  int* rc = ctx.rc;
  c->callback([o, rc] {
    const ModelSpec base = load_model_spec(o->base);
    DiscoveryOptions d;
    const auto pts = o->points(d);
    if (d.holdout.empty()) d.holdout = {"angle", "device"};
    const HoldoutSummary h = validate_holdout(base, pts, d);
    const auto j = summary_json(h, d, *o);
    if (!o->out.empty()) report::write_file_atomic(o->out, j.dump(2) + "\n");
    if (o->json) {
      std::cout << j.dump(2) << "\n";
    } else {
      std::printf("%s on %zu values (%s):\n  in-sample RMSE %.3f mm (chi2 %.1f)\n", h.model.c_str(),
                  pts.size(), d.point_sigmas ? d.sigma_rule.c_str() : "one noise level",
                  h.rmse_in_sample * 1e3, h.chi2_in_sample);
      if (!h.parameters.empty()) {
        std::printf("  fitted on all values:");
        for (std::size_t i = 0; i < h.parameters.size(); ++i)
          std::printf("%s %s %.4g", i ? "," : "", h.parameters[i].c_str(), h.values[i]);
        std::printf("; per fold below, in this order\n");
      }
      if (h.rmse_angle >= 0)
        std::printf("  leave-one-angle-out RMSE %.3f mm (in-sample on the same values %.3f)\n",
                    h.rmse_angle * 1e3, h.rmse_angle_in_sample * 1e3);
      if (h.rmse_device >= 0)
        std::printf("  cross-device RMSE %.3f mm (in-sample %.3f)\n", h.rmse_device * 1e3,
                    h.rmse_device_in_sample * 1e3);
      for (const auto& f : h.folds) {
        std::printf("  %-6s %-26s held-out RMSE %.3f mm (in-sample %.3f, train %.3f)", f.scheme.c_str(),
                    f.name.c_str(), f.rmse_test * 1e3, f.rmse_test_in_sample * 1e3, f.rmse_train * 1e3);
        for (double v : f.values) std::printf(" %.4g", v);
        std::printf("\n");
      }
      std::printf(
          "  held-out chi2: leave-one-angle-out %.1f, cross-device %.1f; %d simulations of the grid\n",
          h.chi2_angle, h.chi2_device, h.evaluations);
    }
    *rc = 0;
  });
}

CommandRegistrar reg("validate-fit", &add_validate_fit_command);

}  // namespace
}  // namespace traction::cli
