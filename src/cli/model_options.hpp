// Options shared by the commands that build a model: --model, --scale, --set.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "traction/model/model.hpp"
#include "traction/model/plausibility.hpp"

namespace traction::cli {

struct ModelOptions {
  std::string model = "model2";
  std::vector<std::string> scales;  ///< GROUP=FACTOR
  std::vector<std::string> sets;    ///< NAME=VALUE (SI)
  void add_to(CLI::App& app);
  /// Reads the model file, applies --scale then --set, compiles. Throws with
  /// every problem.
  ModelPtr build() const;
};

/// Splits "A=B" into A and the number B; throws std::invalid_argument naming the option.
std::pair<std::string, double> split_assignment(const std::string& text, const std::string& option);

/// An invalid option value: a usage error (exit code 2), thrown while the
/// command line is parsed, before anything is read or run.
struct OptionValueError : CLI::ParseError {
  explicit OptionValueError(const std::string& msg) : CLI::ParseError("OptionValueError", msg, 2) {}
};

/// A decimal number, the whole text ("0x94", "", "1.5x" are not); underflow
/// to a subnormal or 0 is a number (its range is checked by the caller).
bool parse_decimal(const std::string& text, double& v);

/// Validator: a decimal number inside `q`'s plausibility range, the option's
/// value in its own unit times `to_si` (e.g. deg -> rad). Throws OptionValueError.
CLI::Validator plausible_number(const std::string& option, Quantity q, double to_si = 1.0);
/// plausible_number for a traction angle in degrees (--angle, --angles, ...)
/// and a traction force in newtons (--force, --forces, ...).
CLI::Validator angle_deg_number(const std::string& option);
CLI::Validator force_n_number(const std::string& option);
/// Validator: a decimal number in [lo, hi], given and shown in `unit` ("mm",
/// "" for a plain number), for the options no plausibility quantity covers
/// (noise SDs, tolerances, accuracies, rates). Throws OptionValueError.
CLI::Validator decimal_number(const std::string& option, double lo, double hi, const std::string& unit = "");
/// Validator: a whole number in [lo, hi]. Throws OptionValueError.
CLI::Validator whole_number(const std::string& option, long lo, long hi);
/// --jobs: worker threads, 0 (one per core) to 1024.
CLI::Validator jobs_number();
/// --seed: a random seed, a whole number in [0, 4294967295].
CLI::Validator seed_number();
/// Validator for --scale GROUP=FACTOR: syntax and the factor's range.
CLI::Validator scale_assignment();
/// Validator from a function that throws OptionValueError for a bad value
/// (and returns normally for a good one); `description` is --help's.
CLI::Validator checked_by(std::function<void(const std::string&)> check, const std::string& description);
/// Validator for NAME=VALUE options (--set, --start): the syntax and a decimal
/// VALUE (its range depends on NAME and is checked when the model is read).
CLI::Validator assignment(const std::string& option);

/// A progress line on stderr, shown once a run has taken longer than a second.
class ProgressLine {
 public:
  explicit ProgressLine(std::string label);
  ~ProgressLine();
  /// t_sim < 0: no simulated time to show.
  void operator()(double fraction, double t_sim);

 private:
  std::string label_;
  double start_;
  bool shown_ = false;
  int last_percent_ = -1;
};

}  // namespace traction::cli
