// Options shared by the commands that build a model: --model, --scale, --set.
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "traction/model/model.hpp"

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
