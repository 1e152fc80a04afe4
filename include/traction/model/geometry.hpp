// Planar (sagittal-plane) geometry: the model moves in y (anterior) and z (up)
// and rotates about +x (extension positive). SI units: m, rad.
#pragma once
#include <Eigen/Core>
#include <cmath>

namespace traction {

/// A planar vector (y, z), m. NOTE: it is an Eigen::Vector2d, so its FIRST
/// component v[0] == v.x() is world **y** (anterior) and its SECOND v[1] ==
/// v.y() is world **z** (up). Use v[0]/v[1] or the helpers wy()/wz() below.
using Vec2 = Eigen::Vector2d;
inline double wy(const Vec2& v) { return v[0]; }
inline double wz(const Vec2& v) { return v[1]; }

/// Rotation of a planar vector by angle `theta` about +x:
/// (y, z) -> (y cos - z sin, y sin + z cos). +theta turns +z toward -y
/// (backward / extension).
inline Vec2 rotate(double theta, const Vec2& v) {
  const double c = std::cos(theta), s = std::sin(theta);
  return {c * v[0] - s * v[1], s * v[0] + c * v[1]};
}

/// Cross product (x component) of two planar vectors: a_y b_z - a_z b_y.
inline double cross(const Vec2& a, const Vec2& b) { return a[0] * b[1] - a[1] * b[0]; }

/// omega (about +x) cross r, for a planar vector r.
inline Vec2 omega_cross(double omega, const Vec2& r) { return {-omega * r[1], omega * r[0]}; }

/// Pose of a body frame in the world: origin position (the body's centre of
/// mass) and rotation about +x.
struct Pose2 {
  Vec2 p{0.0, 0.0};
  double theta = 0.0;
  Vec2 to_world(const Vec2& local) const { return p + rotate(theta, local); }
  Vec2 to_local(const Vec2& world) const { return rotate(-theta, world - p); }
};

/// Pose and velocity of a rigid body: CoM position/velocity in world, angle and
/// angular velocity about +x.
struct BodyState {
  Pose2 pose;
  Vec2 v{0.0, 0.0};
  double omega = 0.0;
  /// World velocity of a point given in body coordinates.
  Vec2 point_velocity(const Vec2& local) const { return v + omega_cross(omega, rotate(pose.theta, local)); }
};

constexpr double kPi = 3.14159265358979323846;
constexpr double deg2rad(double d) { return d * kPi / 180.0; }
constexpr double rad2deg(double r) { return r * 180.0 / kPi; }

}  // namespace traction
