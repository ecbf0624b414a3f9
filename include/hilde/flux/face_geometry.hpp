// Geometry of one face as the flux kernels see it: the area-weighted normal l (|l| = face area,
// pointing towards increasing index) and the grid-speed term l_t = xi_t / J = -(x_t . l).
#pragma once

#include <Eigen/Core>

#include "hilde/core/types.hpp"

namespace hilde::flux {

/// Face of a (possibly moving) grid. `normal` has the magnitude of the face area;
/// `lt` is the paper's l_t (eq. 11): for a face moving with velocity x_t, lt = -x_t . normal.
template <int D>
struct FaceGeometry {
  Eigen::Matrix<Real, D, 1> normal = Eigen::Matrix<Real, D, 1>::Unit(0);
  Real lt = 0;

  [[nodiscard]] Real area() const { return normal.norm(); }
  /// Face moving with grid velocity `xt`.
  static FaceGeometry moving(const Eigen::Matrix<Real, D, 1>& n, const Eigen::Matrix<Real, D, 1>& xt) {
    return {n, -xt.dot(n)};
  }
};

}  // namespace hilde::flux
