#include "cli/discovery_options.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "cli/model_options.hpp"
#include "traction/analysis/effects.hpp"
#include "traction/analysis/noise.hpp"

namespace traction::cli {

void DiscoveryCli::add_to(CLI::App& c, const std::string& model_flag) {
  c.add_option(model_flag, base, "base model (name or file)")->required();
  c.add_option("--data", data, "measured data CSV (experiment layout)")->required();
  noise_option = c.add_option("--noise-mm", noise, "noise SD per segment value, mm")
                     ->capture_default_str()
                     ->check(decimal_number("--noise-mm", kMinNoiseMm, kMaxNoiseMm, "mm"));
  c.add_flag("--noise-from-data", noise_from_data,
             "per-value sigmas from the subjects' spread (Tables 6, 14 and 5 next to the data file)");
  c.add_flag(
      "--noise-pooled", noise_pooled,
      "with --noise-from-data: each device and side's C2-C7 SD pooled over the angles (docs/discovery.md)");
  c.add_option("--noise-floor-mm", noise_floor, "floor of the per-value sigmas, mm (with --noise-from-data)")
      ->capture_default_str()
      ->check(decimal_number("--noise-floor-mm", kMinNoiseMm, kMaxNoiseMm, "mm"));
  c.add_option("--engine", engine, "physics engine")->capture_default_str();
  c.add_option("--protocol", protocol, "ch45, ch3 or quick (reduced, for tests)")->capture_default_str();
  c.add_option("--free", free, "base parameters to fit (calibration names, e.g. rotational_scale)")
      ->delimiter(',');
  c.add_option("--angles", angles, "use only these traction angles of the data, deg")
      ->check(angle_deg_number("--angles"));
  c.add_option("--jobs", jobs, "worker threads (0: one per core; results do not depend on it)")
      ->capture_default_str()
      ->check(jobs_number());
  c.add_option("--holdout", holdout, "held-out checks: angle (leave one angle out), device (cross-device)")
      ->delimiter(',')
      ->check(CLI::IsMember({"angle", "device"}));
}

std::pair<std::string, std::vector<double>> parse_effect_values(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw OptionValueError("--effect expects EFFECT=VALUE[,VALUE...], got '" + text + "'");
  const std::string name = text.substr(0, eq);
  const EffectPtr e = known_effect("--effect", name);
  const auto ps = e->parameters();
  std::vector<double> values;
  const std::string rest = text.substr(eq + 1);
  for (std::size_t p = 0; p <= rest.size();) {
    const std::size_t q = std::min(rest.find(',', p), rest.size());
    const std::string item = rest.substr(p, q - p);
    double v = 0;
    if (!parse_decimal(item, v))
      throw OptionValueError("--effect " + name + ": '" + item + "' is not a decimal number");
    if (values.size() < ps.size()) {
      const EffectParameter& par = ps[values.size()];
      if (!(v >= par.lower && v <= par.upper)) {
        char range[96];
        std::snprintf(range, sizeof range, "[%g, %g]", par.lower, par.upper);
        throw OptionValueError("--effect " + name + ": " + par.name + " = " + item +
                               " is outside the accepted range " + range + (par.unit.empty() ? "" : " ") +
                               par.unit);
      }
    }
    values.push_back(v);
    p = q + 1;
  }
  if (values.size() != ps.size())
    throw OptionValueError("--effect " + name + ": " + std::to_string(values.size()) +
                           " value(s) given, the effect has " + std::to_string(ps.size()) + " parameter(s)");
  return {name, values};
}

namespace {
// The physiology candidates are not in the default registry (effects.hpp);
// naming one on the command line registers it.
EffectPtr physiology_effect(const std::string& name) {
  for (const auto& e : physiology_effects())
    if (e->name() == name) {
      if (EffectPtr r = effect_registry().find(name)) return r;
      effect_registry().add(e);
      return e;
    }
  return nullptr;
}
}  // namespace

std::vector<std::string> library_effects(const std::string& library) {
  std::vector<std::string> names;
  if (library != "physiology")
    for (const auto& e : builtin_effects()) names.push_back(e->name());
  if (library != "builtin")
    for (const auto& e : physiology_effects()) names.push_back(physiology_effect(e->name())->name());
  return names;
}

EffectPtr known_effect(const std::string& option, const std::string& name) {
  if (EffectPtr e = effect_registry().find(name)) return e;
  if (EffectPtr e = physiology_effect(name)) return e;
  std::string list;
  for (const auto& n : effect_registry().names()) list += (list.empty() ? "" : ", ") + n;
  for (const auto& e : physiology_effects()) list += ", " + e->name();
  throw OptionValueError(option + ": unknown effect '" + name + "' (effects: " + list + ")");
}

std::string DiscoveryCli::data_path() const { return resolve_data_path(data); }

std::vector<FitPoint> DiscoveryCli::points(DiscoveryOptions& d) const {
  const std::string path = data_path();
  auto pts = fit_points(read_measured_csv(path));
  if (!angles.empty())
    std::erase_if(pts, [&](const FitPoint& p) {
      return std::none_of(angles.begin(), angles.end(),
                          [&](double a) { return std::abs(a - p.angle_deg) < 1e-9; });
    });
  d.free = free;
  d.noise_mm = noise;
  d.holdout = holdout;
  d.predict.engine = engine;
  d.predict.protocol = discovery_protocol(protocol);
  d.predict.jobs = jobs;
  if (noise_pooled && !noise_from_data) throw std::invalid_argument("--noise-pooled needs --noise-from-data");
  if (noise_from_data) {
    if (noise_option && noise_option->count() > 0)
      throw std::invalid_argument("give either --noise-mm or --noise-from-data, not both");
    NoiseRule rule;
    rule.floor_mm = noise_floor;
    rule.pool_angles = noise_pooled;
    const auto dir = std::filesystem::path(path).parent_path().string();
    d.sigma_rule = apply_spread_sigmas(pts, read_spread(dir.empty() ? "." : dir), rule);
    d.point_sigmas = true;
  }
  return pts;
}

}  // namespace traction::cli
