// One placed model as a Bullet multibody, stepped linearly implicitly (default)
// or explicitly with substeps.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "bullet_internal.hpp"

namespace traction::bullet {

class BulletSimulation final : public Simulation {
 public:
  BulletSimulation(ModelPtr model, const Scene& scene, const ForceModel& forces, const BackendOptions& opt);
  BulletSimulation(const BulletSimulation&) = delete;
  BulletSimulation& operator=(const BulletSimulation&) = delete;

  void step(ForceModel& forces) override;
  const SimState& state() const override { return state_; }
  int substeps() const override { return choice_.n; }
  std::string engine() const override { return "bullet"; }
  std::string describe() const override;

 private:
  ModelPtr model_;
  Pose2 base_pose_;
  Vec2 gravity_W_;
  BackendOptions opt_;
  LinkMap map_;
  Integrator integrator_ = Integrator::implicit;
  SubstepChoice choice_;
  double h_ = 0.0;
  long long internal_steps_ = 0;
  SimState state_;
  std::unique_ptr<btMultiBody> body_;
  std::vector<btVector3> weight_;  ///< per link: mass * gravity, world
  btAlignedObjectArray<btScalar> scratch_r_;
  btAlignedObjectArray<btVector3> scratch_v_;
  btAlignedObjectArray<btMatrix3x3> scratch_m_;
  std::unique_ptr<StateReader> reader_;
  std::unique_ptr<ImplicitStep> implicit_;  ///< null in the explicit mode
  LoadSet loads_;                           ///< the core's loads of the step (storage reused)

  /// One internal step of length h_ with the forces applied so far (and, in
  /// the implicit mode, `loads`, the core's loads at state_ that were applied).
  void integrate_one_step(const LoadSet* loads);
};

}  // namespace traction::bullet
