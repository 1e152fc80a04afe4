#include "ode_chain.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <initializer_list>
#include <stdexcept>
#include <string>

namespace traction::ode_detail {

namespace {
/// A moving body's rotation about x (its rotation matrix is a rotation about x).
double body_angle(dBodyID b) {
  const dReal* R = dBodyGetRotation(b);  // 3x4, row-major: R21 = sin, R11 = cos
  return std::atan2(R[9], R[5]);
}
}  // namespace

double DofLink::position() const {
  switch (kind) {
    case Kind::slider:
      return dJointGetSliderPosition(joint);
    case Kind::hinge:
      return dJointGetHingeAngle(joint);
    case Kind::pr_slide:
      return dJointGetPRPosition(joint);
    case Kind::pr_turn:
      return dJointGetPRAngle(joint);
    case Kind::pu_slide:
      return dJointGetPUPosition(joint);
    case Kind::pu_turn:
      return dJointGetPUAngle1(joint);
    case Kind::amotor_turn:
      return std::remainder(body_angle(body1) - (body2 ? body_angle(body2) : base_angle), 2.0 * kPi);
  }
  return 0.0;
}

namespace {

/// Sets parameter `p` of the link's ODE joint (the PR's rotoide: p's group 2).
void set_param(const DofLink& l, int p, double v) {
  switch (l.kind) {
    case DofLink::Kind::slider:
      dJointSetSliderParam(l.joint, p, v);
      break;
    case DofLink::Kind::hinge:
      dJointSetHingeParam(l.joint, p, v);
      break;
    case DofLink::Kind::pr_slide:
      dJointSetPRParam(l.joint, p, v);
      break;
    case DofLink::Kind::pr_turn:
      dJointSetPRParam(l.joint, p + dParamGroup, v);
      break;
    case DofLink::Kind::pu_slide:
      dJointSetPUParam(l.joint, p + 2 * dParamGroup, v);  // group 3: the prismatic
      break;
    case DofLink::Kind::pu_turn:
      dJointSetPUParam(l.joint, p, v);  // group 1: the universal's axis 1
      break;
    case DofLink::Kind::amotor_turn:
      dJointSetAMotorParam(l.joint, p, v);
      break;
  }
}

}  // namespace

void DofLink::set_stops(double lo, double hi, double erp, double cfm) const {
  // A user-mode angular motor measures nothing itself: its angle for this
  // step's limit test and limit error is the bodies' relative rotation.
  if (kind == Kind::amotor_turn) dJointSetAMotorAngle(joint, 0, position());
  // Widen first so that lo <= hi holds after every call.
  set_param(*this, dParamLoStop, -dInfinity);
  set_param(*this, dParamHiStop, hi);
  set_param(*this, dParamLoStop, lo);
  set_param(*this, dParamStopERP, erp);
  set_param(*this, dParamStopCFM, cfm);
}

void DofLink::clear_stops() const {
  set_param(*this, dParamLoStop, -dInfinity);
  set_param(*this, dParamHiStop, dInfinity);
}

double pr_limit_couple(const JointChain& chain) {
  if (!chain.pr) return 0.0;
  dVector3 axis, anchor;
  dJointGetPRAxis1(chain.pr, axis);  // world, unit
  dJointGetPRAnchor(chain.pr, anchor);
  const Vec2 u(axis[1], axis[2]);
  const dJointFeedback& fb = *chain.pr_feedback;
  const Vec2 f = (fb.f1[1] * u.x() + fb.f1[2] * u.y()) * u;
  const dReal* p1 = dBodyGetPosition(dJointGetBody(chain.pr, 0));
  const dReal* p2 = dBodyGetPosition(dJointGetBody(chain.pr, 1));
  const Vec2 r = Vec2(anchor[1], anchor[2]) - 0.5 * Vec2(p1[1] + p2[1], p1[2] + p2[2]);
  return r.x() * f.y() - r.y() * f.x();
}

double pu_lever_couple(dJointID pu, const dJointFeedback& fb) {
  dVector3 axis;
  dJointGetPUAxisP(pu, axis);  // world, unit; position = axis . (A1 - A2)
  const double s = dJointGetPUPosition(pu);
  const Vec2 sep = -s * Vec2(axis[1], axis[2]);  // A2 - A1
  return sep.x() * fb.f1[2] - sep.y() * fb.f1[1];
}

void set_body_pose(dBodyID b, const Pose2& pose) {
  dBodySetPosition(b, 0.0, pose.p.x(), pose.p.y());
  dMatrix3 R;
  dRFromAxisAndAngle(R, 1.0, 0.0, 0.0, pose.theta);
  dBodySetRotation(b, R);
  dBodySetLinearVel(b, 0.0, 0.0, 0.0);
  dBodySetAngularVel(b, 0.0, 0.0, 0.0);
}

namespace {

dBodyID make_body(dWorldID w, double mass, double ixx, double iyy, double izz) {
  dBodyID b = dBodyCreate(w);
  dMass M;
  dMassSetParameters(&M, mass, 0, 0, 0, ixx, iyy, izz, 0, 0, 0);
  dBodySetMass(b, &M);
  return b;
}

/// Unit axis of a DOF's slider in the world: the parent's y or z axis.
Vec2 slider_axis(Dof d, double theta_parent) {
  return rotate(theta_parent, d == Dof::shear ? Vec2(1, 0) : Vec2(0, 1));
}

}  // namespace

OdeMultibody::OdeMultibody(const Model& m, const Scene& scene) : model_(m) {
  if (static_cast<int>(scene.initial_poses.size()) != m.body_count())
    throw std::invalid_argument("ODE backend: the scene has " + std::to_string(scene.initial_poses.size()) +
                                " initial poses for " + std::to_string(m.body_count()) + " bodies");
  world_ = dWorldCreate();
  // Each world gets its own (self-threaded) stepping implementation: ODE's
  // default one is shared by every world in the process, and two worlds
  // stepping on two threads then corrupt its job list ("ODE INTERNAL ERROR 1:
  // ... m_dependencies_count" seen here with two trials on two threads).
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_), threading_);
  dWorldSetGravity(world_, 0.0, scene.gravity_W.x(), scene.gravity_W.y());
  // The default 1e-10 leaves a steady constraint error of a few nm (docs/engines.md).
  dWorldSetCFM(world_, 1e-14);
  dWorldSetAutoDisableFlag(world_, 0);

  // Build at zero joint coordinates so ODE's joint measures are the core's.
  const std::vector<std::array<double, 3>> zeros(m.joint_count(), {0.0, 0.0, 0.0});
  const std::vector<Pose2> zero_poses = forward_kinematics(m, scene.initial_poses[m.base_body()], zeros);
  create_bodies(zero_poses);
  chains_.resize(m.joint_count());
  for (int j : m.joint_order()) create_chain(j, zero_poses);
  move_to(scene);
}

OdeMultibody::~OdeMultibody() {
  if (world_) {
    dWorldSetStepThreadingImplementation(world_, nullptr, nullptr);
    dWorldDestroy(world_);  // destroys its bodies and joints
  }
  if (threading_) dThreadingFreeImplementation(threading_);
}

int OdeMultibody::intermediate_count() const {
  int n = 0;
  for (const auto& c : chains_) n += static_cast<int>(c.intermediates.size());
  return n;
}

void OdeMultibody::create_bodies(const std::vector<Pose2>& poses) {
  bodies_.assign(model_.body_count(), nullptr);
  for (int b = 0; b < model_.body_count(); ++b) {
    if (b == model_.base_body()) continue;
    const BodySpec& spec = model_.body(b);
    const double ixx = spec.inertia.x();
    if (!(spec.mass > 0.0) || !(ixx > 0.0))
      throw std::invalid_argument("ODE backend: body '" + spec.name + "' needs a positive mass and Ixx");
    // Out-of-plane inertias do not enter the planar motion; ODE only needs
    // them positive.
    const double iyy = spec.inertia.y() > 0.0 ? spec.inertia.y() : ixx;
    const double izz = spec.inertia.z() > 0.0 ? spec.inertia.z() : ixx;
    bodies_[b] = make_body(world_, spec.mass, ixx, iyy, izz);
    set_body_pose(bodies_[b], poses[b]);
  }
}

void OdeMultibody::create_chain(int j, const std::vector<Pose2>& zero_poses) {
  JointChain& chain = chains_[j];
  chain.joint = j;
  const JointSpec& spec = model_.joint(j);
  const int parent = model_.joint_parent(j), child = model_.joint_child(j);
  dBodyID parent_body = bodies_[parent];  // nullptr = static environment
  dBodyID child_body = bodies_[child];
  const Pose2& P = zero_poses[parent];
  const Vec2 anchor_W = P.to_world(model_.anchor_in_parent(j));

  std::vector<Dof> free;
  for (Dof d : kAllDofs)
    if (spec.dof(d).mode != DofMode::locked) free.push_back(d);

  if (free.empty()) {
    chain.fixed = dJointCreateFixed(world_, nullptr);
    dJointAttach(chain.fixed, child_body, parent_body);
    dJointSetFixed(chain.fixed);
    return;
  }

  auto add_link = [&](Dof d, DofLink::Kind kind, dJointID joint) {
    DofLink link;
    link.dof = d;
    link.kind = kind;
    link.joint = joint;
    chain.link_index[static_cast<int>(d)] = static_cast<int>(chain.links.size());
    chain.links.push_back(link);
  };
  if (create_planar_chain(chain, free, parent_body, child_body, P.theta, anchor_W, add_link)) return;
  dBodyID prev = parent_body;
  for (std::size_t i = 0; i < free.size(); ++i) {
    const Dof d = free[i];
    // Axial then theta, both free, below a moving body: one PR joint, body1 on
    // the parent side (its prismatic axis is fixed in body1), axes reversed so
    // that ODE's position and angle are +axial and +theta.
    if (d == Dof::axial && i + 1 < free.size() && free[i + 1] == Dof::theta && prev != nullptr) {
      dJointID pr = dJointCreatePR(world_, nullptr);
      dJointAttach(pr, prev, child_body);
      dJointSetPRAnchor(pr, 0.0, anchor_W.x(), anchor_W.y());
      const Vec2 u = slider_axis(Dof::axial, P.theta);
      dJointSetPRAxis1(pr, 0.0, -u.x(), -u.y());
      dJointSetPRAxis2(pr, -1.0, 0.0, 0.0);
      add_link(Dof::axial, DofLink::Kind::pr_slide, pr);
      add_link(Dof::theta, DofLink::Kind::pr_turn, pr);
      chain.pr = pr;
      chain.pr_feedback = std::make_unique<dJointFeedback>();
      dJointSetFeedback(pr, chain.pr_feedback.get());
      break;
    }
    dBodyID body1 = child_body;
    if (i + 1 < free.size()) {
      body1 = make_body(world_, kIntermediateMass, kIntermediateInertia, kIntermediateInertia,
                        kIntermediateInertia);
      dBodySetGravityMode(body1, 0);
      set_body_pose(body1, Pose2{anchor_W, P.theta});
      chain.intermediates.push_back(body1);
    }
    if (d == Dof::theta) {
      dJointID hinge = dJointCreateHinge(world_, nullptr);
      dJointAttach(hinge, body1, prev);
      dJointSetHingeAnchor(hinge, 0.0, anchor_W.x(), anchor_W.y());
      dJointSetHingeAxis(hinge, 1.0, 0.0, 0.0);
      add_link(d, DofLink::Kind::hinge, hinge);
    } else {
      dJointID slider = dJointCreateSlider(world_, nullptr);
      dJointAttach(slider, body1, prev);
      const Vec2 u = slider_axis(d, P.theta);
      dJointSetSliderAxis(slider, 0.0, u.x(), u.y());
      add_link(d, DofLink::Kind::slider, slider);
    }
    prev = body1;
  }
}

bool OdeMultibody::create_planar_chain(JointChain& chain, const std::vector<Dof>& free, dBodyID parent_body,
                                       dBodyID child_body, double theta_parent, const Vec2& anchor_W,
                                       const std::function<void(Dof, DofLink::Kind, dJointID)>& add_link) {
  const Vec2 us = slider_axis(Dof::shear, theta_parent), ua = slider_axis(Dof::axial, theta_parent);
  auto add_pu = [&](dJointID pu) {
    chain.pus.push_back(pu);
    chain.pu_feedback.push_back(std::make_unique<dJointFeedback>());
    dJointSetFeedback(pu, chain.pu_feedback.back().get());
  };
  // A PU joint between body1 (the parent side: its prismatic axis is fixed in
  // body1) and body2, turning about x: position and angle are +axial (or
  // +shear) and +theta with the prismatic axis and axis 1 reversed. Axis 2
  // (in the plane, never turned) only closes the universal.
  auto slide_and_turn = [&](dBodyID body1, Dof slide, const Vec2& u, const Vec2& other) {
    dJointID pu = dJointCreatePU(world_, nullptr);
    dJointAttach(pu, body1, child_body);
    dJointSetPUAxis1(pu, -1.0, 0.0, 0.0);
    dJointSetPUAxis2(pu, 0.0, other.x(), other.y());
    dJointSetPUAxisP(pu, 0.0, -u.x(), -u.y());
    dJointSetPUAnchor(pu, 0.0, anchor_W.x(), anchor_W.y());
    add_pu(pu);
    add_link(slide, DofLink::Kind::pu_slide, pu);
    add_link(Dof::theta, DofLink::Kind::pu_turn, pu);
  };
  const auto is = [&](std::initializer_list<Dof> ds) { return free == std::vector<Dof>(ds); };

  if (is({Dof::theta})) {
    // A ball joint at the anchor and a user-mode angular motor about x that
    // carries theta's stops; body1 the child, so the angle is child - parent.
    dJointID ball = dJointCreateBall(world_, nullptr);
    dJointAttach(ball, child_body, parent_body);
    dJointSetBallAnchor(ball, 0.0, anchor_W.x(), anchor_W.y());
    dJointID am = dJointCreateAMotor(world_, nullptr);
    dJointAttach(am, child_body, parent_body);
    dJointSetAMotorMode(am, dAMotorUser);
    dJointSetAMotorNumAxes(am, 1);
    dJointSetAMotorAxis(am, 0, 1, 1.0, 0.0, 0.0);
    add_link(Dof::theta, DofLink::Kind::amotor_turn, am);
    DofLink& link = chain.links.back();
    link.body1 = child_body;
    link.body2 = parent_body;
    link.base_angle = theta_parent;  // used only when the parent is the static environment
    return true;
  }
  if (!parent_body) return false;  // a PU needs a body 1
  if (is({Dof::axial, Dof::theta})) {
    slide_and_turn(parent_body, Dof::axial, ua, us);
    return true;
  }
  if (is({Dof::shear, Dof::theta})) {
    slide_and_turn(parent_body, Dof::shear, us, ua);
    return true;
  }
  if (is({Dof::shear, Dof::axial, Dof::theta})) {
    // parent -PU(slide along shear; axes y, z: the turn about x locked)- I1
    //        -PU(slide along axial, turn about x)- child
    dBodyID i1 = make_body(world_, kIntermediateMass, kIntermediateInertia, kIntermediateInertia,
                           kIntermediateInertia);
    dBodySetGravityMode(i1, 0);
    set_body_pose(i1, Pose2{anchor_W, theta_parent});
    chain.intermediates.push_back(i1);
    dJointID lock = dJointCreatePU(world_, nullptr);
    dJointAttach(lock, parent_body, i1);
    dJointSetPUAxis1(lock, 0.0, 1.0, 0.0);
    dJointSetPUAxis2(lock, 0.0, 0.0, 1.0);
    dJointSetPUAxisP(lock, 0.0, -us.x(), -us.y());
    dJointSetPUAnchor(lock, 0.0, anchor_W.x(), anchor_W.y());
    add_pu(lock);
    add_link(Dof::shear, DofLink::Kind::pu_slide, lock);
    slide_and_turn(i1, Dof::axial, ua, us);
    return true;
  }
  return false;
}

void OdeMultibody::move_to(const Scene& scene) {
  SimState s;
  s.bodies.resize(model_.body_count());
  for (int b = 0; b < model_.body_count(); ++b) {
    s.bodies[b].pose = scene.initial_poses[b];
    if (bodies_[b]) set_body_pose(bodies_[b], scene.initial_poses[b]);
  }
  held_q_.resize(model_.joint_count());
  for (int j = 0; j < model_.joint_count(); ++j) held_q_[j] = joint_coords(model_, j, s).q;
  // Intermediate bodies follow the joint coordinates of the initial poses.
  for (const JointChain& chain : chains_) {
    if (chain.intermediates.empty()) continue;
    const int j = chain.joint;
    const Pose2& P = s.bodies[model_.joint_parent(j)].pose;
    const JointCoords jc = joint_coords(model_, j, s);
    Vec2 slide(0, 0);
    for (std::size_t i = 0; i < chain.intermediates.size(); ++i) {
      const Dof d = chain.links[i].dof;
      if (d == Dof::shear) slide.x() = jc[Dof::shear];
      if (d == Dof::axial) slide.y() = jc[Dof::axial];
      const Vec2 p = P.to_world(model_.anchor_in_parent(j) + slide);
      set_body_pose(chain.intermediates[i], Pose2{p, P.theta});
    }
  }
  // ODE's joint measures must be the core's coordinates (signs, axes, zeros).
  for (const JointChain& chain : chains_) {
    const JointCoords jc = joint_coords(model_, chain.joint, s);
    for (const DofLink& link : chain.links) {
      const double ode = link.position(), core = jc[link.dof];
      if (std::abs(ode - core) > 1e-9) {
        const JointSpec& j = model_.joint(chain.joint);
        char nums[160];
        std::snprintf(nums, sizeof nums, "%.9g in ODE and %.9g in the core (difference %.3g)", ode, core,
                      ode - core);
        throw std::invalid_argument("the ODE engine cannot represent joint '" + j.name + "' (" + j.parent +
                                    " -> " + j.child + "): its " + dof_name(link.dof) +
                                    " coordinate at the initial pose is " + nums +
                                    "; check the joint's anchor (origin, anchor_shift) and the two bodies' "
                                    "centres of mass and masses (docs/model-file-reference.md, plausibility "
                                    "ranges), or run on Bullet");
      }
    }
  }
}

void OdeMultibody::read_state(SimState& s) const {
  for (int b = 0; b < model_.body_count(); ++b) {
    dBodyID body = bodies_[b];
    if (!body) continue;
    BodyState& bs = s.bodies[b];
    const dReal* p = dBodyGetPosition(body);
    const dReal* R = dBodyGetRotation(body);  // 3x4, row-major
    const dReal* v = dBodyGetLinearVel(body);
    const dReal* w = dBodyGetAngularVel(body);
    // The chains leave out-of-plane directions to the plane's exact symmetry
    // (ode_chain.hpp): anything but an exact zero there is a broken invariant.
    if (p[0] != 0.0 || v[0] != 0.0 || w[1] != 0.0 || w[2] != 0.0 || R[1] != 0.0 || R[2] != 0.0) {
      char nums[200];
      std::snprintf(nums, sizeof nums, "x %.3g m, vx %.3g m/s, wy %.3g, wz %.3g rad/s, R01 %.3g, R02 %.3g",
                    p[0], v[0], w[1], w[2], R[1], R[2]);
      throw std::runtime_error("ODE backend: body '" + model_.body(b).name + "' left the sagittal plane (" +
                               nums +
                               "); a load, axis or anchor out of the plane, or a non-diagonal inertia? "
                               "(docs/engines.md, ODE)");
    }
    bs.pose.theta += std::remainder(body_angle(body) - bs.pose.theta, 2.0 * kPi);
    bs.pose.p = Vec2(p[1], p[2]);
    bs.v = Vec2(v[1], v[2]);
    bs.omega = w[0];
  }
}

void OdeMultibody::project(SimState& s) const {
  for (int j : model_.joint_order()) {
    const JointSpec& spec = model_.joint(j);
    const JointCoords raw = joint_coords(model_, j, s);
    std::array<double, 3> q = raw.q, qd = raw.qd;
    for (Dof d : kAllDofs)
      if (spec.dof(d).mode == DofMode::locked) {
        q[static_cast<int>(d)] = held_q_[j][static_cast<int>(d)];
        qd[static_cast<int>(d)] = 0.0;
      }
    s.bodies[model_.joint_child(j)] = child_state(model_, j, s.bodies[model_.joint_parent(j)], q, qd);
  }
}

}  // namespace traction::ode_detail
