#include "ode_realisation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace traction::ode_detail {

SoftConstraint soft_constraint(double f_elastic, double k, double c, double h, bool with_elastic) {
  SoftConstraint sc;
  const double hk = h * k;
  sc.erp = hk / (hk + c);
  sc.cfm = 1.0 / (hk + c);
  sc.offset = (with_elastic && k > 0.0) ? f_elastic / k : 0.0;
  return sc;
}

double free_inverse_mass(const Model& m, const SimState& s, int b, const Vec2& p_W, const Vec2& u) {
  if (b < 0 || b == m.base_body()) return 0.0;
  const BodySpec& body = m.body(b);
  const Vec2 r = p_W - s.bodies[b].pose.p;
  const double arm = cross(r, u);
  return 1.0 / body.mass + arm * arm / body.inertia.x();
}

double free_inverse_inertia(const Model& m, int b) {
  if (b < 0 || b == m.base_body()) return 0.0;
  return 1.0 / m.body(b).inertia.x();
}

int contact_substeps(const Model& m, const Scene& scene, const SimState& s, double dt, std::string* why) {
  constexpr int kMax = 64;
  int n = 1;
  std::string limiting;
  for (const auto& c : m.contacts()) {
    const Scene::Plane* plane = nullptr;
    for (const auto& p : scene.planes)
      if (p.name == c.plane) plane = &p;
    if (!plane || c.body == m.base_body()) continue;
    const Vec2 p_W = s.bodies[c.body].pose.to_world(c.point);
    // The normal, and the tangent when friction is on (its regularisation is
    // taken as stiff as the normal: an upper bound for the anchor spring).
    std::vector<Vec2> dirs{plane->normal_W};
    if (plane->friction > 0.0) dirs.push_back(rotate(kPi / 2, plane->normal_W));
    for (const Vec2& u : dirs) {
      const double w = free_inverse_mass(m, s, c.body, p_W, u);
      int need = 1;
      while (need < kMax && !explicit_stable(plane->stiffness, plane->damping, w, dt / need, kContactMargin))
        ++need;
      if (need > n) {
        n = need;
        limiting = "contact of '" + m.body(c.body).name + "' on '" + c.plane + "'";
      }
    }
  }
  if (why) {
    std::ostringstream os;
    if (n == 1)
      os << "1: the implicit elements are stable at any step and every explicit "
            "contact is stable with margin "
         << kContactMargin << " at dt";
    else
      os << n << ": the explicit " << limiting << " needs h <= dt/" << n << " for stability with margin "
         << kContactMargin;
    *why = os.str();
  }
  return n;
}

}  // namespace traction::ode_detail
