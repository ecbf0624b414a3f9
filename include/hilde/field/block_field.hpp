// Cell-centred field of one block with ghost layers: xtensor storage of shape
// (n_0 + 2g, ..., n_{D-1} + 2g, n_vars), row-major, so one cell's state is contiguous. The data
// room below the operators (viscous/, io/, solver/ all use it); solver::BlockField names it too.
#pragma once

#include <array>
#include <utility>
#include <xtensor/xtensor.hpp>

#include "hilde/core/index_loops.hpp"
#include "hilde/core/types.hpp"

namespace hilde::field {

/// Field with `ghosts` layers on every side. Interior cell i (0-based) is stored at i + ghosts.
template <int D>
class BlockField {
 public:
  using storage_type = xt::xtensor<Real, D + 1>;

  BlockField() = default;
  BlockField(const std::array<Index, D>& n, int ghosts, int n_vars) : m_n(n), m_ghosts(ghosts), m_vars(n_vars) {
    std::array<std::size_t, D + 1> shape;
    for (int d = 0; d < D; ++d) shape[d] = static_cast<std::size_t>(n[d] + 2 * ghosts);
    shape[D] = static_cast<std::size_t>(n_vars);
    m_data = storage_type::from_shape(shape);
    m_data.fill(0.0);
    m_stride[D - 1] = n_vars;
    for (int d = D - 2; d >= 0; --d) m_stride[d] = m_stride[d + 1] * extent(d + 1);
  }

  [[nodiscard]] const std::array<Index, D>& cells() const { return m_n; }
  [[nodiscard]] Index cells(int d) const { return m_n[d]; }
  [[nodiscard]] int ghosts() const { return m_ghosts; }
  [[nodiscard]] int n_vars() const { return m_vars; }
  /// Allocated cells along d, ghosts included.
  [[nodiscard]] Index extent(int d) const { return m_n[d] + 2 * m_ghosts; }
  /// Distance in Reals between neighbouring cells along d.
  [[nodiscard]] Index stride(int d) const { return m_stride[d]; }

  /// Offset (in Reals) of the state of the cell with *allocated* index a (ghosts at 0..g-1).
  [[nodiscard]] Index offset(const std::array<Index, D>& a) const {
    Index o = 0;
    for (int d = 0; d < D; ++d) o += a[d] * m_stride[d];
    return o;
  }
  /// Pointer to the state of interior cell i.
  [[nodiscard]] Real* cell(const std::array<Index, D>& i) { return m_data.data() + offset(shifted(i)); }
  [[nodiscard]] const Real* cell(const std::array<Index, D>& i) const { return m_data.data() + offset(shifted(i)); }

  [[nodiscard]] storage_type& data() { return m_data; }
  [[nodiscard]] const storage_type& data() const { return m_data; }
  [[nodiscard]] Real* raw() { return m_data.data(); }
  [[nodiscard]] const Real* raw() const { return m_data.data(); }
  [[nodiscard]] std::size_t size() const { return m_data.size(); }

  [[nodiscard]] std::array<Index, D> shifted(std::array<Index, D> i) const {
    for (int d = 0; d < D; ++d) i[d] += m_ghosts;
    return i;
  }

 private:
  std::array<Index, D> m_n{};
  int m_ghosts = 0;
  int m_vars = 0;
  std::array<Index, D> m_stride{};
  storage_type m_data;
};

/// Calls f(i) for every interior cell index i of an n[0] x ... x n[D-1] box, last axis fastest.
template <int D, class F>
void for_each_cell(const std::array<Index, D>& n, F&& f) {
  for_each_index_in_box<D>(n, std::forward<F>(f));
}

}  // namespace hilde::field
