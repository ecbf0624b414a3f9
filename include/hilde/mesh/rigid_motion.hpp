// Rigid motion of a whole grid (paper section 5: the grid moves with the airfoil): a point of the
// reference grid x_ref goes to
//   x = pivot + displacement + R (x_ref - pivot),
// and the grid velocity at a current position x is that of a rigid body,
//   x_t = velocity + W (x - pivot - displacement),   W = dR/dt R^T (skew: the angular velocity).
// Rigid motion keeps every cell volume, and a linear velocity field with a skew gradient has zero
// divergence, so with the face grid speed l_t = -x_t(face centre) . l (exact for a linear field
// on a straight edge or a planar face) the face speeds of every closed cell sum to zero to
// round-off: the geometric conservation law holds exactly (tests/unit/mesh/test_rigid_motion.cpp).
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "hilde/core/types.hpp"

namespace hilde::mesh {

/// A rigid-body position and velocity of a grid relative to its reference position.
template <int D>
struct RigidMotion {
  static constexpr int dim = D;
  using Vector = Eigen::Matrix<Real, D, 1>;
  using Matrix = Eigen::Matrix<Real, D, D>;

  Matrix rotation = Matrix::Identity();  ///< R (orthogonal, det 1)
  Vector pivot = Vector::Zero();         ///< rotation centre in the reference grid
  Vector displacement = Vector::Zero();  ///< of the pivot
  Vector velocity = Vector::Zero();      ///< of the pivot
  Matrix spin = Matrix::Zero();          ///< W = dR/dt R^T, skew

  /// Current position of a reference-grid point.
  [[nodiscard]] Vector position(const Vector& x_ref) const { return pivot + displacement + rotation * (x_ref - pivot); }
  /// A reference-grid direction (or area vector) in the current position.
  [[nodiscard]] Vector direction(const Vector& v_ref) const { return rotation * v_ref; }
  /// Grid velocity at the current position x.
  [[nodiscard]] Vector velocity_at(const Vector& x) const { return velocity + spin * (x - pivot - displacement); }
  /// Current position of the pivot.
  [[nodiscard]] Vector pivot_position() const { return pivot + displacement; }
  /// True for the reference position at rest.
  [[nodiscard]] bool is_identity() const {
    return rotation == Matrix::Identity() && displacement.isZero(0) && velocity.isZero(0) && spin.isZero(0);
  }
};

/// 2D pitch and plunge of an airfoil (chord along +x, the nose at the smaller x): pitch `alpha`
/// nose-up (a clockwise rotation) about `pivot` (the elastic axis), plunge `h` positive up (+y),
/// with their rates. Angles in radians.
inline RigidMotion<2> pitch_plunge(Real alpha, Real h, Real alpha_dot, Real h_dot,
                                   const Eigen::Matrix<Real, 2, 1>& pivot) {
  RigidMotion<2> m;
  const Real c = std::cos(alpha), s = std::sin(alpha);
  m.rotation << c, s, -s, c;
  m.pivot = pivot;
  m.displacement = Eigen::Matrix<Real, 2, 1>(0, h);
  m.velocity = Eigen::Matrix<Real, 2, 1>(0, h_dot);
  m.spin << 0, alpha_dot, -alpha_dot, 0;  // d/dt of the clockwise rotation, times R^T
  return m;
}

/// The same motion of a 3D grid whose span runs along z (an extruded wing section): pitch about
/// the axis through `pivot` parallel to z, plunge along +y; z does not move.
inline RigidMotion<3> pitch_plunge(Real alpha, Real h, Real alpha_dot, Real h_dot, const Eigen::Matrix<Real, 3, 1>& pivot) {
  const auto m2 = pitch_plunge(alpha, h, alpha_dot, h_dot, Eigen::Matrix<Real, 2, 1>(pivot[0], pivot[1]));
  RigidMotion<3> m;
  m.rotation.topLeftCorner<2, 2>() = m2.rotation;
  m.pivot = pivot;
  m.displacement = Eigen::Matrix<Real, 3, 1>(0, h, 0);
  m.velocity = Eigen::Matrix<Real, 3, 1>(0, h_dot, 0);
  m.spin.topLeftCorner<2, 2>() = m2.spin;
  return m;
}

}  // namespace hilde::mesh
