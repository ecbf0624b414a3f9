// Ghost-cell boundary conditions of a Cartesian block: periodic, transmissive (zero-gradient)
// and reflective (slip wall: mirror, normal momentum negated).
#pragma once

#include <array>
#include <string_view>

#include "hilde/core/types.hpp"
#include "hilde/solver/block_field.hpp"

namespace hilde::solver {

enum class Boundary { periodic, transmissive, reflective };

[[nodiscard]] inline std::string_view to_string(Boundary b) {
  switch (b) {
    case Boundary::periodic: return "periodic";
    case Boundary::transmissive: return "transmissive";
    case Boundary::reflective: return "reflective";
  }
  return "?";
}

/// Boundary kinds at the low and high end of one axis.
struct BoundaryPair {
  Boundary low = Boundary::periodic;
  Boundary high = Boundary::periodic;
};

namespace detail {
/// Calls f(offset of allocated cell (0 along d, a_k over the full extent for k != d)).
template <int D, class F>
void for_each_line_start(const BlockField<D>& u, int d, F&& f) {
  std::array<Index, D> ext{};
  for (int k = 0; k < D; ++k) ext[k] = k == d ? 1 : u.extent(k);
  for_each_cell<D>(ext, [&](const std::array<Index, D>& a) { f(u.offset(a)); });
}
}  // namespace detail

/// Fills the ghost layers along every axis, axis 0 first; later axes fill their ghosts over the
/// full extent of earlier ones, so corner ghosts are defined too.
/// \param momentum_index(d) index of the momentum component along d in the state vector
template <int D, class MomentumIndex>
void fill_ghosts(BlockField<D>& u, const std::array<BoundaryPair, D>& bcs, MomentumIndex momentum_index) {
  const int g = u.ghosts();
  const int nv = u.n_vars();
  for (int d = 0; d < D; ++d) {
    const Index n = u.cells(d);
    const Index sd = u.stride(d);
    const int mom = momentum_index(d);
    detail::for_each_line_start<D>(u, d, [&](Index base) {
      Real* p = u.raw() + base;
      auto copy = [&](Index dst, Index src, bool flip) {
        for (int v = 0; v < nv; ++v) p[dst * sd + v] = p[src * sd + v];
        if (flip) p[dst * sd + mom] = -p[dst * sd + mom];
      };
      for (int m = 1; m <= g; ++m) {
        const Index lo = g - m, hi = g + n - 1 + m;
        switch (bcs[d].low) {
          case Boundary::periodic: copy(lo, g + n - m, false); break;
          case Boundary::transmissive: copy(lo, g, false); break;
          case Boundary::reflective: copy(lo, g + m - 1, true); break;
        }
        switch (bcs[d].high) {
          case Boundary::periodic: copy(hi, g + m - 1, false); break;
          case Boundary::transmissive: copy(hi, g + n - 1, false); break;
          case Boundary::reflective: copy(hi, g + n - m, true); break;
        }
      }
    });
  }
}

}  // namespace hilde::solver
