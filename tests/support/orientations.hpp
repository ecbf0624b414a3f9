// Index orientations for the oriented-interface tests: every one of D axes, and the four rotations
// of a 2D block.
#pragma once

#include <algorithm>
#include <array>
#include <numeric>
#include <vector>

#include "hilde/mesh/orientation.hpp"

namespace hilde::testing {

/// All 2^D D! orientations of D axes: the permutations in lexicographic order, each with its 2^D
/// reversals (bit t of the count reverses axis t).
template <int D>
std::vector<mesh::Orientation> all_orientations() {
  std::vector<mesh::Orientation> out;
  std::array<int, D> perm{};
  std::iota(perm.begin(), perm.end(), 0);
  do {
    for (int flips = 0; flips < (1 << D); ++flips) {
      mesh::Orientation o;
      for (int t = 0; t < D; ++t) {
        o.axis[std::size_t(t)] = perm[std::size_t(t)];
        o.reversed[std::size_t(t)] = ((flips >> t) & 1) != 0;
      }
      out.push_back(o);
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return out;
}

/// A 2D block turned by q quarter turns (q = 0..3: 0, 90, 180, 270 deg; right-handed stays
/// right-handed): q odd swaps the axes; the new i runs reversed for q = 2, 3, the new j for q = 1, 2.
inline mesh::Orientation quarter_turn(int q) {
  mesh::Orientation o;
  if (q % 2) o.axis = {1, 0, 2};
  o.reversed = {q == 2 || q == 3, q == 1 || q == 2, false};
  return o;
}

}  // namespace hilde::testing
