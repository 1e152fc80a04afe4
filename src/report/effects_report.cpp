#include "report/effects_report.hpp"

#include "traction/analysis/effects.hpp"

namespace traction::report {

nlohmann::ordered_json effects_json() {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& e : effect_registry().all()) {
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
  return out;
}

}  // namespace traction::report
