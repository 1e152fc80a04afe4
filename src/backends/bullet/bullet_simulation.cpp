// The Bullet simulation: one internal step = evaluate the core's loads at the
// current state, apply them, advance Bullet by exactly one step h, read the
// state back, commit the core's run state.
//
// Two integrators (BackendOptions::integrator, else TRACTION_BULLET_INTEGRATOR):
// "implicit" (default) adds, after Bullet's articulated-body pass, the
// linearly implicit correction of implicit_step.cpp and takes one step per dt;
// "explicit" is plain symplectic Euler with the derived substeps
// (substep_rule.cpp). Both end with Bullet's own position step.
//
// The multibody is stepped with its own integration calls, not through a
// btMultiBodyDynamicsWorld: for a multibody without constraints or colliders
// the world's stepSimulation(h, 0, h) does exactly this (gravity as link
// forces, the articulated-body pass that also advances the velocities,
// stepPositionsMultiDof, clearing the forces), plus collision, island and
// transform passes that have nothing to do here. Checked bit-identical to
// stepSimulation(h, 0, h) on a 24-link chain; 27% faster.
#include "bullet_simulation.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "traction/model/phase_timer.hpp"

namespace traction::bullet {

BulletSimulation::BulletSimulation(ModelPtr model, const Scene& scene, const ForceModel& forces,
                                   const BackendOptions& opt)
    : model_(std::move(model)), opt_(opt) {
  if (!model_) throw std::invalid_argument("bullet: no model");
  const Model& m = *model_;
  if (static_cast<int>(scene.initial_poses.size()) != m.body_count())
    throw std::invalid_argument("bullet: the scene has " + std::to_string(scene.initial_poses.size()) +
                                " initial poses for a model of " + std::to_string(m.body_count()) +
                                " bodies");
  base_pose_ = scene.initial_poses[m.base_body()];
  gravity_W_ = scene.gravity_W;

  state_.t = 0.0;
  state_.bodies.resize(m.body_count());
  for (int b = 0; b < m.body_count(); ++b) state_.bodies[b].pose = scene.initial_poses[b];

  integrator_ = choose_integrator(opt_);
  choice_ = choose_substeps(forces, state_, opt_, integrator_);
  h_ = opt_.dt / choice_.n;

  map_ = map_links(m);
  body_ = build_multibody(m, scene, map_);
  set_configuration(*body_, m, map_, state_);
  // Gravity as Bullet's world applies it: mass * g at each link's CoM
  // (zero on the massless intermediate links; the fixed base needs none).
  for (int i = 0; i < map_.links; ++i) weight_.push_back(body_->getLinkMass(i) * to_bt(gravity_W_));
  reader_ = std::make_unique<StateReader>(m, map_, base_pose_);
  // Start from Bullet's own reading of the initial state, so that the first
  // loads are evaluated at exactly what Bullet integrates.
  reader_->read(*body_, state_);
  if (integrator_ == Integrator::implicit)
    implicit_ = std::make_unique<ImplicitStep>(m, scene, map_, *body_, state_, h_);
}

void BulletSimulation::integrate_one_step(const LoadSet* loads) {
  btMultiBody& mb = *body_;
  for (int i = 0; i < map_.links; ++i) mb.addLinkForce(i, weight_[i]);
  if (implicit_) {
    // Bullet's explicit velocity change, then the linearly implicit
    // correction for the stiff elements (implicit_step.cpp).
    implicit_->advance_velocities(mb, state_, *loads, h_);
  } else {
    // Semi-implicit Euler: accelerations from the forces at (q, qd), then
    // qd += h qdd inside this call, then q += h qd (new).
    ScopedPhase timer(Phase::engine_step);
    mb.computeAccelerationsArticulatedBodyAlgorithmMultiDof(h_, scratch_r_, scratch_v_, scratch_m_,
                                                            /*isConstraintPass=*/false,
                                                            /*jointFeedbackInWorldSpace=*/false,
                                                            /*jointFeedbackInJointFrame=*/false);
  }
  ScopedPhase timer(Phase::engine_step);
  mb.stepPositionsMultiDof(h_);
  mb.clearForcesAndTorques();
}

void BulletSimulation::step(ForceModel& forces) {
  for (int k = 0; k < choice_.n; ++k) {
    forces.evaluate(state_, loads_);
    {
      ScopedPhase timer(Phase::adapter);
      apply_loads(*body_, *model_, map_, state_, loads_);
    }
    integrate_one_step(implicit_ ? &loads_ : nullptr);
    ++internal_steps_;
    state_.t = static_cast<double>(internal_steps_) * h_;
    {
      ScopedPhase timer(Phase::adapter);
      reader_->read(*body_, state_);
    }
    forces.commit(state_, h_);
  }
}

std::string BulletSimulation::describe() const {
  const Model& m = *model_;
  std::ostringstream o;
  o.precision(4);
  o << "bullet: Bullet " << BT_BULLET_VERSION / 100 << "." << BT_BULLET_VERSION % 100
    << " btMultiBody (Featherstone, double precision), "
    << (implicit_ ? "linearly implicit Euler (Bullet's ABA for the explicit velocity change and M^-1, the "
                    "core's K and C, "
                    "Bullet's position step)"
                  : "semi-implicit Euler (the multibody's own ABA + position step, as stepSimulation(h, 0, "
                    "h) without a world)")
    << "; fixed base '" << m.body(m.base_body()).name << "' at (" << base_pose_.p.x() << ", "
    << base_pose_.p.y() << ") m, " << rad2deg(base_pose_.theta) << " deg\n";
  o << "  bodies/joints: " << map_.links << " links = " << map_.prismatic
    << " prismatic (shear along the parent's y, "
    << "axial along z) + " << map_.revolute << " revolute (theta about x at the anchor) + " << map_.fixed
    << " fixed; intermediate links massless; coordinates = the core's joint coordinates\n";
  o << "  joint laws: the core's law at (q, qd) as a generalised force on the DOF (addJointTorque), every "
       "internal "
       "step; no Bullet springs, limits or joint damping\n";
  o << "  integrator: "
    << (implicit_ ? implicit_->summary() : std::string("explicit (every law at the start of the step)"))
    << "\n";
  o << "  ligaments, contacts, halter: the core's body wrenches (LoadSet::wrenches) at the CoM, world "
       "(addLinkForce/addLinkTorque); no collision objects\n";
  o << "  gravity: mass * g on each link (as Bullet's world applies it), (y, z) = (" << gravity_W_.x() << ", "
    << gravity_W_.y() << ") m/s^2; linear/angular damping 0, sleeping off, coordinate velocity uncapped\n";
  o << "  substeps: " << choice_.n << " per " << opt_.dt << " s (h = " << h_ << " s), " << choice_.why;
  return o.str();
}

}  // namespace traction::bullet
