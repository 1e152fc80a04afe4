// ForceModel: the joints' laws, ligaments, chair contacts and the halter.
#include "traction/mechanics/loads.hpp"
#include "traction/mechanics/stability.hpp"
#include "traction/model/phase_timer.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace traction {

namespace {
/// Unit tangent of a plane: its normal turned by +90° about +x.
Vec2 tangent_of(const Vec2& n) { return rotate(kPi / 2, n); }
}  // namespace

std::vector<Wrench> LoadSet::wrenches(const Model& m, const SimState& s) const {
  std::vector<Wrench> w(m.body_count());
  for (const auto& d : dofs) {
    std::array<double, 3> f{0, 0, 0};
    f[static_cast<int>(d.dof)] = d.eval.force;
    add_joint_wrenches(m, d.joint, s, f, w);
  }
  for (const auto& l : lines) {
    if (l.length <= 0) continue;
    const Vec2 u = (l.pb_W - l.pa_W) / l.length;
    const double T = l.tension();
    add_point_force(s, l.body_a, l.pa_W, T * u, w);
    add_point_force(s, l.body_b, l.pb_W, -T * u, w);
  }
  for (const auto& p : points) add_point_force(s, p.body, p.p_W, p.f_W, w);
  return w;
}

ForceModel::ForceModel(ModelPtr model, Scene scene) : model_(std::move(model)), scene_(std::move(scene)) {
  fixed_dir_W_ = scene_.pull_dir_W;
  for (const auto& c : model_->contacts()) {
    int plane = -1;
    for (std::size_t i = 0; i < scene_.planes.size(); ++i)
      if (scene_.planes[i].name == c.plane) plane = static_cast<int>(i);
    if (plane < 0)
      throw std::invalid_argument("contact on a body names plane '" + c.plane + "', which the scene lacks");
    contact_plane_.push_back(plane);
    const Vec2 p_W = scene_.initial_poses[c.body].to_world(c.point);
    anchor_.push_back(tangent_of(scene_.planes[plane].normal_W).dot(p_W));
  }
  if (!scene_.initial_anchors.empty()) {
    if (scene_.initial_anchors.size() != anchor_.size())
      throw std::invalid_argument("the scene has " + std::to_string(scene_.initial_anchors.size()) +
                                  " initial friction anchors for a model of " +
                                  std::to_string(anchor_.size()) + " contacts");
    anchor_ = scene_.initial_anchors;
  }
  contact_state_.resize(anchor_.size());
}

Vec2 ForceModel::apex_W(const SimState& s) const {
  const int h = model_->halter_body();
  return s.bodies[h].pose.to_world(model_->to_body(h, model_->spec().halter.apex_ref));
}

void ForceModel::fix_pulley(const SimState& s) {
  if (scene_.pulley_distance > 0) {
    pulley_W_ = apex_W(s) + scene_.pulley_distance * scene_.pull_dir_W;
    pulley_fixed_ = true;
  } else {
    fixed_dir_W_ = scene_.pull_dir_W;
    pulley_fixed_ = false;
  }
}

Vec2 ForceModel::pull_direction_W(const SimState& s) const {
  if (!pulley_fixed_) return fixed_dir_W_;
  const Vec2 d = pulley_W_ - apex_W(s);
  const double n = d.norm();
  return n > 0 ? Vec2(d / n) : fixed_dir_W_;
}

LoadSet ForceModel::evaluate(const SimState& s) const {
  LoadSet out;
  evaluate(s, out);
  return out;
}

void ForceModel::evaluate(const SimState& s, LoadSet& out) const {
  out.dofs.clear();
  out.lines.clear();
  out.points.clear();
  const Model& m = *model_;
  {
    ScopedPhase timer(Phase::core_forces);
    for (int j = 0; j < m.joint_count(); ++j) {
      bool any = false;
      for (Dof d : kAllDofs) any = any || m.dof_law(j, d);
      if (!any) continue;
      const JointCoords c = joint_coords(m, j, s);
      for (Dof d : kAllDofs) {
        const ForceLawPtr& law = m.dof_law(j, d);
        if (!law) continue;
        const int i = static_cast<int>(d);
        out.dofs.push_back({j, d, c.q[i], c.qd[i], law->evaluate(c.q[i], c.qd[i])});
      }
    }
    for (std::size_t i = 0; i < m.ligaments().size(); ++i) {
      const auto& l = m.ligaments()[i];
      const BodyState& A = s.bodies[l.a];
      const BodyState& B = s.bodies[l.b];
      LineLoad ll;
      ll.index = static_cast<int>(i);
      ll.body_a = l.a;
      ll.body_b = l.b;
      ll.pa_W = A.pose.to_world(l.pa);
      ll.pb_W = B.pose.to_world(l.pb);
      const Vec2 d = ll.pb_W - ll.pa_W;
      ll.length = d.norm();
      const Vec2 u = ll.length > 0 ? Vec2(d / ll.length) : Vec2(0, 0);
      ll.rate = u.dot(B.point_velocity(l.pb) - A.point_velocity(l.pa));
      ll.eval = l.law.evaluate(ll.length, ll.rate);
      out.lines.push_back(ll);
    }
  }
  {
    ScopedPhase contacts(Phase::contacts);
    contact_loads(s, out, nullptr, nullptr);
  }
  ScopedPhase timer(Phase::core_forces);
  halter_loads(s, out);
  muscle_loads(s, out);
  tone_loads(s, out);
}

double ForceModel::halter_force() const {
  // The halter's pre-tension holds before the ramp; the pull never falls below it.
  return std::max(traction_force_, model_->spec().halter.pretension);
}

// Muscle / follower line (docs/theory.md): one tension T = preload + gain F_h
// along every piece of the path between consecutive guide points on different
// bodies; each piece pulls its two guide points together (compression of the
// column between them). Net force on the whole path is zero; on a body with
// guide points i (ends excluded) it is T (u_{i,i+1} - u_{i-1,i}).
void ForceModel::muscle_loads(const SimState& s, LoadSet& out) const {
  const Model& m = *model_;
  if (m.muscles().empty()) return;
  const double F = halter_force();
  for (const auto& mu : m.muscles()) {
    const double T = mu.preload + mu.gain * F;
    if (!(T > 0)) continue;
    for (std::size_t i = 0; i + 1 < mu.bodies.size(); ++i) {
      const int a = mu.bodies[i], b = mu.bodies[i + 1];
      if (a == b) continue;
      const Vec2 pa = s.bodies[a].pose.to_world(mu.points[i]);
      const Vec2 pb = s.bodies[b].pose.to_world(mu.points[i + 1]);
      const Vec2 d = pb - pa;
      const double L = d.norm();
      if (!(L > 0)) continue;
      const Vec2 u = d / L;
      out.points.push_back({a, pa, T * u});
      out.points.push_back({b, pb, -T * u});
    }
  }
}

// Postural tone (docs/theory.md): tau = -k d - c w on the body, -tau on the
// reference, d = dtheta - rest, w = domega; each as a couple of two point
// forces (zero net force) so that every backend applies it through the
// point-load path. One-sided (resists extension: only d > 0, flexion: only
// d < 0), it is clipped like a contact's normal force so that it never pulls
// the body past the rest angle: tau = min(0, -k d - c w) for d > 0.
double tone_torque(const Model::Tone& t, double d, double w) {
  const double tau = -t.k * d - t.c * w;
  switch (t.resists) {
    case ToneSide::extension:
      return d > 0 ? std::min(0.0, tau) : 0.0;
    case ToneSide::flexion:
      return d < 0 ? std::max(0.0, tau) : 0.0;
    case ToneSide::both:
      break;
  }
  return tau;
}

void ForceModel::tone_loads(const SimState& s, LoadSet& out) const {
  const Model& m = *model_;
  for (const auto& t : m.tones()) {
    const BodyState& B = s.bodies[t.body];
    const BodyState& R = s.bodies[t.reference];
    const double tau = tone_torque(t, B.pose.theta - R.pose.theta - t.rest, B.omega - R.omega);
    if (tau == 0.0) continue;
    constexpr double a = 0.05;  // half the couple's arm, m (any value gives the same couple)
    const Vec2 e(a, 0.0), f(0.0, tau / (2 * a));
    out.points.push_back({t.body, B.pose.p + e, f});
    out.points.push_back({t.body, B.pose.p - e, -f});
    out.points.push_back({t.reference, R.pose.p + e, -f});
    out.points.push_back({t.reference, R.pose.p - e, f});
  }
}

void ForceModel::commit(const SimState& s, double /*h*/) {
  ScopedPhase timer(Phase::contacts);
  commit_loads_.points.clear();
  next_anchor_ = anchor_;
  contact_loads(s, commit_loads_, &next_anchor_, &contact_state_);
  anchor_.swap(next_anchor_);
}

// Contact of a body point with a chair plane (docs/model-spec.md §6):
//   penetration d = -n·(p - x0); normal force N = max(0, k d - c v_n) while d > 0.
// Friction is an elastic-plastic "anchor" spring along the tangent t (one
// state per contact, the anchor's tangent coordinate a):
//   f_t = -k_t (s - a) - c_t v_t, limited to |f_t| <= mu N; when the elastic part
//   alone exceeds mu N the contact slides and the anchor follows so that
//   k_t |s - a| = mu N. k_t = k and c_t = c of the plane [chosen]. This holds a
//   resting pose exactly (no creep) and is the same in every engine.
void ForceModel::contact_loads(const SimState& s, LoadSet& out, std::vector<double>* new_anchor,
                               std::vector<ContactState>* states) const {
  const Model& m = *model_;
  for (std::size_t i = 0; i < m.contacts().size(); ++i) {
    const auto& c = m.contacts()[i];
    const Scene::Plane& pl = scene_.planes[contact_plane_[i]];
    const BodyState& B = s.bodies[c.body];
    const Vec2 p = B.pose.to_world(c.point);
    const Vec2 v = B.point_velocity(c.point);
    const Vec2 n = pl.normal_W, t = tangent_of(n);
    const double depth = -n.dot(p - pl.point_W);
    const double st = t.dot(p), vt = t.dot(v);
    ContactState cs;
    double a = anchor_[i];
    if (depth > 0) {
      const double N = std::max(0.0, pl.stiffness * depth - pl.damping * n.dot(v));
      double ft = 0.0;
      if (pl.friction > 0 && N > 0) {
        const double limit = pl.friction * N;
        const double elastic = -pl.stiffness * (st - a);
        if (std::abs(elastic) > limit) {
          cs.sliding = true;
          ft = std::copysign(limit, elastic);
          a = st + ft / pl.stiffness;
        } else {
          ft = std::clamp(elastic - pl.damping * vt, -limit, limit);
        }
      } else {
        a = st;
      }
      cs.touching = N > 0;
      cs.normal_force = N;
      cs.tangent_force = ft;
      out.points.push_back({c.body, p, N * n + ft * t});
    } else {
      a = st;  // out of contact: the anchor follows the point
    }
    if (new_anchor) (*new_anchor)[i] = a;
    if (states) (*states)[i] = cs;
  }
}

namespace {

/// Sling halter: the apex is where the rope pulls it furthest along `d` within
/// both strap lengths (docs/model-spec.md §6). Returns the strap tensions (chin, occiput).
std::pair<double, double> sling_tensions(const Vec2& chin, const Vec2& occ, double L1, double L2,
                                         const Vec2& d, double F, Vec2& apex) {
  // Only the chin strap taut: apex = chin + L1 d, if within the occiput strap.
  const Vec2 x1 = chin + L1 * d, x2 = occ + L2 * d;
  if ((x1 - occ).norm() <= L2) {
    apex = x1;
    return {F, 0.0};
  }
  if ((x2 - chin).norm() <= L1) {
    apex = x2;
    return {0.0, F};
  }
  // Both taut: the apex is an intersection of the two circles, the one further along d.
  const Vec2 e = occ - chin;
  const double D = e.norm();
  const double a = (L1 * L1 - L2 * L2 + D * D) / (2 * D);
  const double h = std::sqrt(std::max(0.0, L1 * L1 - a * a));
  const Vec2 mid = chin + a * e / D, perp = rotate(kPi / 2, e / D);
  const Vec2 c1 = mid + h * perp, c2 = mid - h * perp;
  apex = d.dot(c1) >= d.dot(c2) ? c1 : c2;
  // Equilibrium of the apex: F d = T1 u1 + T2 u2, u = unit vectors apex -> strap end... reversed.
  const Vec2 u1 = (apex - chin).normalized(), u2 = (apex - occ).normalized();
  Eigen::Matrix2d A;
  A << u1.x(), u2.x(), u1.y(), u2.y();
  const Eigen::Vector2d T = A.colPivHouseholderQr().solve(Eigen::Vector2d(F * d.x(), F * d.y()));
  return {std::max(0.0, T(0)), std::max(0.0, T(1))};
}

}  // namespace

void ForceModel::halter_loads(const SimState& s, LoadSet& out) const {
  const double F = halter_force();
  if (F == 0.0) return;
  const Model& m = *model_;
  const HalterSpec& hs = m.spec().halter;
  const int h = m.halter_body();
  const Pose2& P = s.bodies[h].pose;
  const Vec2 chin = P.to_world(m.to_body(h, hs.chin_ref));
  const Vec2 occ = P.to_world(m.to_body(h, hs.occiput_ref));
  const Vec2 d = pull_direction_W(s);
  if (hs.mode == HalterMode::split) {
    out.points.push_back({h, chin, F * hs.chin_fraction * d});
    out.points.push_back({h, occ, F * (1 - hs.chin_fraction) * d});
    return;
  }
  const double L1 = (hs.apex_ref - hs.chin_ref).norm(), L2 = (hs.apex_ref - hs.occiput_ref).norm();
  Vec2 apex;
  const auto [T1, T2] = sling_tensions(chin, occ, L1, L2, d, F, apex);
  if (T1 > 0) out.points.push_back({h, chin, T1 * (apex - chin).normalized()});
  if (T2 > 0) out.points.push_back({h, occ, T2 * (apex - occ).normalized()});
}

// ---- stiffness estimate -----------------------------------------------------

double StiffnessEstimate::max_step(double safety) const {
  // Symplectic Euler on m x'' = -k x - c x' is stable iff h^2 w^2 + 2 h g < 4
  // (w^2 = k/m, g = c/m). The bound uses the largest w and g of the model,
  // each from its own matrix, which is conservative.
  double h;
  if (omega_max <= 0)
    h = gamma_max > 0 ? 2.0 / gamma_max : 1e9;
  else
    h = (-gamma_max + std::sqrt(gamma_max * gamma_max + 4 * omega_max * omega_max)) / (omega_max * omega_max);
  return safety * h;
}

StiffnessEstimate estimate_stiffness(const ForceModel& f, const SimState& s0) {
  // K = sum k_i J_i^T J_i and C = sum c_i J_i^T J_i over every element, with
  // J_i the gradient of the element's coordinate (joint DOF, ligament length,
  // contact depth and tangent) with respect to the bodies' coordinates
  // (y, z, theta each), by central differences of the core's kinematics, and
  // k_i, c_i each element's stiffest values. Geometric stiffness of the pull is
  // left out (it is O(F/L), small against the discs).
  const Model& m = f.model();
  const Scene& sc = f.scene();
  std::vector<int> slot(m.body_count(), -1);
  int n = 0;
  for (int b = 0; b < m.body_count(); ++b)
    if (!m.body(b).is_base) slot[b] = 3 * (n++);
  n *= 3;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n), C = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd minv_sqrt(n);
  for (int b = 0; b < m.body_count(); ++b)
    if (slot[b] >= 0) {
      minv_sqrt(slot[b]) = minv_sqrt(slot[b] + 1) = 1.0 / std::sqrt(m.body(b).mass);
      minv_sqrt(slot[b] + 2) = 1.0 / std::sqrt(m.body(b).inertia.x());
    }
  auto moved = [&](int b, int c, double e) {
    SimState s = s0;
    BodyState& B = s.bodies[b];
    (c == 0 ? B.pose.p.x() : c == 1 ? B.pose.p.y() : B.pose.theta) += e;
    return s;
  };
  // Adds k J^T J and c J^T J for a scalar coordinate g(state) of bodies `bodies`.
  auto add = [&](std::initializer_list<int> bodies, double k, double c, auto&& g) {
    Eigen::VectorXd J = Eigen::VectorXd::Zero(n);
    for (int b : bodies) {
      if (slot[b] < 0) continue;
      for (int comp = 0; comp < 3; ++comp) {
        const double e = comp == 2 ? 1e-6 : 1e-7;
        J(slot[b] + comp) = (g(moved(b, comp, e)) - g(moved(b, comp, -e))) / (2 * e);
      }
    }
    K += k * J * J.transpose();
    C += c * J * J.transpose();
  };
  for (int j = 0; j < m.joint_count(); ++j)
    for (Dof d : kAllDofs) {
      const ForceLawPtr& law = m.dof_law(j, d);
      if (!law) continue;
      const LawBounds lb = trial_span_bounds(*law, d == Dof::theta);
      const double k = lb.stiffness, c = lb.damping;
      add({m.joint_parent(j), m.joint_child(j)}, k, c,
          [&](const SimState& s) { return joint_coords(m, j, s).q[static_cast<int>(d)]; });
    }
  for (const auto& l : m.ligaments())
    add({l.a, l.b}, l.law.k, l.law.c, [&](const SimState& s) {
      return (s.bodies[l.b].pose.to_world(l.pb) - s.bodies[l.a].pose.to_world(l.pa)).norm();
    });
  for (const auto& t : m.tones())
    add({t.body, t.reference}, t.k, t.c,
        [&](const SimState& s) { return s.bodies[t.body].pose.theta - s.bodies[t.reference].pose.theta; });
  for (const auto& ct : m.contacts())
    for (const auto& pl : sc.planes) {
      if (pl.name != ct.plane) continue;
      add({ct.body}, pl.stiffness, pl.damping,
          [&](const SimState& s) { return pl.normal_W.dot(s.bodies[ct.body].pose.to_world(ct.point)); });
      if (pl.friction > 0)
        add({ct.body}, pl.stiffness, pl.damping, [&](const SimState& s) {
          return tangent_of(pl.normal_W).dot(s.bodies[ct.body].pose.to_world(ct.point));
        });
    }
  auto largest = [&](const Eigen::MatrixXd& A) {
    const Eigen::MatrixXd S = minv_sqrt.asDiagonal() * A * minv_sqrt.asDiagonal();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(S, Eigen::EigenvaluesOnly);
    return std::max(0.0, es.eigenvalues().maxCoeff());
  };
  StiffnessEstimate est;
  est.omega_max = std::sqrt(largest(K));
  est.gamma_max = largest(C);
  return est;
}

}  // namespace traction
