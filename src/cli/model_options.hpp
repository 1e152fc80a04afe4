// Options shared by the commands that build a model: --model, --scale, --set.
#pragma once
#include <CLI/CLI.hpp>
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
/// Validator: a whole number in [lo, hi]. Throws OptionValueError.
CLI::Validator whole_number(const std::string& option, long lo, long hi);
/// Validator for --scale GROUP=FACTOR: syntax and the factor's range.
CLI::Validator scale_assignment();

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
