// Uniform Cartesian grid of a box in 1, 2 or 3 dimensions, and its finite-volume geometry
// (face area vectors and cell volumes) in the form the residual loops use for every grid kind.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <string>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"
#include "hilde/flux/face_geometry.hpp"

namespace hilde::mesh {

/// Box [lower, upper] split into n[d] equal cells along each axis d.
template <int D>
class CartesianGrid {
 public:
  using Vector = Eigen::Matrix<Real, D, 1>;

  CartesianGrid(const Vector& lower, const Vector& upper, const std::array<Index, D>& n)
      : m_lower(lower), m_upper(upper), m_n(n) {
    for (int d = 0; d < D; ++d) {
      require(n[d] >= 1, "CartesianGrid: need at least one cell along axis " + std::to_string(d));
      require(std::isfinite(lower[d]) && std::isfinite(upper[d]) && upper[d] > lower[d],
              "CartesianGrid: upper bound must exceed lower bound along axis " + std::to_string(d));
    }
  }

  [[nodiscard]] const std::array<Index, D>& cells() const { return m_n; }
  [[nodiscard]] Index cells(int d) const { return m_n[d]; }
  [[nodiscard]] Real spacing(int d) const { return (m_upper[d] - m_lower[d]) / static_cast<Real>(m_n[d]); }
  [[nodiscard]] const Vector& lower() const { return m_lower; }
  [[nodiscard]] const Vector& upper() const { return m_upper; }
  [[nodiscard]] Index total_cells() const {
    Index t = 1;
    for (int d = 0; d < D; ++d) t *= m_n[d];
    return t;
  }
  /// Centre of interior cell `i` (0-based interior indices).
  [[nodiscard]] Vector center(const std::array<Index, D>& i) const {
    Vector x;
    for (int d = 0; d < D; ++d) x[d] = m_lower[d] + (static_cast<Real>(i[d]) + 0.5) * spacing(d);
    return x;
  }
  [[nodiscard]] Real cell_volume() const {
    Real v = 1;
    for (int d = 0; d < D; ++d) v *= spacing(d);
    return v;
  }

 private:
  Vector m_lower, m_upper;
  std::array<Index, D> m_n;
};

/// Finite-volume geometry of a Cartesian grid: the face at the low side of cell i along d has the
/// area vector e_d * prod_{k != d} h_k; all cells have the same volume.
template <int D>
class CartesianGeometry {
 public:
  explicit CartesianGeometry(const CartesianGrid<D>& g) : m_volume(g.cell_volume()) {
    for (int d = 0; d < D; ++d) {
      m_faces[d].normal = Eigen::Matrix<Real, D, 1>::Zero();
      m_faces[d].normal[d] = m_volume / g.spacing(d);
      m_faces[d].lt = 0;
    }
  }
  /// Face at the low side of interior cell `i` along axis `d` (faces run 0..n_d).
  [[nodiscard]] const flux::FaceGeometry<D>& face(int d, const std::array<Index, D>& /*i*/) const { return m_faces[d]; }
  [[nodiscard]] Real volume(const std::array<Index, D>& /*i*/) const { return m_volume; }
  /// True when face() and volume() do not depend on the index (lets loops hoist them).
  static constexpr bool uniform = true;

 private:
  std::array<flux::FaceGeometry<D>, D> m_faces;
  Real m_volume;
};

}  // namespace hilde::mesh
