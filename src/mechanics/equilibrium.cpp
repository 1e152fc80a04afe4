// The static equilibrium of a placed model (include/traction/mechanics/equilibrium.hpp):
// pseudo-transient continuation on the generalised coordinates.
#include "traction/mechanics/equilibrium.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace traction {

namespace {

/// One generalised coordinate: a DOF of a joint that is not locked, and the
/// bodies it moves (the child's subtree).
struct Coordinate {
  int joint = -1;
  Dof dof = Dof::theta;
  std::vector<int> subtree;
};

std::vector<Coordinate> coordinates_of(const Model& m) {
  std::vector<std::vector<int>> children(m.body_count());
  for (int j = 0; j < m.joint_count(); ++j) children[m.joint_parent(j)].push_back(m.joint_child(j));
  std::vector<Coordinate> out;
  for (int j = 0; j < m.joint_count(); ++j)
    for (Dof d : kAllDofs) {
      if (m.joint(j).dof(d).mode == DofMode::locked) continue;
      Coordinate c;
      c.joint = j;
      c.dof = d;
      std::vector<int> todo{m.joint_child(j)};
      while (!todo.empty()) {
        const int b = todo.back();
        todo.pop_back();
        c.subtree.push_back(b);
        for (int k : children[b]) todo.push_back(k);
      }
      std::sort(c.subtree.begin(), c.subtree.end());  // a fixed summation order
      out.push_back(std::move(c));
    }
  return out;
}

/// Q(q) and the poses of q, with the storage kept between calls.
class Statics {
 public:
  Statics(const ForceModel& f, const std::vector<Pose2>& start) : f_(f), m_(f.model()) {
    coords_ = coordinates_of(m_);
    base_ = start[m_.base_body()];
    s_.bodies.resize(m_.body_count());
    for (int b = 0; b < m_.body_count(); ++b) s_.bodies[b].pose = start[b];
    q_.resize(m_.joint_count());
    for (int j = 0; j < m_.joint_count(); ++j) q_[j] = joint_coords(m_, j, s_).q;
  }

  int size() const { return static_cast<int>(coords_.size()); }
  bool is_angle(int i) const { return coords_[i].dof == Dof::theta; }

  Eigen::VectorXd coordinates() const {
    Eigen::VectorXd x(size());
    for (int i = 0; i < size(); ++i) x(i) = q_[coords_[i].joint][static_cast<int>(coords_[i].dof)];
    return x;
  }

  std::vector<Pose2> poses(const Eigen::VectorXd& x) {
    for (int i = 0; i < size(); ++i) q_[coords_[i].joint][static_cast<int>(coords_[i].dof)] = x(i);
    return forward_kinematics(m_, base_, q_);
  }

  /// Generalised forces at x, N and N·m.
  Eigen::VectorXd forces(const Eigen::VectorXd& x) { return forces_at(poses(x)); }

  Eigen::VectorXd forces_at(const std::vector<Pose2>& poses) {
    for (int b = 0; b < m_.body_count(); ++b) {
      s_.bodies[b].pose = poses[b];
      s_.bodies[b].v.setZero();
      s_.bodies[b].omega = 0.0;
    }
    f_.evaluate(s_, loads_);
    std::vector<Wrench> w = loads_.wrenches(m_, s_);
    const Vec2 g = f_.scene().gravity_W;
    for (int b = 0; b < m_.body_count(); ++b)
      if (!m_.body(b).is_base) w[b].force += m_.body(b).mass * g;
    Eigen::VectorXd Q(size());
    for (int i = 0; i < size(); ++i) {
      const Coordinate& c = coords_[i];
      const int j = c.joint;
      if (c.dof == Dof::theta) {
        const Vec2 a_c = poses[m_.joint_child(j)].to_world(m_.anchor_in_child(j));
        double M = 0.0;
        for (int b : c.subtree) M += w[b].torque + cross(poses[b].p - a_c, w[b].force);
        Q(i) = M;
      } else {
        const Vec2 e = rotate(poses[m_.joint_parent(j)].theta, c.dof == Dof::shear ? Vec2(1, 0) : Vec2(0, 1));
        Vec2 F(0, 0);
        for (int b : c.subtree) F += w[b].force;
        Q(i) = e.dot(F);
      }
    }
    return Q;
  }

  /// Q with moments divided by kMomentArm (the residual's norm).
  Eigen::VectorXd scaled(const Eigen::VectorXd& Q) const {
    Eigen::VectorXd r = Q;
    for (int i = 0; i < size(); ++i)
      if (is_angle(i)) r(i) /= kMomentArm;
    return r;
  }

  /// K = -dQ/dq by central differences.
  Eigen::MatrixXd stiffness(const Eigen::VectorXd& x) {
    const int n = size();
    Eigen::MatrixXd K(n, n);
    for (int k = 0; k < n; ++k) {
      const double h = is_angle(k) ? 1e-6 : 1e-7;
      Eigen::VectorXd xp = x, xm = x;
      xp(k) += h;
      xm(k) -= h;
      K.col(k) = -(forces(xp) - forces(xm)) / (2 * h);
    }
    return K;
  }

  SimState state_at(const std::vector<Pose2>& poses) const {
    SimState s;
    s.bodies.resize(poses.size());
    for (std::size_t b = 0; b < poses.size(); ++b) s.bodies[b].pose = poses[b];
    return s;
  }

 private:
  const ForceModel& f_;
  const Model& m_;
  std::vector<Coordinate> coords_;
  Pose2 base_;
  std::vector<std::array<double, 3>> q_;
  SimState s_;
  LoadSet loads_;
};

}  // namespace

std::vector<double> generalised_forces(const ForceModel& forces, const std::vector<Pose2>& poses) {
  Statics st(forces, poses);
  const Eigen::VectorXd Q = st.forces_at(poses);
  return {Q.data(), Q.data() + Q.size()};
}

Equilibrium solve_equilibrium(const ForceModel& forces, const std::vector<Pose2>& start,
                              const EquilibriumOptions& opt) {
  Statics st(forces, start);
  const int n = st.size();
  Equilibrium eq;
  eq.coordinates = n;
  Eigen::VectorXd x = st.coordinates();
  Eigen::VectorXd Q = st.forces(x);
  // The merit: each generalised force over its own stiffness at the start
  // (m or rad: how far each coordinate is from balancing), so that a step
  // that balances a soft coordinate (the arms, the hip) is not refused for a
  // small force it leaves in a stiff one (a disc's axial DOF).
  Eigen::VectorXd W = st.stiffness(x).diagonal().cwiseAbs();
  {
    const double wmax = std::max(W.maxCoeff(), 1e-300);
    for (int i = 0; i < n; ++i) W(i) = 1.0 / std::max(W(i), 1e-6 * wmax);
  }
  auto merit = [&](const Eigen::VectorXd& q) { return W.cwiseProduct(q).norm(); };
  // A step is accepted if its merit is below the largest of the last few
  // (non-monotone, Grippo, Lampariello & Lucidi 1986): the flow may pass a
  // kink (a contact touching, a ligament going taut) where the merit rises.
  constexpr std::size_t kMeritWindow = 8;
  std::vector<double> recent{merit(Q)};
  constexpr double kMaxStepM = 0.01, kMaxStepRad = 0.1;
  constexpr double kDtauMax = 1e14;  // at this pseudo-time step the step is Newton's to ~1e-14
  double dtau = 1.0;
  std::ostringstream why;
  for (eq.iterations = 0; eq.iterations < opt.max_iterations; ++eq.iterations) {
    eq.residual = st.scaled(Q).lpNorm<Eigen::Infinity>();
    if (eq.residual <= opt.force_tolerance) {
      eq.converged = true;
      why << "residual " << eq.residual << " N <= " << opt.force_tolerance << " N";
      break;
    }
    const Eigen::MatrixXd K = st.stiffness(x);
    Eigen::VectorXd D = K.diagonal().cwiseAbs();
    const double dmax = std::max(D.maxCoeff(), 1e-300);
    for (int i = 0; i < n; ++i) D(i) = std::max(D(i), 1e-9 * dmax);
    // A step refused (below) is retried with a smaller dtau: more of the
    // flow's damping, a shorter step along it.
    const double ref = *std::max_element(recent.begin(), recent.end());
    bool accepted = false;
    Eigen::VectorXd dx, x_new, Q_new;
    double m_new = ref;
    for (int retry = 0; retry < 60 && !accepted; ++retry) {
      Eigen::MatrixXd A = K;
      A.diagonal() += D / dtau;
      dx = A.colPivHouseholderQr().solve(Q);
      // At most 1 cm or 0.1 rad per coordinate and step: one with no
      // stiffness yet (along a contact at zero penetration, which carries no
      // friction) would otherwise jump by metres.
      for (int i = 0; i < n; ++i) {
        const double cap = st.is_angle(i) ? kMaxStepRad : kMaxStepM;
        dx(i) = std::clamp(dx(i), -cap, cap);
      }
      x_new = x + dx;
      Q_new = st.forces(x_new);
      m_new = merit(Q_new);
      // The forces' work along the step (Simpson's rule), -dV for the
      // conservative part: positive while the flow runs downhill, also where
      // the residual rises (over the shoulder of a potential's hump).
      const double work = dx.dot(Q + 4.0 * st.forces(x + 0.5 * dx) + Q_new) / 6.0;
      // Downhill steps are taken; an uphill one (towards a hump's top, an
      // unstable rest) only while the work is rounding (forces below the
      // tolerance along it, as in the last Newton steps) and the merit falls.
      const double noise = opt.force_tolerance * dx.lpNorm<1>();
      accepted = dx.allFinite() && std::isfinite(m_new) && (work > noise || (m_new < ref && work > -noise));
      if (!accepted) dtau *= 0.25;
    }
    if (!accepted) {
      why << "no step went downhill from a residual of " << eq.residual << " N";
      break;
    }
    eq.last_step = dx.lpNorm<Eigen::Infinity>();
    const bool newton = dtau >= kDtauMax;
    // Switched evolution relaxation: dtau grows (at least doubles) as the merit falls.
    dtau = std::min(kDtauMax, dtau * std::max(2.0, recent.back() / std::max(m_new, 1e-300)));
    x = x_new;
    Q = Q_new;
    recent.push_back(m_new);
    if (recent.size() > kMeritWindow) recent.erase(recent.begin());
    if (newton && eq.last_step <= opt.step_tolerance &&
        st.scaled(Q).lpNorm<Eigen::Infinity>() <= opt.floor_tolerance) {
      ++eq.iterations;
      eq.residual = st.scaled(Q).lpNorm<Eigen::Infinity>();
      eq.converged = true;
      why << "Newton step " << eq.last_step << " <= " << opt.step_tolerance << " (residual " << eq.residual
          << " N)";
      break;
    }
  }
  eq.residual = st.scaled(Q).lpNorm<Eigen::Infinity>();
  if (!eq.converged && why.tellp() == 0)
    why << "not converged in " << opt.max_iterations << " iterations (residual " << eq.residual << " N)";
  eq.poses = st.poses(x);
  // The anchors the run state takes at the solution: what commit() sets
  // (a contact at its friction cap moves its anchor to s + f_t / k).
  ForceModel at_rest = forces;
  at_rest.commit(st.state_at(eq.poses), 0.0);
  eq.anchors = at_rest.friction_anchors();
  eq.contacts = at_rest.contact_states();
  eq.message = why.str();
  return eq;
}

}  // namespace traction
