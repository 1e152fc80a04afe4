#include "simbody_chain.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace traction::simbody_detail {

using namespace SimTK;

namespace {

Vec3 to_sim(const Vec2& v) { return Vec3(v[0], v[1], 0.0); }

/// A body's mass properties: its mass at the CoM (the body frame's origin),
/// and Ixx about Simbody's Z. The motion is planar (every mobiliser turns
/// about Z only, every force lies in X-Y), so the other two moments never
/// enter; they are set equal to Ixx, which is always a valid inertia.
MassProperties mass_of(const BodySpec& b) {
  const double I = b.inertia.x();
  return MassProperties(b.mass, Vec3(0), Inertia(I));
}

/// The frame on a body at `p` (body coordinates) whose X axis is the body's
/// y (shear, theta) or its z (axial, for a Slider along it).
Transform frame_at(const Vec2& p, Dof d) {
  return d == Dof::axial ? Transform(Rotation(Pi / 2, ZAxis), to_sim(p)) : Transform(to_sim(p));
}

}  // namespace

std::unique_ptr<SimbodyChain> make_chain(const Model& m, const Scene& scene) {
  auto c = std::make_unique<SimbodyChain>();
  c->body_mobod.assign(m.body_count(), MobilizedBodyIndex());
  c->dof_slot.assign(m.joint_count(), {});
  Force::UniformGravity(c->forces, c->matter, to_sim(scene.gravity_W));

  const int base = m.base_body();
  const Pose2& B = scene.initial_poses[base];
  MobilizedBody::Weld base_mb(c->matter.updGround(), Transform(Rotation(B.theta, ZAxis), to_sim(B.p)),
                              Body::Rigid(mass_of(m.body(base))), Transform());
  c->body_mobod[base] = base_mb.getMobilizedBodyIndex();

  for (int j : m.joint_order()) {
    const int p = m.joint_parent(j), ch = m.joint_child(j);
    MobilizedBody& parent = c->matter.updMobilizedBody(c->body_mobod[p]);
    const Vec2 ap = m.anchor_in_parent(j), ac = m.anchor_in_child(j);
    const Body::Rigid child_body(mass_of(m.body(ch)));
    std::vector<Dof> free;
    for (Dof d : kAllDofs)
      if (m.joint(j).dof(d).mode != DofMode::locked) free.push_back(d);

    if (free.size() == 3) {
      // Planar: rotation about the common Z, then translation along F's X, Y
      // (the parent's y, z): q = (theta, shear, axial), u = q'.
      MobilizedBody::Planar mb(parent, Transform(to_sim(ap)), child_body, Transform(to_sim(ac)));
      c->body_mobod[ch] = mb.getMobilizedBodyIndex();
      c->dof_slot[j][static_cast<int>(Dof::theta)] = {mb.getMobilizedBodyIndex(), 0};
      c->dof_slot[j][static_cast<int>(Dof::shear)] = {mb.getMobilizedBodyIndex(), 1};
      c->dof_slot[j][static_cast<int>(Dof::axial)] = {mb.getMobilizedBodyIndex(), 2};
      ++c->planar;
      continue;
    }
    if (free.empty()) {
      MobilizedBody::Weld mb(parent, Transform(to_sim(ap)), child_body, Transform(to_sim(ac)));
      c->body_mobod[ch] = mb.getMobilizedBodyIndex();
      ++c->welds;
      continue;
    }
    // A chain of one-DOF mobilisers. Every intermediate (massless) body's
    // frame has the parent's orientation and its origin at the anchor moved
    // by the coordinates so far, so each Slider moves along the parent's y or
    // z and the Pin turns about the moved anchor.
    MobilizedBodyIndex from = c->body_mobod[p];
    Vec2 at = ap;  // the mobiliser's F origin on `from`
    for (std::size_t i = 0; i < free.size(); ++i) {
      const Dof d = free[i];
      const bool last = i + 1 == free.size();
      MobilizedBody& P = c->matter.updMobilizedBody(from);
      const Transform X_PF = frame_at(at, d);
      const Transform X_BM = frame_at(last ? ac : Vec2(0, 0), d);
      MobilizedBodyIndex made;
      if (d == Dof::theta) {
        if (last) {
          made = MobilizedBody::Pin(P, X_PF, child_body, X_BM).getMobilizedBodyIndex();
        } else {
          made = MobilizedBody::Pin(P, X_PF, Body::Massless(), X_BM).getMobilizedBodyIndex();
        }
      } else {
        if (last) {
          made = MobilizedBody::Slider(P, X_PF, child_body, X_BM).getMobilizedBodyIndex();
        } else {
          made = MobilizedBody::Slider(P, X_PF, Body::Massless(), X_BM).getMobilizedBodyIndex();
        }
      }
      c->dof_slot[j][static_cast<int>(d)] = {made, 0};
      if (!last) ++c->intermediates;
      from = made;
      at = Vec2(0, 0);
    }
    c->body_mobod[ch] = from;
    ++c->chains;
  }
  return c;
}

void set_initial_state(const Model& m, const Scene& scene, const SimbodyChain& c, State& s) {
  SimState init;
  init.bodies.resize(m.body_count());
  for (int b = 0; b < m.body_count(); ++b) init.bodies[b].pose = scene.initial_poses[b];
  for (int j = 0; j < m.joint_count(); ++j) {
    const JointCoords q = joint_coords(m, j, init);
    for (Dof d : kAllDofs) {
      const DofSlot& slot = c.dof_slot[j][static_cast<int>(d)];
      if (slot.free()) {
        c.matter.getMobilizedBody(slot.mobod).setOneQ(s, slot.which, q[d]);
      } else if (std::abs(q[d]) > 1e-9) {
        throw std::invalid_argument("Simbody backend: joint '" + m.joint(j).name + "' has its locked " +
                                    dof_name(d) + " displaced by " + std::to_string(q[d]) +
                                    " in the initial pose (expected 0)");
      }
    }
  }
  c.system.realize(s, Stage::Velocity);
  SimState got;
  read_state(m, scene, c, s, got);
  for (int b = 0; b < m.body_count(); ++b) {
    const Pose2 &want = scene.initial_poses[b], &have = got.bodies[b].pose;
    if ((want.p - have.p).norm() > 1e-9 || std::abs(want.theta - have.theta) > 1e-9)
      throw std::invalid_argument("Simbody backend: body '" + m.body(b).name +
                                  "' is not where the scene places it (the mobilisers do not reproduce "
                                  "the core's joint coordinates)");
  }
}

void read_state(const Model& m, const Scene& scene, const SimbodyChain& c, const State& s, SimState& out) {
  out.bodies.resize(m.body_count());
  const int base = m.base_body();
  out.bodies[base].pose = scene.initial_poses[base];
  out.bodies[base].v = Vec2(0, 0);
  out.bodies[base].omega = 0.0;
  for (int j : m.joint_order()) {
    const int p = m.joint_parent(j), ch = m.joint_child(j);
    const MobilizedBody& mb = c.matter.getMobilizedBody(c.body_mobod[ch]);
    const Vec3 x = mb.getBodyOriginLocation(s), v = mb.getBodyOriginVelocity(s);
    const DofSlot& th = c.dof_slot[j][static_cast<int>(Dof::theta)];
    BodyState& b = out.bodies[ch];
    b.pose.p = Vec2(x[0], x[1]);
    b.pose.theta = out.bodies[p].pose.theta +
                   (th.free() ? c.matter.getMobilizedBody(th.mobod).getOneQ(s, th.which) : 0.0);
    b.v = Vec2(v[0], v[1]);
    b.omega = mb.getBodyAngularVelocity(s)[2];
  }
}

}  // namespace traction::simbody_detail
