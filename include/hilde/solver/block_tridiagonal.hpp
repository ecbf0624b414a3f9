// Block-tridiagonal solve (block Thomas algorithm) with Eigen fixed-size blocks:
//   L_j x_{j-1} + D_j x_j + U_j x_{j+1} = b_j,  j = 0 .. n-1  (L_0 and U_{n-1} unused).
// Forward elimination with the inverse of each modified diagonal block (Gauss–Jordan with partial
// pivoting inside the block), then back substitution. No pivoting across blocks: the systems the implicit solver builds
// are block diagonally dominant (docs/numerics.md, "Implicit time stepping"). Usable alone.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "hilde/core/types.hpp"

namespace hilde::solver {

/// Thrown when a (modified) diagonal block of a block-tridiagonal system is singular.
class SingularBlock : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reusable workspace of the block Thomas algorithm for N x N blocks.
template <int N>
class BlockTridiagonal {
 public:
  using Block = Eigen::Matrix<Real, N, N>;
  using Vec = Eigen::Matrix<Real, N, 1>;

  /// Solves the system in place: on return `b` holds x. `lower[j]` couples row j to j-1 (j >= 1),
  /// `upper[j]` couples row j to j+1 (j <= n-2); `diag` is overwritten (its elimination).
  /// Throws SingularBlock naming the row when a pivot block is singular or not finite.
  void solve(std::span<const Block> lower, std::span<Block> diag, std::span<const Block> upper, std::span<Vec> b) {
    const std::size_t n = diag.size();
    if (lower.size() != n || upper.size() != n || b.size() != n)
      throw std::invalid_argument("BlockTridiagonal: lower, diag, upper and b must have the same length");
    if (n == 0) return;
    m_inv.resize(n);
    m_lw.resize(n);
    m_lw[0].setZero();  // row 0 has no lower neighbour: its multiplier is never used
    invert(0, diag[0]);
    for (std::size_t j = 1; j < n; ++j) {
      m_lw[j] = lower[j] * m_inv[j - 1];  // L_j D'_{j-1}^{-1}
      diag[j].noalias() -= m_lw[j] * upper[j - 1];
      b[j].noalias() -= m_lw[j] * b[j - 1];
      invert(j, diag[j]);
    }
    back_substitute<Real>(m_inv, upper, b);
  }

  /// Factorises the system without a right-hand side (the same operations on the blocks as
  /// solve()); then inverse_of_row(), multiplier_of_row() and substitute() as after solve().
  /// `diag` is overwritten. Throws SingularBlock naming the row.
  void factor(std::span<const Block> lower, std::span<Block> diag, std::span<const Block> upper) {
    const std::size_t n = diag.size();
    if (lower.size() != n || upper.size() != n)
      throw std::invalid_argument("BlockTridiagonal::factor: lower, diag and upper must have the same length");
    if (n == 0) return;
    m_inv.resize(n);
    m_lw.resize(n);
    m_lw[0].setZero();
    invert(0, diag[0]);
    for (std::size_t j = 1; j < n; ++j) {
      m_lw[j] = lower[j] * m_inv[j - 1];
      diag[j].noalias() -= m_lw[j] * upper[j - 1];
      invert(j, diag[j]);
    }
  }

  /// The factors of the last solve() or factor(), row j: the inverse of its eliminated diagonal block, and
  /// the multiplier L_j D'_{j-1}^{-1} (zero for j = 0). With them, substitute() solves the same matrix
  /// for another right-hand side.
  [[nodiscard]] const Block& inverse_of_row(std::size_t j) const { return m_inv[j]; }
  [[nodiscard]] const Block& multiplier_of_row(std::size_t j) const { return m_lw[j]; }

  /// Solves in place, with the factors (inverse, multiplier per row) of an earlier solve() of the
  /// same matrix: the same operations as solve() after its factorisation, so the same result bit
  /// for bit.
  static void substitute(std::span<const Block> inv, std::span<const Block> lw, std::span<const Block> upper,
                         std::span<Vec> b) {
    substitute_as<Real>(inv, lw, upper, b);
  }
  /// substitute() in scalar S (e.g. float factors of a single-precision left-hand side).
  template <class S>
  static void substitute_as(std::span<const Eigen::Matrix<S, N, N>> inv, std::span<const Eigen::Matrix<S, N, N>> lw,
                            std::span<const Eigen::Matrix<S, N, N>> upper, std::span<Eigen::Matrix<S, N, 1>> b) {
    const std::size_t n = b.size();
    if (inv.size() != n || lw.size() != n || upper.size() != n)
      throw std::invalid_argument("BlockTridiagonal::substitute: inv, lw, upper and b must have the same length");
    if (n == 0) return;
    for (std::size_t j = 1; j < n; ++j) b[j].noalias() -= lw[j] * b[j - 1];
    back_substitute<S>(inv, upper, b);
  }

  /// Inverse of a small block by Gauss–Jordan elimination with partial pivoting (fixed-size loops:
  /// for N <= 8 several times faster than a general LU solve with a matrix right-hand side).
  /// Returns false when a pivot is zero or not finite.
  static bool inverse(const Block& a, Block& inv) {
    Block m = a;
    inv.setIdentity();
    for (int k = 0; k < N; ++k) {
      int p = k;
      for (int r = k + 1; r < N; ++r)
        if (std::abs(m(r, k)) > std::abs(m(p, k))) p = r;
      const Real piv = m(p, k);
      if (!(std::isfinite(piv) && piv != 0)) return false;
      if (p != k) {
        m.row(p).swap(m.row(k));
        inv.row(p).swap(inv.row(k));
      }
      const Real s = 1.0 / piv;
      m.row(k) *= s;
      inv.row(k) *= s;
      for (int r = 0; r < N; ++r) {
        if (r == k) continue;
        const Real f = m(r, k);
        if (f == 0) continue;
        m.row(r) -= f * m.row(k);
        inv.row(r) -= f * inv.row(k);
      }
    }
    return inv.allFinite();
  }

 private:
  template <class S>
  static void back_substitute(std::span<const Eigen::Matrix<S, N, N>> inv, std::span<const Eigen::Matrix<S, N, N>> upper,
                              std::span<Eigen::Matrix<S, N, 1>> b) {
    const std::size_t n = b.size();
    b[n - 1] = inv[n - 1] * b[n - 1];
    for (std::size_t j = n - 1; j-- > 0;) {
      const Eigen::Matrix<S, N, 1> r = b[j] - upper[j] * b[j + 1];
      b[j].noalias() = inv[j] * r;
    }
  }
  void invert(std::size_t j, const Block& d) {
    if (!inverse(d, m_inv[j]))
      throw SingularBlock("BlockTridiagonal: diagonal block of row " + std::to_string(j) +
                          " is singular or not finite");
  }
  std::vector<Block> m_inv, m_lw;
};

}  // namespace hilde::solver
