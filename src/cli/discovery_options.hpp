// Options shared by `traction discover` and `traction validate-fit`: the base,
// the data and its noise, the engine and protocol, free parameters and the
// held-out schemes (docs/discovery.md).
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "traction/analysis/discrepancy.hpp"
#include "traction/analysis/effects.hpp"
#include "traction/sim/backend.hpp"

namespace traction::cli {

/// --noise-mm and --noise-floor-mm: 1 um to 10 mm (a segment changes by a
/// fraction of a millimetre; a zero noise would divide the fit's residuals by 0).
inline constexpr double kMinNoiseMm = 1e-3, kMaxNoiseMm = 10.0;

/// `name` as an effect of the registry or of physiology_effects() (registered
/// when named), else OptionValueError (exit 2) listing them.
EffectPtr known_effect(const std::string& option, const std::string& name);
/// The candidates of a --library when --effects does not list them: "builtin"
/// (builtin_effects()), "physiology" (physiology_effects(), registered) or "all".
std::vector<std::string> library_effects(const std::string& library);
/// --effect EFFECT=VALUE[,VALUE...]: a known effect, one decimal value per
/// parameter, each inside the parameter's bounds; else OptionValueError.
std::pair<std::string, std::vector<double>> parse_effect_values(const std::string& text);

struct DiscoveryCli {
  std::string base = "model1-ch5", data = "segment_changes.csv", engine = kDefaultEngine, protocol = "ch45";
  double noise = 0.3, noise_floor = 0.05;
  bool noise_from_data = false, noise_pooled = false;
  std::vector<std::string> free, holdout;
  std::vector<double> angles;
  int jobs = 2;
  CLI::Option* noise_option = nullptr;
  /// Adds --base (or `model_flag`), --data, --noise-mm, --noise-from-data,
  /// --noise-floor-mm, --engine, --protocol, --free, --angles, --jobs, --holdout.
  void add_to(CLI::App& c, const std::string& model_flag = "--base");
  /// The data file's path (resolved on the search path).
  std::string data_path() const;
  /// The data points (--angles applied) with their sigmas, and the options
  /// that go with them; throws std::invalid_argument for a contradiction.
  std::vector<FitPoint> points(DiscoveryOptions& d) const;
};

}  // namespace traction::cli
