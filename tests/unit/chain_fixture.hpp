// A small model built in code for the core's unit tests: a fixed base and two
// bodies on planar spring joints, a ligament, a contact point and a halter.
#pragma once
#include <memory>

#include "traction/device.hpp"
#include "traction/model.hpp"

namespace traction::test {

inline ModelSpec chain_spec() {
  ModelSpec s;
  s.name = "chain";
  BodySpec base;
  base.name = "ground";
  base.is_base = true;
  base.com_ref = {0, 0};
  BodySpec a;
  a.name = "a";
  a.mass = 1.0;
  a.inertia = {0.01, 0.01, 0.01};
  a.com_ref = {0.0, 0.10};
  BodySpec b = a;
  b.name = "head";
  b.mass = 0.5;
  b.inertia = {0.004, 0.004, 0.004};
  b.com_ref = {0.02, 0.20};
  s.bodies = {base, a, b};
  auto joint = [](const std::string& n, const std::string& p, const std::string& c, Vec2 anchor, double k) {
    JointSpec j;
    j.name = n;
    j.parent = p;
    j.child = c;
    j.kind = "planar";
    j.group = "spine";
    j.anchor_ref = anchor;
    j.dof(Dof::shear) = {DofMode::spring, std::make_shared<LinearLaw>(k, 10.0), std::nullopt, {}};
    j.dof(Dof::axial) = {DofMode::spring, std::make_shared<BilinearLaw>(k, 10 * k, 10.0), std::nullopt, {}};
    j.dof(Dof::theta) = {DofMode::spring, std::make_shared<LinearLaw>(k * 1e-3, 0.01), std::nullopt, {}};
    return j;
  };
  s.joints = {joint("j1", "ground", "a", {0.0, 0.05}, 2e4), joint("j2", "a", "head", {0.01, 0.15}, 1e4)};
  LigamentSpec l;
  l.name = "lig";
  l.body_a = "a";
  l.body_b = "head";
  l.point_a_ref = {-0.05, 0.10};
  l.point_b_ref = {-0.04, 0.20};
  l.stiffness = 5e3;
  l.damping = 20;
  s.ligaments = {l};
  ContactPointSpec c;
  c.name = "back";
  c.body = "a";
  c.point_ref = {-0.06, 0.10};
  c.plane = "backrest";
  s.contacts = {c};
  s.halter.body = "head";
  s.halter.chin_ref = {0.05, 0.20};
  s.halter.occiput_ref = {-0.03, 0.22};
  s.halter.apex_ref = {0.01, 0.40};
  return s;
}

inline DeviceSpec chain_device(bool reclined, double friction = 0.5) {
  DeviceSpec d;
  d.name = reclined ? "test-inclined" : "test-sitting";
  d.recline_by_angle = reclined;
  d.pull = reclined ? PullMode::vertical : PullMode::rotated_forward;
  d.vertex_ref = {-0.05, 0.05};
  PlaneSpec back;
  back.name = "backrest";
  back.point = {-0.06, 0.0};
  back.normal = {1, 0};
  back.friction = friction;
  d.planes = {back};
  return d;
}

}  // namespace traction::test
