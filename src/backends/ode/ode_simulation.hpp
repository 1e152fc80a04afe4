// One placed model stepped by ODE: applies the core's loads, steps, reads back.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "ode_chain.hpp"
#include "traction/sim/backend.hpp"

namespace traction::ode_detail {

enum class Realisation { implicit, explicit_force };

class OdeSimulation final : public Simulation {
 public:
  OdeSimulation(ModelPtr model, const Scene& scene, const ForceModel& forces, const BackendOptions& opt);
  void step(ForceModel& forces) override;
  const SimState& state() const override { return state_; }
  int substeps() const override { return substeps_; }
  std::string engine() const override { return "ode"; }
  std::string describe() const override;

 private:
  /// A ligament: a DBall joint (implicit) or the core's tension (explicit).
  struct LineElement {
    Realisation how = Realisation::implicit;
    dJointID dball = nullptr;
    bool swapped = false;  ///< body_b is ODE body1 (body_a is the base)
  };

  ModelPtr model_;
  std::unique_ptr<OdeMultibody> mb_;
  SimState state_;
  double dt_ = 0.0;
  Vec2 scene_gravity_{0.0, 0.0};  ///< m/s², world
  int substeps_ = 1;
  std::string substep_reason_;
  /// Per joint and Dof: how its law is realised.
  std::vector<std::array<Realisation, 3>> dof_how_;
  std::vector<LineElement> lines_;
  std::vector<Wrench> wrenches_;              ///< scratch, per body
  LoadSet loads_;                             ///< scratch: the core's loads of the step
  std::vector<std::array<bool, 3>> dof_set_;  ///< scratch: stops set this step

  void choose_realisations(const ForceModel& forces);
  void seed_pr_feedback(const ForceModel& forces);
  void seed_pu_feedback(const ForceModel& forces);
  void internal_step(ForceModel& forces, double h);
  void apply_dof(const DofLoad& d, double h);
  void apply_line(const LineLoad& l, double h);
  void apply_point(const PointLoad& p);
  void apply_wrenches();
};

}  // namespace traction::ode_detail
