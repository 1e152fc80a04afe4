// ForceModel: everything that pushes on the bodies, computed by the core
// (docs/model-spec.md §4–§6): the joints' force laws, ligaments, chair contacts with friction,
// and the halter's pull. Gravity is left to the engine (it is exact there).
// One ForceModel per run: it holds the run's state that is not the bodies'
// (friction anchors, the traction force now, the pulley).
#pragma once
#include <array>
#include <vector>

#include "traction/mechanics/kinematics.hpp"
#include "traction/model/device.hpp"
#include "traction/model/model.hpp"

namespace traction {

/// A spring-loaded (or limited) joint DOF, evaluated at the current state.
struct DofLoad {
  int joint = -1;
  Dof dof = Dof::theta;
  double q = 0.0, qd = 0.0;
  LawEval eval;  ///< the DOF's combined law (law + ROM limit) at (q, qd)
};

/// A line element (ligament) evaluated at the current state.
struct LineLoad {
  int index = -1;  ///< ligament index in the model
  int body_a = -1, body_b = -1;
  Vec2 pa_W, pb_W;  ///< the two ends, world
  double length = 0.0, rate = 0.0;
  LawEval eval;  ///< TensionOnlyLaw at (length, rate); tension = -eval.force
  double tension() const { return -eval.force; }
};

/// A force at a world point on a body (contacts, halter).
struct PointLoad {
  int body = -1;
  Vec2 p_W, f_W;
};

struct LoadSet {
  std::vector<DofLoad> dofs;
  std::vector<LineLoad> lines;
  std::vector<PointLoad> points;  ///< contacts (first, in the model's order), halter, muscles, tone couples
  /// Everything as body wrenches (world, about each CoM), for explicit backends.
  std::vector<Wrench> wrenches(const Model& m, const SimState& s) const;
};

/// A postural tone's couple on its body, N.m, at the departure d (rad) from its
/// rest angle and the relative angular velocity w (rad/s); -tau acts on the
/// reference. Two-sided: -k d - c w; one-sided it acts only on the resisted
/// side and never pulls past the rest angle (docs/theory.md "Postural tone").
double tone_torque(const Model::Tone& t, double d, double w);

/// Contact state of one contact point (for reporting).
struct ContactState {
  bool touching = false;
  double normal_force = 0.0;   ///< N, >= 0
  double tangent_force = 0.0;  ///< N, along the plane's tangent (n rotated by +90°)
  bool sliding = false;
};

class ForceModel {
 public:
  ForceModel(ModelPtr model, Scene scene);

  /// Traction force magnitude now, N.
  void set_traction_force(double f) { traction_force_ = f; }
  double traction_force() const { return traction_force_; }
  /// Fixes the pulley so that the pull line runs from the halter apex at the
  /// current state along the scene's pull direction (docs/model-spec.md §6), or, with a
  /// pulley distance of 0, fixes the pull direction.
  void fix_pulley(const SimState& s);

  /// All loads at state s. Does not change the ForceModel.
  LoadSet evaluate(const SimState& s) const;
  /// The same into `out`, reusing its storage (no allocation once it has
  /// grown): what the backends call every internal step.
  void evaluate(const SimState& s, LoadSet& out) const;
  /// Advances the run state that is not in the bodies (friction anchors) after
  /// an integration step of length h that ended at state s. Backends call it
  /// once after every internal step.
  void commit(const SimState& s, double h);

  const Model& model() const { return *model_; }
  const Scene& scene() const { return scene_; }
  const std::vector<ContactState>& contact_states() const { return contact_state_; }
  /// Friction anchor per contact (tangent coordinate, m): where its friction
  /// spring is relaxed. Starts at the scene's initial_anchors (or, if it has
  /// none, at each contact point's initial position); commit() moves it.
  const std::vector<double>& friction_anchors() const { return anchor_; }
  /// The halter's apex (split) or the sling apex, world.
  Vec2 apex_W(const SimState& s) const;
  Vec2 pull_direction_W(const SimState& s) const;

 private:
  ModelPtr model_;
  Scene scene_;
  double traction_force_ = 0.0;
  bool pulley_fixed_ = false;
  Vec2 pulley_W_{0, 0};
  Vec2 fixed_dir_W_{0, 1};
  std::vector<int> contact_plane_;  ///< plane index per contact
  std::vector<double> anchor_;      ///< friction anchor, tangent coordinate per contact
  std::vector<ContactState> contact_state_;
  // commit's scratch (kept to avoid allocating every step)
  LoadSet commit_loads_;
  std::vector<double> next_anchor_;
  void contact_loads(const SimState& s, LoadSet& out, std::vector<double>* new_anchor,
                     std::vector<ContactState>* states) const;
  void halter_loads(const SimState& s, LoadSet& out) const;
  void muscle_loads(const SimState& s, LoadSet& out) const;
  void tone_loads(const SimState& s, LoadSet& out) const;
  /// The halter's pull now: max(traction force, halter pre-tension), N.
  double halter_force() const;
};

/// Linearised stiffness of a placed model (every force law of the ForceModel
/// at state s, with the pull at its current force), for choosing an explicit
/// backend's substep.
struct StiffnessEstimate {
  double omega_max = 0.0;  ///< largest natural frequency of M^-1 K, rad/s (unconstrained bound)
  double gamma_max = 0.0;  ///< largest eigenvalue of M^-1 C, 1/s
  /// Largest stable step of symplectic Euler, h_crit solving
  /// h^2 omega^2 + 2 h gamma = 4, times `safety`.
  double max_step(double safety = 0.8) const;
};
/// Assembled from every element's stiffest values (over the span a trial can
/// reach, range-of-motion limits included) and the gradients of its coordinate
/// in body coordinates. The unconstrained frequencies bound those of the
/// jointed model from above (Courant–Fischer), so a step chosen from them is safe.
StiffnessEstimate estimate_stiffness(const ForceModel& f, const SimState& s);

}  // namespace traction
