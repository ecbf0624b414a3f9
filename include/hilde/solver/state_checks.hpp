// Checks of a multi-block state that every rank answers alike: the RMS of the density residual
// (per-block sums in cell order, added in global block order, so the same number for any
// partition and thread count) and the first non-physical cell in global block order (thrown as
// solver::NonPhysicalState with the same message on every rank). Operators over a BlockSet.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"
#include "hilde/solver/block_set.hpp"
#include "hilde/solver/errors.hpp"

namespace hilde::solver {

/// RMS of component 0 of k over all cells of all ranks. Collective.
template <int D, class C>
Real density_rms(const BlockSet<D, C>& bs, const std::vector<field::BlockField<D>>& k) {
  std::vector<Real> sums(k.size(), 0.0);
  bs.for_each_local_block([&](Index l) {
    Real s = 0;
    const auto& kb = k[std::size_t(l)];
    field::for_each_cell<D>(kb.cells(), [&](const std::array<Index, D>& i) {
      const Real r = kb.cell(i)[0];
      s += r * r;
    });
    sums[std::size_t(l)] = s;
  });
  return std::sqrt(bs.sum_by_block(sums) / static_cast<Real>(bs.total_cells()));
}

/// Throws NonPhysicalState for the first cell of u with non-positive (or non-finite) density or
/// pressure, in global block order (cell order within the block), on every rank with the same
/// message; `iteration` is the count of pseudo iterations done before this one. Collective.
template <int D, class C, class Gas>
void check_physical(const BlockSet<D, C>& bs, const std::vector<field::BlockField<D>>& u, const Gas& gas,
                    Index iteration) {
  using Conserved = typename Gas::Conserved;
  using Vector = Eigen::Matrix<Real, D, 1>;
  using CellIndex = std::array<Index, D>;
  constexpr int fields = 2 * D + 3;  // flag, cell index, rho, p, centroid
  std::vector<Real> mine(u.size() * fields, 0.0);
  bs.for_each_local_block([&](Index l) {
    const auto& ub = u[std::size_t(l)];
    Real* row = mine.data() + l * fields;
    field::for_each_cell<D>(ub.cells(), [&](const CellIndex& i) {
      if (row[0] != 0) return;
      const auto w = gas.to_primitive(Conserved(Eigen::Map<const Conserved>(ub.cell(i))));
      if (gas.is_physical(w)) return;
      row[0] = 1;
      const Vector x = bs.geometry(l).centroid(i);
      for (int d = 0; d < D; ++d) {
        row[1 + d] = Real(i[d]);
        row[D + 3 + d] = x[d];
      }
      row[D + 1] = w.rho;
      row[D + 2] = w.p;
    });
  });
  const std::vector<Real> all = bs.gather_by_block(mine, std::vector<int>(std::size_t(bs.blocks()), fields));
  for (int b = 0; b < bs.blocks(); ++b) {
    const Real* row = all.data() + std::size_t(b) * fields;
    if (row[0] == 0) continue;
    CellIndex where{};
    for (int d = 0; d < D; ++d) where[d] = static_cast<Index>(row[1 + d]);
    const Real rho = row[D + 1], p = row[D + 2];
    std::ostringstream os;
    os.precision(10);
    os << "non-physical state in block " << b << ", cell (";
    for (int d = 0; d < D; ++d) os << (d ? ", " : "") << where[d];
    os << ") at x = (";
    for (int d = 0; d < D; ++d) os << (d ? ", " : "") << row[D + 3 + d];
    os << "), pseudo iteration " << iteration + 1 << ": density = " << rho << ", pressure = " << p
       << "; the state of the previous iteration is kept";
    std::vector<Index> idx{b};
    idx.insert(idx.end(), where.begin(), where.end());
    throw NonPhysicalState(os.str(), idx, static_cast<Real>(iteration + 1), static_cast<Real>(iteration), rho, p);
  }
}

/// Whether two multi-block states have the same blocks, each with the same cells and size.
template <int D>
[[nodiscard]] bool same_layout(const std::vector<field::BlockField<D>>& x, const std::vector<field::BlockField<D>>& y) {
  if (x.size() != y.size()) return false;
  for (std::size_t l = 0; l < x.size(); ++l)
    if (x[l].size() != y[l].size() || x[l].cells() != y[l].cells()) return false;
  return true;
}

/// Throws std::invalid_argument unless `source` is empty or one field per local block of `u`,
/// with its cells and n_vars variables per cell (MultiBlockSolver::set_source).
template <int D>
void check_source_layout(const std::vector<field::BlockField<D>>& source, const std::vector<field::BlockField<D>>& u,
                         int n_vars) {
  if (source.empty()) return;
  require(source.size() == u.size(), "MultiBlockSolver::set_source: " + std::to_string(source.size()) +
                                         " fields for " + std::to_string(u.size()) + " local blocks");
  for (std::size_t l = 0; l < source.size(); ++l)
    require(source[l].cells() == u[l].cells() && source[l].n_vars() == n_vars,
            "MultiBlockSolver::set_source: the field of local block " + std::to_string(l) +
                " does not match its cells or has not n_vars variables per cell");
}

}  // namespace hilde::solver
