// Ghost-cell filling: periodic wrap, zero-gradient and mirror with flipped normal momentum.
#include <catch2/catch.hpp>

#include "hilde/solver/block_field.hpp"
#include "hilde/solver/boundary.hpp"

using namespace hilde;
using namespace hilde::solver;

TEST_CASE("ghost layers in 2D: periodic, transmissive, reflective", "[solver][boundary]") {
  BlockField<2> u({4, 3}, 3, 4);
  for_each_cell<2>(u.cells(), [&](const std::array<Index, 2>& i) {
    Real* p = u.cell(i);
    for (int v = 0; v < 4; ++v) p[v] = 100.0 * static_cast<Real>(i[0]) + 10.0 * static_cast<Real>(i[1]) + v;
  });
  const std::array<BoundaryPair, 2> bcs{BoundaryPair{Boundary::periodic, Boundary::periodic},
                                        BoundaryPair{Boundary::transmissive, Boundary::reflective}};
  fill_ghosts<2>(u, bcs, [](int d) { return 1 + d; });
  auto at = [&](Index i, Index j, int v) { return u.raw()[u.offset({i + 3, j + 3}) + v]; };
  // periodic along axis 0
  CHECK(at(-1, 1, 0) == at(3, 1, 0));
  CHECK(at(-3, 2, 3) == at(1, 2, 3));
  CHECK(at(4, 0, 2) == at(0, 0, 2));
  CHECK(at(6, 1, 1) == at(2, 1, 1));
  // transmissive low end of axis 1
  for (Index m = 1; m <= 3; ++m) CHECK(at(2, -m, 0) == at(2, 0, 0));
  // reflective high end of axis 1: mirrored, momentum along axis 1 (index 2) negated
  for (Index m = 1; m <= 3; ++m) {
    CHECK(at(1, 2 + m, 0) == at(1, 3 - m, 0));
    CHECK(at(1, 2 + m, 1) == at(1, 3 - m, 1));
    CHECK(at(1, 2 + m, 2) == -at(1, 3 - m, 2));
    CHECK(at(1, 2 + m, 3) == at(1, 3 - m, 3));
  }
  // corners are filled consistently (axis-1 ghosts of axis-0 ghosts)
  CHECK(at(-1, -1, 0) == at(3, 0, 0));
}
