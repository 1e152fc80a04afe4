// Model + Scene -> btMultiBody.
//
// Frames: a body's Bullet link frame is its core body frame (origin at the
// centre of mass, axes those of the world in the reference pose), because
// every link is set up with the identity rotation parent -> child at q = 0.
// For joint j with anchor a_P (parent frame) and a_C (child frame):
//   shear link : prismatic along y, pivot at a_P in the parent, origin at the pivot
//   axial link : prismatic along z, at the previous link's origin
//   theta link : revolute about x through that point, child's CoM at -a_C
// so the child's anchor sits at a_parent_W + R(theta_P) (q_shear, q_axial) and
// the child turns by q_theta: exactly the core's joint coordinates (JointSpec).
#include <cmath>
#include <stdexcept>

#include "bullet_internal.hpp"

namespace traction::bullet {

namespace {

const btQuaternion kIdentity(0.0, 0.0, 0.0, 1.0);
const btVector3 kZero(0.0, 0.0, 0.0);

bool locked(const JointSpec& js, Dof d) { return js.dof(d).mode == DofMode::locked; }

btVector3 inertia_of(const BodySpec& b) { return btVector3(b.inertia.x(), b.inertia.y(), b.inertia.z()); }

}  // namespace

LinkMap map_links(const Model& m) {
  LinkMap map;
  map.body_link.assign(m.body_count(), -1);
  map.dof_link.assign(m.joint_count(), {-1, -1, -1});
  for (int j : m.joint_order()) {
    const JointSpec& js = m.joint(j);
    int last = -1;
    for (Dof d : kAllDofs) {
      if (locked(js, d)) continue;
      last = map.links++;
      map.dof_link[j][static_cast<int>(d)] = last;
      (d == Dof::theta ? map.revolute : map.prismatic)++;
    }
    if (last < 0) {
      last = map.links++;
      ++map.fixed;
    }
    map.body_link[m.joint_child(j)] = last;
  }
  return map;
}

std::unique_ptr<btMultiBody> build_multibody(const Model& m, const Scene& scene, const LinkMap& map) {
  const int base = m.base_body();
  const Pose2& base_pose = scene.initial_poses.at(base);
  // The base is fixed: its mass and inertia never enter the dynamics, but
  // Bullet wants them positive.
  auto mb = std::make_unique<btMultiBody>(map.links, 1.0, btVector3(1.0, 1.0, 1.0), /*fixedBase=*/true,
                                          /*canSleep=*/false);
  mb->setBasePos(to_bt(base_pose.p));
  // Bullet stores the base's world-to-local rotation: R(-theta) about x.
  mb->setWorldToBaseRot(btQuaternion(btVector3(1.0, 0.0, 0.0), -base_pose.theta));

  for (int j : m.joint_order()) {
    const BodySpec& child = m.body(m.joint_child(j));
    const int child_link = map.body_link[m.joint_child(j)];
    int parent_link = map.body_link[m.joint_parent(j)];  // -1 = base
    const btVector3 a_P = to_bt(m.anchor_in_parent(j));
    const btVector3 com_from_anchor = -to_bt(m.anchor_in_child(j));
    if (map.dof_link[j] == std::array<int, 3>{-1, -1, -1}) {
      mb->setupFixed(child_link, child.mass, inertia_of(child), parent_link, kIdentity, a_P, com_from_anchor);
      continue;
    }
    // The first link of the chain hangs at the anchor in the parent; later
    // links start where the previous one ends (offset zero).
    btVector3 pivot = a_P;
    for (Dof d : kAllDofs) {
      const int link = map.dof_link[j][static_cast<int>(d)];
      if (link < 0) continue;
      const bool last = link == child_link;
      const double mass = last ? child.mass : 0.0;
      const btVector3 inertia = last ? inertia_of(child) : kZero;
      const btVector3 to_com = last ? com_from_anchor : kZero;
      if (d == Dof::theta)
        mb->setupRevolute(link, mass, inertia, parent_link, kIdentity, btVector3(1.0, 0.0, 0.0), pivot,
                          to_com, true);
      else
        mb->setupPrismatic(link, mass, inertia, parent_link, kIdentity,
                           d == Dof::shear ? btVector3(0.0, 1.0, 0.0) : btVector3(0.0, 0.0, 1.0), pivot,
                           to_com, true);
      parent_link = link;
      pivot = kZero;
    }
  }
  mb->finalizeMultiDof();
  // Bullet's defaults would add physics of their own (docs/engines.md).
  mb->setLinearDamping(0.0);           // default 0.04
  mb->setAngularDamping(0.0);          // default 0.04
  mb->setMaxCoordinateVelocity(1e30);  // default 100 (rad/s or m/s), silently clamps
  mb->setCanSleep(false);
  mb->setHasSelfCollision(false);
  mb->setUseGyroTerm(true);  // exact for the planar model (omega x I omega = 0 with omega along x)
  return mb;
}

void set_configuration(btMultiBody& mb, const Model& m, const LinkMap& map, const SimState& s) {
  for (int j : m.joint_order()) {
    const JointCoords c = joint_coords(m, j, s);
    for (Dof d : kAllDofs) {
      const int i = static_cast<int>(d);
      const int link = map.dof_link[j][i];
      if (link >= 0) {
        mb.setJointPos(link, c.q[i]);
        mb.setJointVel(link, c.qd[i]);
        continue;
      }
      // A locked DOF must be at its reference value (1 nm / 1 nrad of slack
      // for the rounding of placing the model).
      if (std::abs(c.q[i]) > 1e-9)
        throw std::invalid_argument("bullet: joint '" + m.joint(j).name +
                                    "': the initial state moves its locked " + dof_name(d) + " DOF (" +
                                    std::to_string(c.q[i]) + ")");
    }
  }
}

}  // namespace traction::bullet
