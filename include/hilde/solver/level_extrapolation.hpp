// The starting point of a physical step's inner iterations from the time levels before it: the
// linear extrapolation u = 2 Q^n - Q^{n-1} cell by cell (second order in dt), where Q^n alone (what
// dual time starts from otherwise) is first order. The inner iterations converge to the same state
// from either start; a start closer to it leaves fewer iterations to a criterion that measures
// the state or the loads (not one relative to the first residual, which a closer start makes
// stricter). A cell whose extrapolated state is not physical (density or pressure <= 0) starts
// from Q^n. Usable alone on plain fields.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"
#include "hilde/field/block_field.hpp"

namespace hilde::solver {

/// Sets the interior cells of u[l] to 2 qn[l] - qnm1[l] where `gas` finds that state physical, to
/// qn[l] elsewhere; ghosts are left as they are (they are refilled before use). The three states
/// must have one field per block with the same cells and gas.n_vars variables. Returns, per block,
/// the number of cells that kept Q^n. `for_blocks(f)` calls f(l) for every block index (serially
/// or on threads: blocks are independent).
template <int D, class Gas, class ForBlocks>
std::vector<Index> extrapolate_levels(std::vector<field::BlockField<D>>& u,
                                      const std::vector<field::BlockField<D>>& qn,
                                      const std::vector<field::BlockField<D>>& qnm1, const Gas& gas,
                                      ForBlocks&& for_blocks) {
  using Conserved = typename Gas::Conserved;
  require(u.size() == qn.size() && u.size() == qnm1.size(),
          "extrapolate_levels: u, Q^n and Q^{n-1} must have the same blocks");
  for (std::size_t l = 0; l < u.size(); ++l)
    require(u[l].cells() == qn[l].cells() && u[l].cells() == qnm1[l].cells() && u[l].n_vars() == Gas::n_vars &&
                qn[l].n_vars() == Gas::n_vars && qnm1[l].n_vars() == Gas::n_vars,
            "extrapolate_levels: block " + std::to_string(l) + " differs in cells or variables between the levels");
  std::vector<Index> kept(u.size(), 0);
  for_blocks([&](Index l) {
    auto& ub = u[std::size_t(l)];
    const auto& a = qn[std::size_t(l)];
    const auto& b = qnm1[std::size_t(l)];
    Index k = 0;
    field::for_each_cell<D>(ub.cells(), [&](const std::array<Index, D>& i) {
      const Conserved q1 = Eigen::Map<const Conserved>(a.cell(i));
      const Conserved q = 2.0 * q1 - Conserved(Eigen::Map<const Conserved>(b.cell(i)));
      const bool ok = gas.is_physical(gas.to_primitive(q));
      Eigen::Map<Conserved>(ub.cell(i)) = ok ? q : q1;
      if (!ok) ++k;
    });
    kept[std::size_t(l)] = k;
  });
  return kept;
}

/// The same for all blocks in turn.
template <int D, class Gas>
std::vector<Index> extrapolate_levels(std::vector<field::BlockField<D>>& u,
                                      const std::vector<field::BlockField<D>>& qn,
                                      const std::vector<field::BlockField<D>>& qnm1, const Gas& gas) {
  return extrapolate_levels<D>(u, qn, qnm1, gas, [&](auto&& f) {
    for (Index l = 0; l < Index(u.size()); ++l) f(l);
  });
}

}  // namespace hilde::solver
