// Node coordinates of one structured (curvilinear) block in 2D or 3D: (n_0+1) x ... nodes for
// n_0 x ... cells, stored as xt::xtensor<Real, D+1> with the coordinate as the last axis.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <xtensor/xtensor.hpp>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"

namespace hilde::mesh {

/// One structured block of nodes. Cell i has the nodes i .. i+1 along every axis.
template <int D>
class StructuredGrid {
 public:
  static_assert(D == 2 || D == 3, "structured curvilinear grids are 2D or 3D");
  using Vector = Eigen::Matrix<Real, D, 1>;
  using NodeIndex = std::array<Index, D>;

  StructuredGrid() = default;
  /// Grid of n[d] cells along each axis, all nodes at the origin.
  explicit StructuredGrid(const std::array<Index, D>& n) : m_n(n) {
    std::array<std::size_t, D + 1> shape;
    for (int d = 0; d < D; ++d) {
      require(n[d] >= 1, "StructuredGrid: need at least one cell along axis " + std::to_string(d));
      shape[d] = static_cast<std::size_t>(n[d] + 1);
    }
    shape[D] = D;
    m_x = xt::xtensor<Real, D + 1>::from_shape(shape);
    m_x.fill(0.0);
  }

  [[nodiscard]] const std::array<Index, D>& cells() const { return m_n; }
  [[nodiscard]] Index cells(int d) const { return m_n[d]; }
  [[nodiscard]] Index nodes(int d) const { return m_n[d] + 1; }
  [[nodiscard]] Index total_cells() const {
    Index t = 1;
    for (int d = 0; d < D; ++d) t *= m_n[d];
    return t;
  }

  [[nodiscard]] Vector node(const NodeIndex& i) const {
    Vector x;
    for (int c = 0; c < D; ++c) x[c] = m_x.data()[offset(i) + c];
    return x;
  }
  void set_node(const NodeIndex& i, const Vector& x) {
    for (int c = 0; c < D; ++c) m_x.data()[offset(i) + c] = x[c];
  }
  [[nodiscard]] const xt::xtensor<Real, D + 1>& coordinates() const { return m_x; }
  [[nodiscard]] xt::xtensor<Real, D + 1>& coordinates() { return m_x; }

 private:
  [[nodiscard]] Index offset(const NodeIndex& i) const {
    Index o = 0;
    for (int d = 0; d < D; ++d) {
      o = o * (m_n[d] + 1) + i[d];
    }
    return o * D;
  }
  std::array<Index, D> m_n{};
  xt::xtensor<Real, D + 1> m_x;
};

}  // namespace hilde::mesh
