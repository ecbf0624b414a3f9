// Loops over the index boxes of structured blocks (cells, faces, nodes), last axis fastest: the
// storage order of BlockField and of the metrics arrays.
#pragma once

#include <array>

#include "hilde/core/types.hpp"

namespace hilde {

/// Calls f(i) for every index i of an n[0] x ... x n[D-1] box, last axis fastest.
template <int D, class F>
void for_each_index_in_box(const std::array<Index, D>& n, F&& f) {
  std::array<Index, D> i{};
  if constexpr (D == 1) {
    for (i[0] = 0; i[0] < n[0]; ++i[0]) f(i);
  } else if constexpr (D == 2) {
    for (i[0] = 0; i[0] < n[0]; ++i[0])
      for (i[1] = 0; i[1] < n[1]; ++i[1]) f(i);
  } else {
    for (i[0] = 0; i[0] < n[0]; ++i[0])
      for (i[1] = 0; i[1] < n[1]; ++i[1])
        for (i[2] = 0; i[2] < n[2]; ++i[2]) f(i);
  }
}

}  // namespace hilde
