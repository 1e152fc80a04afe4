// Force laws of the spine. Every engine uses these; none uses its own springs.
//
// Each law maps a generalised coordinate q (m or rad) and its rate qd to the
// generalised force f acting on q (N or N·m; positive f pushes q upward), its
// tangent stiffness k_t = -df/dq, its damping c = -df/dqd and its stored
// (elastic) energy E(q) with f_elastic = -dE/dq. Backends that integrate
// explicitly apply f; backends that realise springs implicitly use
// (f_elastic, k_t, c) at the current state, which reaches the same equilibrium.
#pragma once
#include <memory>
#include <string>
#include <vector>

namespace traction {

/// Result of evaluating a law at (q, qd).
struct LawEval {
  double force = 0.0;      ///< total generalised force f = f_elastic + f_damping
  double elastic = 0.0;    ///< elastic part f_elastic(q)
  double stiffness = 0.0;  ///< tangent stiffness k_t = -d f_elastic / dq  (>= 0 for the laws here)
  double damping = 0.0;    ///< c = -d f / d qd
  LawEval& operator+=(const LawEval& o) {
    force += o.force;
    elastic += o.elastic;
    stiffness += o.stiffness;
    damping += o.damping;
    return *this;
  }
};

/// Largest tangent stiffness and damping of a law over an interval of q
/// (ForceLaw::bounds). Both >= 0; +inf when a law cannot bound them.
struct LawBounds {
  double stiffness = 0.0;  ///< N/m or N·m/rad
  double damping = 0.0;    ///< N·s/m or N·m·s/rad
};

class ForceLaw {
 public:
  virtual ~ForceLaw() = default;
  virtual LawEval evaluate(double q, double qd) const = 0;
  /// Bounds of the law's tangent stiffness and damping over q in [q_lo, q_hi]
  /// (either end may be infinite) and any rate. Contract: for every q in the
  /// interval and every qd, evaluate(q, qd).stiffness <= bounds(q_lo, q_hi).stiffness
  /// and evaluate(q, qd).damping <= bounds(q_lo, q_hi).damping, and both are >= 0.
  /// The engines' stable-step rule (explicit_stable, traction/mechanics/stability.hpp)
  /// uses them to choose implicit or explicit realisation, so a tight bound keeps
  /// an element explicit where it can be. The laws here return the exact maximum
  /// (SumLaw the sum of its parts'). The default samples evaluate() at 401 points
  /// of a finite interval (exact for piecewise-constant stiffness only when the
  /// pieces are wider than the spacing) and returns +inf on an infinite one: a law
  /// with a closed form should override it.
  virtual LawBounds bounds(double q_lo, double q_hi) const;
  /// Stored elastic energy, J. E(q0) = 0 at the law's rest point.
  virtual double energy(double q) const = 0;
  /// Short kind name: "linear", "bilinear", "curve", "rom-limit", "sum".
  virtual std::string kind() const = 0;
  /// One line with the parameters and their units (for `traction describe`).
  /// `rotational` selects the rotational units (Nm/deg) over the translational (N/mm).
  virtual std::string describe(bool rotational) const = 0;
  /// The law with all stiffnesses multiplied by `k_scale` and dampings by `c_scale`.
  virtual std::shared_ptr<const ForceLaw> scaled(double k_scale, double c_scale) const = 0;
};
using ForceLawPtr = std::shared_ptr<const ForceLaw>;

/// Linear spring-damper.
///   f = -k (q - q0) - c qd,     E = 1/2 k (q - q0)^2
/// k [N/m | N·m/rad] >= 0, c [N·s/m | N·m·s/rad] >= 0, q0 [m | rad].
/// Source: seed T4/T13 (Model 1 discs), docs/model-spec.md §4.
class LinearLaw final : public ForceLaw {
 public:
  LinearLaw(double k, double c, double q0 = 0.0);
  LawEval evaluate(double q, double qd) const override;
  LawBounds bounds(double q_lo, double q_hi) const override;
  double energy(double q) const override;
  std::string kind() const override { return "linear"; }
  std::string describe(bool rotational) const override;
  ForceLawPtr scaled(double k_scale, double c_scale) const override;
  double k, c, q0;
};

/// Bilinear spring-damper: stiffness k_pos above q0, k_neg below.
///   f = -k_pos (q - q0) - c qd   for q > q0
///   f = -k_neg (q - q0) - c qd   for q <= q0
///   E = 1/2 k_side (q - q0)^2
/// For `axial`, k_pos is tension and k_neg compression; for `shear`, k_pos is
/// anterior and k_neg posterior. Source: seed T11 (Model 2 discs), docs/model-spec.md §4.
class BilinearLaw final : public ForceLaw {
 public:
  BilinearLaw(double k_pos, double k_neg, double c, double q0 = 0.0);
  LawEval evaluate(double q, double qd) const override;
  LawBounds bounds(double q_lo, double q_hi) const override;
  double energy(double q) const override;
  std::string kind() const override { return "bilinear"; }
  std::string describe(bool rotational) const override;
  ForceLawPtr scaled(double k_scale, double c_scale) const override;
  double k_pos, k_neg, c, q0;
};

/// Piecewise-linear restoring-moment curve about a rest angle q0.
///   f = -scale * M(q - q0) - c qd
/// M is the tabulated restoring moment (same sign as q: extension positive),
/// interpolated linearly between points and extrapolated linearly beyond the
/// ends with the end segments' slopes. The table must be strictly increasing in
/// its angle and M must be non-decreasing (a restoring law), with M(0) = 0: the
/// table is relative to the rest angle q0 (default 0; a lordotic rest posture
/// is q0 > 0, extension).
///   E(q) = scale * integral_0^(q - q0) M(s) ds  (exact for the piecewise-linear M)
/// Source: docs/model-spec.md §4 "Nonlinear moment curves" (exponential curves after Voo 1998,
/// standing in for de Jager 1996 as used by the seed §5.2.3).
class CurveLaw final : public ForceLaw {
 public:
  CurveLaw(std::vector<double> q, std::vector<double> moment, double c, double scale = 1.0, double q0 = 0.0);
  LawEval evaluate(double q, double qd) const override;
  LawBounds bounds(double q_lo, double q_hi) const override;
  double energy(double q) const override;
  std::string kind() const override { return "curve"; }
  std::string describe(bool rotational) const override;
  ForceLawPtr scaled(double k_scale, double c_scale) const override;
  /// Tabulated moment at table angle q (relative to q0, without scale), with linear extrapolation.
  double moment(double q) const;
  const std::vector<double>& q_table() const { return q_; }  ///< relative to q0
  const std::vector<double>& m_table() const { return m_; }
  double c, scale, q0;

 private:
  std::vector<double> q_, m_, e_;  // e_: cumulative energy at each table point (from q = 0)
  std::size_t segment(double q) const;
};

/// Range-of-motion limit: a one-sided spring-damper outside [q_min, q_max].
///   f = -k_lo (q - q_min) - c_lo qd   for q < q_min
///   f = -k_hi (q - q_max) - c_hi qd   for q > q_max
///   f = 0                             inside
///   E = 1/2 k_side (q - bound)^2 outside, 0 inside
/// Defaults (docs/model-spec.md §4 [chosen]): k = 100 x the DOF's stiffness on that side,
/// damping equal to the DOF's. Source: seed T3/T10 ranges.
class RangeLimit final : public ForceLaw {
 public:
  RangeLimit(double q_min, double q_max, double k_lo, double k_hi, double c_lo, double c_hi);
  LawEval evaluate(double q, double qd) const override;
  LawBounds bounds(double q_lo, double q_hi) const override;
  double energy(double q) const override;
  std::string kind() const override { return "rom-limit"; }
  std::string describe(bool rotational) const override;
  ForceLawPtr scaled(double k_scale, double c_scale) const override;
  double q_min, q_max, k_lo, k_hi, c_lo, c_hi;
};

/// Sum of laws acting on the same coordinate (a DOF's law plus its ROM limit).
class SumLaw final : public ForceLaw {
 public:
  explicit SumLaw(std::vector<ForceLawPtr> parts);
  LawEval evaluate(double q, double qd) const override;
  LawBounds bounds(double q_lo, double q_hi) const override;
  double energy(double q) const override;
  std::string kind() const override { return "sum"; }
  std::string describe(bool rotational) const override;
  ForceLawPtr scaled(double k_scale, double c_scale) const override;
  const std::vector<ForceLawPtr>& parts() const { return parts_; }

 private:
  std::vector<ForceLawPtr> parts_;
};

/// Tension-only line element (ligament), acting along the line between two
/// points. L is the current length, Ld its rate, L0 the slack length.
///   T = k (L - L0) + c Ld   while L > L0   (T clamped at >= 0: a ligament never pushes)
///   T = 0                   while L <= L0
///   E = 1/2 k (L - L0)^2 for L > L0, else 0
/// `evaluate(L, Ld)` returns force = -T (the generalised force on L: it pulls
/// the ends together), stiffness = k while taut, damping = c while taut.
/// Source: seed §5.2.1 and T12 (posterior ligaments), docs/model-spec.md §4.
class TensionOnlyLaw final : public ForceLaw {
 public:
  TensionOnlyLaw(double k, double c, double slack_length);
  LawEval evaluate(double L, double Ld) const override;
  LawBounds bounds(double q_lo, double q_hi) const override;
  double energy(double L) const override;
  std::string kind() const override { return "tension-only"; }
  std::string describe(bool rotational) const override;
  ForceLawPtr scaled(double k_scale, double c_scale) const override;
  double k, c, L0;
};

}  // namespace traction
