#include "mujoco_model.hpp"

#include <sstream>
#include <vector>

namespace traction::bench {

namespace {

/// "0 y z" of a planar vector (MuJoCo's x is the model's lateral axis).
std::string v3(const Vec2& p) {
  std::ostringstream o;
  o.precision(17);
  o << "0 " << p.x() << " " << p.y();
  return o.str();
}

class Writer {
 public:
  explicit Writer(const Model& m) : m_(m) {}

  std::string body(int b, int depth) {
    std::ostringstream o;
    const std::string pad(2 * depth, ' ');
    const BodySpec& B = m_.body(b);
    const int j = m_.parent_joint(b);
    const int parent = m_.joint_parent(j);
    o << pad << "<body name='" << B.name << "' pos='" << v3(B.com_ref - m_.body(parent).com_ref) << "'>\n";
    o << pad << "  <inertial pos='0 0 0' mass='" << B.mass << "' diaginertia='" << B.inertia.x() << " "
      << B.inertia.y() << " " << B.inertia.z() << "'/>\n";
    const JointSpec& J = m_.joint(j);
    static const char* axis[3] = {"0 1 0", "0 0 1", "1 0 0"};
    for (Dof d : kAllDofs) {
      const DofSpec& ds = J.dof(d);
      if (ds.mode == DofMode::locked) continue;
      const int i = static_cast<int>(d);
      o << pad << "  <joint name='" << J.name << "_" << dof_name(d) << "' type='"
        << (d == Dof::theta ? "hinge" : "slide") << "' axis='" << axis[i] << "' pos='"
        << v3(m_.anchor_in_child(j)) << "'";
      if (const ForceLawPtr& law = m_.dof_law(j, d)) {
        const LawEval e = law->evaluate(0.0, 0.0);
        o << " stiffness='" << e.stiffness << "' damping='" << e.damping << "'";
      }
      if (ds.rom) o << " limited='true' range='" << ds.rom->q_min << " " << ds.rom->q_max << "'";
      o << "/>\n";
    }
    for (std::size_t i = 0; i < m_.contacts().size(); ++i)
      if (m_.contacts()[i].body == b)
        o << pad << "  <geom name='contact" << i << "' type='sphere' size='0.002' pos='"
          << v3(m_.contacts()[i].point) << "' contype='0' conaffinity='0' mass='0'/>\n";
    for (std::size_t i = 0; i < m_.ligaments().size(); ++i) {
      const auto& l = m_.ligaments()[i];
      if (l.a == b) o << pad << "  <site name='lig" << i << "a' pos='" << v3(l.pa) << "'/>\n";
      if (l.b == b) o << pad << "  <site name='lig" << i << "b' pos='" << v3(l.pb) << "'/>\n";
    }
    for (int c = 0; c < m_.joint_count(); ++c)
      if (m_.joint_parent(c) == b) o << body(m_.joint_child(c), depth + 1);
    o << pad << "</body>\n";
    return o.str();
  }

 private:
  const Model& m_;
};

}  // namespace

std::string mujoco_mjcf(const Model& m, const Scene& sc, double dt) {
  std::ostringstream o;
  o.precision(17);
  const Vec2 g = rotate(-sc.recline, sc.gravity_W);
  o << "<mujoco model='" << m.name() << "-same-size'>\n  <compiler angle='radian'/>\n"
    << "  <option timestep='" << dt << "' integrator='Euler' gravity='" << v3(g) << "'/>\n"
    << "  <worldbody>\n";
  // The chair's planes, in the chair's frame (MuJoCo's plane normal is its z).
  for (std::size_t i = 0; i < sc.planes.size(); ++i) {
    const auto& p = sc.planes[i];
    o << "    <geom name='plane_" << p.name << "' type='plane' size='1 1 0.1' pos='"
      << v3(sc.world_to_chair(p.point_W)) << "' zaxis='" << v3(rotate(-sc.recline, p.normal_W))
      << "' contype='0' conaffinity='0'/>\n";
  }
  Writer w(m);
  for (int j = 0; j < m.joint_count(); ++j)
    if (m.joint_parent(j) == m.base_body()) {
      // The base's children, placed relative to the (fixed) base.
      o << "    <body name='base_" << j << "' pos='" << v3(m.body(m.base_body()).com_ref) << "'>\n";
      o << w.body(m.joint_child(j), 3);
      o << "    </body>\n";
    }
  o << "  </worldbody>\n  <contact>\n";
  for (std::size_t i = 0; i < m.contacts().size(); ++i) {
    const auto& c = m.contacts()[i];
    for (const auto& p : sc.planes)
      if (p.name == c.plane)
        o << "    <pair geom1='contact" << i << "' geom2='plane_" << p.name << "' condim='3' friction='"
          << p.friction << " " << p.friction << " 0.005 0.0001 0.0001'/>\n";
  }
  o << "  </contact>\n  <tendon>\n";
  for (std::size_t i = 0; i < m.ligaments().size(); ++i) {
    const auto& l = m.ligaments()[i];
    // No tendon damper: MuJoCo applies it explicitly (unstable at this step on
    // a vertebra); the limit (the taut ligament) is a constraint row.
    o << "    <spatial name='lig" << i << "' limited='true' range='0 " << l.law.L0 << "'><site site='lig" << i
      << "a'/><site site='lig" << i << "b'/></spatial>\n";
  }
  o << "  </tendon>\n</mujoco>\n";
  return o.str();
}

}  // namespace traction::bench
