#include "ode_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "ode_library.hpp"
#include "ode_realisation.hpp"
#include "traction/model/phase_timer.hpp"

namespace traction::ode_detail {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
/// Largest rest offset (|f_el/k|) realised through the stops; beyond it the
/// elastic force is applied explicitly and only the tangent is implicit (ODE's
/// hinge angle wraps at +-pi, and a huge offset means the linearisation is poor).
constexpr double kMaxOffsetRad = 0.5;
constexpr double kMaxOffsetM = 0.05;
}  // namespace

OdeSimulation::OdeSimulation(ModelPtr model, const Scene& scene, const ForceModel& forces,
                             const BackendOptions& opt)
    : model_(std::move(model)), dt_(opt.dt), scene_gravity_(scene.gravity_W) {
  if (!model_) throw std::invalid_argument("ODE backend: no model");
  if (!(opt.dt > 0.0)) throw std::invalid_argument("ODE backend: dt must be > 0");
  ensure_ode_ready();
  const Model& m = *model_;
  mb_ = std::make_unique<OdeMultibody>(m, scene);

  state_.t = 0.0;
  state_.bodies.resize(m.body_count());
  for (int b = 0; b < m.body_count(); ++b) state_.bodies[b].pose = scene.initial_poses[b];
  mb_->read_state(state_);

  if (opt.substeps > 0) {
    substeps_ = opt.substeps;
    substep_reason_ = std::to_string(substeps_) + ": set by the caller";
  } else {
    substeps_ = contact_substeps(m, scene, state_, dt_, &substep_reason_);
  }
  choose_realisations(forces);
  wrenches_.resize(m.body_count());
  dof_set_.resize(m.joint_count());
  seed_pr_feedback(forces);
  seed_pu_feedback(forces);
}

// The couple that moves a PR limit's force to the anchor uses the force of
// the step before (pr_limit_couple); before the first step there is none.
// Seed it with what the limit carries at rest at the initial state, the axial
// law's elastic force (when the stops realise it, as apply_dof decides), so
// that a start at the static equilibrium (solve_equilibrium) is at rest from
// the first step. At the reference pose there is no deflection and the seed is 0.
void OdeSimulation::seed_pr_feedback(const ForceModel& forces) {
  const Model& m = *model_;
  forces.evaluate(state_, loads_);
  for (const DofLoad& d : loads_.dofs) {
    const JointChain& chain = mb_->chains()[d.joint];
    if (d.dof != Dof::axial || !chain.pr) continue;
    if (dof_how_[d.joint][static_cast<int>(Dof::axial)] != Realisation::implicit) continue;
    const double k = d.eval.stiffness > 0.0 ? d.eval.stiffness : 0.0;
    if (!(k > 0.0 && std::abs(d.eval.elastic / k) <= kMaxOffsetM)) continue;
    // The limit pushes the child along the parent's z by the elastic force
    // and body1 (the parent side) back.
    const Vec2 z = rotate(state_.bodies[m.joint_parent(d.joint)].pose.theta, Vec2(0, 1));
    dJointFeedback& fb = *chain.pr_feedback;
    fb.f1[0] = 0.0;
    fb.f1[1] = -d.eval.elastic * z.x();
    fb.f1[2] = -d.eval.elastic * z.y();
  }
}

// The PU lever couple (pu_lever_couple) uses the joint's force of the step
// before; before the first step there is none. Seed it with what the joint
// carries at rest at the initial state: everything that loads the bodies above
// the joint (gravity, contacts, halter, muscles, tone, ligaments, and every
// joint law but the joint's own, which its stops carry), i.e. the force the
// joint passes down to its body1. At a static equilibrium start the trial is
// then at rest from the first step.
void OdeSimulation::seed_pu_feedback(const ForceModel& forces) {
  const Model& m = *model_;
  forces.evaluate(state_, loads_);
  for (const JointChain& chain : mb_->chains()) {
    if (chain.pus.empty()) continue;
    LoadSet others = loads_;
    others.dofs.erase(std::remove_if(others.dofs.begin(), others.dofs.end(),
                                     [&](const DofLoad& d) { return d.joint == chain.joint; }),
                      others.dofs.end());
    const std::vector<Wrench> W = others.wrenches(m, state_);
    std::vector<bool> above(m.body_count(), false);
    above[m.joint_child(chain.joint)] = true;
    for (int j : m.joint_order())  // parents before children
      if (above[m.joint_parent(j)]) above[m.joint_child(j)] = true;
    Vec2 f(0, 0);
    for (int b = 0; b < m.body_count(); ++b)
      if (above[b]) f += W[b].force + m.body(b).mass * scene_gravity_;
    for (const auto& fb : chain.pu_feedback) {
      fb->f1[0] = 0.0;
      fb->f1[1] = f.x();
      fb->f1[2] = f.y();
    }
  }
}

void OdeSimulation::choose_realisations(const ForceModel& forces) {
  const Model& m = *model_;
  const double h = dt_ / substeps_;
  dof_how_.assign(m.joint_count(), {Realisation::implicit, Realisation::implicit, Realisation::implicit});
  for (int j = 0; j < m.joint_count(); ++j) {
    const int p = m.joint_parent(j), c = m.joint_child(j);
    const Pose2& P = state_.bodies[p].pose;
    const Vec2 anchor_W = state_.bodies[c].pose.to_world(m.anchor_in_child(j));
    for (Dof d : kAllDofs) {
      const ForceLawPtr& law = m.dof_law(j, d);
      if (!law) continue;
      double w = 0.0;
      if (d == Dof::theta) {
        w = free_inverse_inertia(m, c) + free_inverse_inertia(m, p);
      } else {
        const Vec2 u = rotate(P.theta, d == Dof::shear ? Vec2(1, 0) : Vec2(0, 1));
        w = free_inverse_mass(m, state_, c, anchor_W, u) + free_inverse_mass(m, state_, p, anchor_W, u);
      }
      if (const LawBounds lb = law->bounds(-kInf, kInf);
          explicit_stable(lb.stiffness, lb.damping, w, h, kElementMargin))
        dof_how_[j][static_cast<int>(d)] = Realisation::explicit_force;
    }
  }

  const auto& ligs = m.ligaments();
  lines_.assign(ligs.size(), {});
  for (std::size_t i = 0; i < ligs.size(); ++i) {
    const auto& L = ligs[i];
    const Vec2 pa = state_.bodies[L.a].pose.to_world(L.pa);
    const Vec2 pb = state_.bodies[L.b].pose.to_world(L.pb);
    Vec2 u = pb - pa;
    const double len = u.norm();
    u = len > 0 ? Vec2(u / len) : Vec2(0, 1);
    const double w = free_inverse_mass(m, state_, L.a, pa, u) + free_inverse_mass(m, state_, L.b, pb, u);
    LineElement& e = lines_[i];
    dBodyID ba = mb_->body(L.a), bb = mb_->body(L.b);
    if (explicit_stable(L.law.k, L.law.c, w, h, kElementMargin) || (!ba && !bb) || len <= 0) {
      e.how = Realisation::explicit_force;
      continue;
    }
    e.how = Realisation::implicit;
    e.swapped = (ba == nullptr);
    e.dball = dJointCreateDBall(mb_->world(), nullptr);
    const Vec2& p1 = e.swapped ? pb : pa;
    const Vec2& p2 = e.swapped ? pa : pb;
    dJointAttach(e.dball, e.swapped ? bb : ba, e.swapped ? ba : bb);
    dJointSetDBallAnchor1(e.dball, 0.0, p1.x(), p1.y());
    dJointSetDBallAnchor2(e.dball, 0.0, p2.x(), p2.y());
    dJointDisable(e.dball);  // enabled each step while taut
  }
  (void)forces;
}

void OdeSimulation::step(ForceModel& forces) {
  ensure_ode_ready();
  const double h = dt_ / substeps_;
  for (int i = 0; i < substeps_; ++i) internal_step(forces, h);
}

void OdeSimulation::internal_step(ForceModel& forces, double h) {
  const Model& m = *model_;
  forces.evaluate(state_, loads_);
  const LoadSet& loads = loads_;
  ScopedPhase adapter_timer(Phase::adapter);
  for (auto& w : wrenches_) w = Wrench{};
  for (auto& s : dof_set_) s = {false, false, false};

  for (const DofLoad& d : loads.dofs) apply_dof(d, h);
  // Implicit DOFs the core reported no load for this step are left free.
  for (const JointChain& chain : mb_->chains())
    for (const DofLink& link : chain.links)
      if (!dof_set_[chain.joint][static_cast<int>(link.dof)]) link.clear_stops();
  for (const LineLoad& l : loads.lines) apply_line(l, h);
  for (const PointLoad& p : loads.points) apply_point(p);
  // The axial springs of PR joints: ODE applies their force at the bodies'
  // midpoint; the couple of the last step's force moves it to the anchor
  // (one step late, so exact at rest; ode_chain.hpp).
  for (const JointChain& chain : mb_->chains()) {
    const double tau = pr_limit_couple(chain);
    wrenches_[m.joint_parent(chain.joint)].torque += tau;
    wrenches_[m.joint_child(chain.joint)].torque -= tau;
    // A PU's perpendicular rows: the last step's force moved to body2's
    // anchor (one step late, so exact at rest; ode_chain.hpp).
    for (std::size_t i = 0; i < chain.pus.size(); ++i)
      dBodyAddTorque(dJointGetBody(chain.pus[i], 0), pu_lever_couple(chain.pus[i], *chain.pu_feedback[i]),
                     0.0, 0.0);
  }
  apply_wrenches();
  adapter_timer.stop();
  {
    ScopedPhase timer(Phase::engine_step);
    dWorldStep(mb_->world(), h);
  }
  {
    ScopedPhase timer(Phase::adapter);
    mb_->read_state(state_);
    mb_->project(state_);
  }
  state_.t += h;
  forces.commit(state_, h);
}

void OdeSimulation::apply_dof(const DofLoad& d, double h) {
  const Model& m = *model_;
  const JointChain& chain = mb_->chains()[d.joint];
  const DofLink* link = chain.link(d.dof);
  if (!link) return;  // a locked DOF: the constraint holds it
  const int di = static_cast<int>(d.dof);
  const LawEval& e = d.eval;
  std::array<double, 3> f{0, 0, 0};

  if (dof_how_[d.joint][di] == Realisation::explicit_force) {
    f[di] = e.force;
    add_joint_wrenches(m, d.joint, state_, f, wrenches_);
    return;  // stops stay cleared
  }
  const double k = e.stiffness > 0.0 ? e.stiffness : 0.0;
  const double c = e.damping > 0.0 ? e.damping : 0.0;
  if (k == 0.0 && c == 0.0) {  // nothing implicit to do: the elastic force, explicitly
    f[di] = e.elastic;
    add_joint_wrenches(m, d.joint, state_, f, wrenches_);
    return;
  }
  const double max_offset = d.dof == Dof::theta ? kMaxOffsetRad : kMaxOffsetM;
  const bool through_stops = k > 0.0 && std::abs(e.elastic / k) <= max_offset;
  const SoftConstraint sc = soft_constraint(e.elastic, k, c, h, through_stops);
  const double rest = link->position() + sc.offset;  // in ODE's measure of q
  link->set_stops(rest, rest, sc.erp, sc.cfm);
  dof_set_[d.joint][di] = true;
  if (!through_stops) {
    f[di] = e.elastic;
    add_joint_wrenches(m, d.joint, state_, f, wrenches_);
  }
}

void OdeSimulation::apply_line(const LineLoad& l, double h) {
  LineElement& e = lines_[l.index];
  const double tension = l.tension();
  if (e.how == Realisation::explicit_force) {
    if (tension <= 0.0 || l.length <= 0.0) return;
    const Vec2 u = (l.pb_W - l.pa_W) / l.length;  // from a toward b
    PointLoad pa{l.body_a, l.pa_W, tension * u}, pb{l.body_b, l.pb_W, -tension * u};
    apply_point(pa);
    apply_point(pb);
    return;
  }
  // Implicit while taut and pulling (the core's law clamps T >= 0).
  if (!(l.eval.stiffness > 0.0) || !(tension > 0.0)) {
    dJointDisable(e.dball);
    return;
  }
  const SoftConstraint sc = soft_constraint(l.eval.elastic, l.eval.stiffness, l.eval.damping, h);
  dJointSetDBallDistance(e.dball, l.length + sc.offset);
  dJointSetDBallParam(e.dball, dParamERP, sc.erp);
  dJointSetDBallParam(e.dball, dParamCFM, sc.cfm);
  dJointEnable(e.dball);
}

void OdeSimulation::apply_point(const PointLoad& p) {
  dBodyID b = mb_->body(p.body);
  if (!b) return;  // on the base: the chair takes it
  dBodyAddForceAtPos(b, 0.0, p.f_W.x(), p.f_W.y(), 0.0, p.p_W.x(), p.p_W.y());
}

void OdeSimulation::apply_wrenches() {
  for (int b = 0; b < model_->body_count(); ++b) {
    dBodyID body = mb_->body(b);
    if (!body) continue;
    const Wrench& w = wrenches_[b];
    if (w.force.x() != 0.0 || w.force.y() != 0.0) dBodyAddForce(body, 0.0, w.force.x(), w.force.y());
    if (w.torque != 0.0) dBodyAddTorque(body, w.torque, 0.0, 0.0);
  }
}

std::string OdeSimulation::describe() const {
  const Model& m = *model_;
  int imp = 0, expl = 0, fixed = 0, free_dofs = 0, pr = 0, pu = 0, motors = 0;
  for (int j = 0; j < m.joint_count(); ++j) {
    const JointChain& chain = mb_->chains()[j];
    if (chain.fixed) ++fixed;
    pu += static_cast<int>(chain.pus.size());
    for (const DofLink& link : chain.links) {
      pr += link.kind == DofLink::Kind::pr_slide;
      motors += link.kind == DofLink::Kind::amotor_turn;
      if (!m.dof_law(j, link.dof)) {
        ++free_dofs;
        continue;
      }
      (dof_how_[j][static_cast<int>(link.dof)] == Realisation::implicit ? imp : expl)++;
    }
  }
  int lig_imp = 0, lig_exp = 0;
  for (const auto& l : lines_) (l.how == Realisation::implicit ? lig_imp : lig_exp)++;
  std::ostringstream os;
  os << dGetConfiguration() << "; dWorldStep (direct solver), world CFM 1e-14\n"
     << "bodies: " << (m.body_count() - 1) << " moving + base as the static environment; "
     << mb_->intermediate_count()
     << " intermediate bodies (1e-6 kg, gravity off); out-of-plane directions left to the plane's exact "
        "symmetry where ODE allows: "
     << motors << " theta-only joints as ball + angular motor about x, " << pu
     << " PU joints (slide and turn, or shear with the turn locked); elsewhere slider(y)-PR(z, x) chains ("
     << pr
     << " PR joints; slider(z)-hinge(x) where axial or theta is locked or the parent is the base), "
        "locked DOFs skipped, "
     << fixed << " fixed joints\n"
     << "joint laws: " << imp
     << " DOFs implicit (equal stops at q + f_el/k_t, "
        "ERP = h k_t/(h k_t + c), CFM = 1/(h k_t + c), from the core's law each step), "
     << expl << " explicit (core force as joint wrench: soft enough), " << free_dofs << " free\n"
     << "ligaments: " << lig_imp
     << " implicit (DBall joint at the rest length while taut "
        "and pulling, disabled otherwise), "
     << lig_exp << " explicit\n"
     << "contacts and halter: core's point forces, explicit (dBodyAddForceAtPos)\n"
     << "substeps: " << substep_reason_;
  return os.str();
}

}  // namespace traction::ode_detail
