// One placed model integrated by Simbody: the core's loads through a
// Force::Custom element, Runge-Kutta-Merson with error control, the friction
// state committed after every accepted internal step.
#pragma once
#include <memory>
#include <string>

#include "traction/sim/backend.hpp"

namespace traction::simbody_detail {

/// The accuracy a Simulation uses: opt.accuracy if > 0, else the environment
/// variable TRACTION_SIMBODY_ACCURACY if set, else kSimbodyDefaultAccuracy.
/// Throws std::invalid_argument unless it lies in (0, 0.1].
double resolve_accuracy(const BackendOptions& opt);

class SimbodySimulation final : public Simulation {
 public:
  SimbodySimulation(ModelPtr model, const Scene& scene, const ForceModel& forces, const BackendOptions& opt);
  ~SimbodySimulation() override;
  void step(ForceModel& forces) override;
  const SimState& state() const override;
  /// 1: the trial step is a report time; the integrator chooses its own
  /// internal steps (describe() gives their count).
  int substeps() const override { return 1; }
  std::string engine() const override { return "simbody"; }
  std::string describe() const override;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace traction::simbody_detail
