// Cyclic block-tridiagonal solver with 2x2 blocks: block Thomas algorithm on the non-cyclic part and
// a rank-4 Sherman-Morrison-Woodbury correction for the two corner blocks.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <stdexcept>
#include <vector>

#include "hilde/core/types.hpp"

namespace hilde::mesh::detail {

/// Solves lower_i x_{i-1} + diag_i x_i + upper_i x_{i+1} = rhs_i for i = 0 .. n-1, indices mod n (n >= 3).
inline std::vector<Eigen::Vector2d> solve_periodic_block_tridiagonal(const std::vector<Eigen::Matrix2d>& lower,
                                                                      const std::vector<Eigen::Matrix2d>& diag,
                                                                      const std::vector<Eigen::Matrix2d>& upper,
                                                                      const std::vector<Eigen::Vector2d>& rhs) {
  using Rhs = Eigen::Matrix<Real, 2, 5>;  // columns: rhs, e_0 (x) I, e_{n-1} (x) I
  const std::size_t n = rhs.size();
  if (n < 3 || lower.size() != n || diag.size() != n || upper.size() != n)
    throw std::invalid_argument("solve_periodic_block_tridiagonal: need n >= 3 blocks of each kind");
  std::vector<Eigen::Matrix2d> cp(n);
  std::vector<Rhs> dp(n);
  for (std::size_t i = 0; i < n; ++i) {
    Rhs b = Rhs::Zero();
    b.col(0) = rhs[i];
    if (i == 0) b.block<2, 2>(0, 1).setIdentity();
    if (i == n - 1) b.block<2, 2>(0, 3).setIdentity();
    if (i == 0) {
      const Eigen::Matrix2d inv = diag[0].inverse();
      cp[0] = inv * upper[0];
      dp[0] = inv * b;
    } else {
      const Eigen::Matrix2d inv = (diag[i] - lower[i] * cp[i - 1]).inverse();
      cp[i] = inv * upper[i];
      dp[i] = inv * (b - lower[i] * dp[i - 1]);
    }
  }
  std::vector<Rhs> x(n);
  x[n - 1] = dp[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) x[i] = dp[i] - cp[i] * x[i + 1];
  // Corner blocks: row 0 couples to x_{n-1} through lower_0, row n-1 to x_0 through upper_{n-1}.
  // M = T + U V^T with V^T x = (lower_0 x_{n-1}, upper_{n-1} x_0).
  Eigen::Matrix4d s = Eigen::Matrix4d::Identity();
  s.block<2, 4>(0, 0) += lower[0] * x[n - 1].block<2, 4>(0, 1);
  s.block<2, 4>(2, 0) += upper[n - 1] * x[0].block<2, 4>(0, 1);
  Eigen::Vector4d v;
  v.head<2>() = lower[0] * x[n - 1].col(0);
  v.tail<2>() = upper[n - 1] * x[0].col(0);
  const Eigen::Vector4d w = s.partialPivLu().solve(v);
  std::vector<Eigen::Vector2d> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = x[i].col(0) - x[i].block<2, 4>(0, 1) * w;
  return out;
}

}  // namespace hilde::mesh::detail
