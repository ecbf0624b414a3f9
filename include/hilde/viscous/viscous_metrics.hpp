// Metrics of the viscous operator, in computational space (xi_0 .. xi_{D-1}, unit spacing), from
// the cell-centre coordinates by the SAME stencils as the scheme (Central4: 4th order):
//   A = dx/dxi (A(i, m) = dx_i/dxi_m) at every face and cell centre, J = det A,
//   S_m = J grad xi_m = J A^{-T} e_m  (the face vector of the xi_m faces; |S_m| = face area for
//   unit computational spacing), grad phi = (1/J) sum_m S_m dphi/dxi_m = A^{-T} dphi/dxi,
// so that the operator (1/J_i) sum_k [Fhat_k]_{i-1/2}^{i+1/2} with F_k = F_v . S_k is the
// conservative form of div F_v. A face's A takes the scheme's normal derivative of x for the
// column along its normal and the face interpolation of the cell derivatives for the others.
// Why not the finite-volume face vectors and volumes of mesh/metrics.hpp: straight-edge faces and
// the shoelace/midpoint volume differ from the smooth mapping by O(h^2), which would make the
// operator 2nd order on any curved grid whatever the stencils; with these metrics Central4 is 4th
// order on a smooth mapping (tests/unit/viscous/test_viscous_order.cpp, docs/numerics.md).
// The discrete metric identity sum_k delta_k S_k = 0 holds only to truncation error (O(h^4) for
// Central4), so a constant stress field on a curved grid leaves an O(h^4) residual.
//
// Input: a BlockField<D> of the cell-centre coordinates (D components per cell) with at least
// ghost_layers<Sch> ghost layers, ghosts AND corner ghosts filled (a smooth extension of the grid
// beyond the block, e.g. by the halo exchange or by extrapolation at physical boundaries).
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <array>
#include <sstream>
#include <string>
#include <vector>

#include "hilde/core/assert.hpp"
#include "hilde/core/index_loops.hpp"
#include "hilde/core/types.hpp"
#include "hilde/mesh/metrics.hpp"
#include "hilde/field/block_field.hpp"
#include "hilde/viscous/concepts.hpp"
#include "hilde/viscous/detail/stencils.hpp"

namespace hilde::viscous {

/// Face metrics and cell Jacobians of one block for the viscous scheme Sch. Faces along d are
/// numbered like cells (face f[d] lies between cells f[d]-1 and f[d]); stored for
/// f[d] = -Sch::flux_radius .. n_d + Sch::flux_radius and interior transverse indices.
template <int D, ViscousScheme Sch>
class ViscousMetrics {
 public:
  using scheme_type = Sch;
  using Vector = Eigen::Matrix<Real, D, 1>;
  using Matrix = Eigen::Matrix<Real, D, D>;
  using CellIndex = std::array<Index, D>;
  /// Faces stored beyond the block boundary along their normal.
  static constexpr int face_margin = Sch::flux_radius;

  /// \param centres cell-centre coordinates, D components per cell, ghosts and corners filled
  /// \throws std::invalid_argument for a field of the wrong shape, mesh::FoldedGrid for J <= 0
  explicit ViscousMetrics(const field::BlockField<D>& centres, Sch = {}) : m_n(centres.cells()) {
    require(centres.n_vars() == D, "ViscousMetrics: the coordinate field must have " + std::to_string(D) +
                                       " components per cell, got " + std::to_string(centres.n_vars()));
    require(centres.ghosts() >= ghost_layers<Sch>,
            "ViscousMetrics: the scheme needs " + std::to_string(ghost_layers<Sch>) +
                " ghost layers of cell centres, the field has " + std::to_string(centres.ghosts()));
    std::array<Index, D> stride;
    for (int m = 0; m < D; ++m) stride[m] = centres.stride(m);
    for (int d = 0; d < D; ++d) {
      std::array<Index, D> shape = m_n;
      shape[d] += 1 + 2 * face_margin;
      m_face_shape[d] = shape;
      m_faces[d].resize(count(shape));
      for_each_index_in_box<D>(shape, [&](const CellIndex& s) {
        CellIndex f = s;
        f[d] -= face_margin;
        CellIndex first = f;
        first[d] -= Sch::face_radius;
        const Matrix a = detail::face_gradient<Sch, D, D>(centres.cell(first), stride, d);
        FaceMetric& fm = m_faces[d][flat(shape, s)];
        fm.jacobian = a.determinant();
        if (!(fm.jacobian > 0)) fold(f, fm.jacobian, "face along " + std::to_string(d));
        fm.gradient = a.inverse().transpose();
        fm.normal = fm.jacobian * fm.gradient.col(d);
      });
    }
    m_cell_jacobian.resize(count(m_n));
    for_each_index_in_box<D>(m_n, [&](const CellIndex& c) {
      const Matrix a = detail::cell_gradient<Sch, D, D>(centres.cell(c), stride);
      const Real j = a.determinant();
      if (!(j > 0)) fold(c, j, "cell");
      m_cell_jacobian[flat(m_n, c)] = j;
    });
  }

  [[nodiscard]] const std::array<Index, D>& cells() const { return m_n; }

  /// The metrics of the same centres after a rigid rotation x -> R x + t (a moving grid): with
  /// A' = R A, J' = J, A'^{-T} = R A^{-T} and S' = R S, applied to the metrics as built (not
  /// to the last rotation, so repeated calls do not accumulate round-off). R orthogonal.
  void rotate(const Matrix& r) {
    if (m_reference[0].empty())
      for (int d = 0; d < D; ++d) m_reference[d] = m_faces[d];
    for (int d = 0; d < D; ++d)
      for (std::size_t k = 0; k < m_faces[d].size(); ++k) {
        const FaceMetric& ref = m_reference[d][k];
        m_faces[d][k].gradient.noalias() = r * ref.gradient;
        m_faces[d][k].normal.noalias() = r * ref.normal;
      }
  }

  /// S_d = J grad xi_d at face f along d (f[d] in [-face_margin, n_d + face_margin]).
  [[nodiscard]] const Vector& face_normal(int d, const CellIndex& f) const { return face(d, f).normal; }
  /// A^{-T} at face f along d: grad phi = face_gradient_matrix * (dphi/dxi_0, ..., dphi/dxi_{D-1}).
  [[nodiscard]] const Matrix& face_gradient_matrix(int d, const CellIndex& f) const { return face(d, f).gradient; }
  /// J = det(dx/dxi) at face f along d.
  [[nodiscard]] Real face_jacobian(int d, const CellIndex& f) const { return face(d, f).jacobian; }
  /// J = det(dx/dxi) at the centre of interior cell c (the operator's volume).
  [[nodiscard]] Real jacobian(const CellIndex& c) const { return m_cell_jacobian[flat(m_n, c)]; }

 private:
  struct FaceMetric {
    Matrix gradient;
    Vector normal;
    Real jacobian;
  };

  [[nodiscard]] const FaceMetric& face(int d, CellIndex f) const {
    f[d] += face_margin;
    return m_faces[d][flat(m_face_shape[d], f)];
  }
  static std::size_t count(const std::array<Index, D>& n) {
    Index c = 1;
    for (int d = 0; d < D; ++d) c *= n[d];
    return static_cast<std::size_t>(c);
  }
  static std::size_t flat(const std::array<Index, D>& n, const CellIndex& i) {
    Index o = 0;
    for (int d = 0; d < D; ++d) o = o * n[d] + i[d];
    return static_cast<std::size_t>(o);
  }
  [[noreturn]] static void fold(const CellIndex& c, Real j, const std::string& what) {
    std::ostringstream os;
    os << "ViscousMetrics: " << what << " (";
    for (int d = 0; d < D; ++d) os << (d ? ", " : "") << c[d];
    os << ") has Jacobian det(dx/dxi) = " << j << " <= 0: the cell centres are folded or left-handed";
    throw mesh::FoldedGrid(os.str());
  }

  std::array<Index, D> m_n;
  std::array<std::array<Index, D>, D> m_face_shape{};
  std::array<std::vector<FaceMetric>, D> m_faces;
  std::array<std::vector<FaceMetric>, D> m_reference;  ///< as built (kept from the first rotate on)
  std::vector<Real> m_cell_jacobian;
};

}  // namespace hilde::viscous
