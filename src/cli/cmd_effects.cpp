// traction effects [--json]: the candidate-effect library of `discover`.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/registry.hpp"
#include "traction/analysis/effects.hpp"

namespace traction::cli {
namespace {

void add_effects_command(CLI::App& app, const CommandContext& ctx) {
  auto json = std::make_shared<bool>(false);
  CLI::App* c = app.add_subcommand("effects", "list the candidate effects the discover command screens");
  c->add_flag("--json", *json, "print JSON");
  int* rc = ctx.rc;
  c->callback([json, rc] {
    const auto all = effect_registry().all();
    if (*json) {
      nlohmann::ordered_json out = nlohmann::ordered_json::array();
      for (const auto& e : all) {
        nlohmann::ordered_json x;
        x["name"] = e->name();
        x["summary"] = e->summary();
        x["source"] = e->source();
        x["smooth"] = e->smooth();
        auto ps = nlohmann::ordered_json::array();
        for (const auto& p : e->parameters())
          ps.push_back({{"name", p.name},
                        {"unit", p.unit},
                        {"doc", p.doc},
                        {"lower", p.lower},
                        {"upper", p.upper},
                        {"neutral", p.neutral},
                        {"step", p.step}});
        x["parameters"] = ps;
        out.push_back(x);
      }
      std::cout << out.dump(2) << "\n";
    } else {
      for (const auto& e : all) {
        std::printf("%s\n  %s\n", e->name().c_str(), e->summary().c_str());
        for (const auto& p : e->parameters())
          std::printf("  parameter %s%s%s: [%g, %g], neutral %g (%s)\n", p.name.c_str(),
                      p.unit.empty() ? "" : " ", p.unit.empty() ? "" : ("(" + p.unit + ")").c_str(), p.lower,
                      p.upper, p.neutral, p.doc.c_str());
        std::printf("  source: %s\n\n", e->source().c_str());
      }
    }
    *rc = 0;
  });
}

CommandRegistrar reg("effects", &add_effects_command);

}  // namespace
}  // namespace traction::cli
