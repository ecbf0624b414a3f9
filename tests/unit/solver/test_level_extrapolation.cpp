// solver::extrapolate_levels (solver/level_extrapolation.hpp) on plain fields: the start of a BDF2
// step's inner iterations is 2 Q^n - Q^{n-1} in every interior cell where that state is physical,
// Q^n where it is not (counted), ghosts untouched; fields that do not match are refused.
#include <catch2/catch.hpp>
#include <vector>

#include "hilde/field/block_field.hpp"
#include "hilde/gas/ideal_gas.hpp"
#include "hilde/solver/level_extrapolation.hpp"

using namespace hilde;

namespace {
using Gas = gas::IdealGas<2, 1>;  // one model scalar, as SA
using Field = field::BlockField<2>;

/// A smooth physical state per cell and level: density 1 + 0.1 level + 0.01 (i + 2 j), ...
void fill(Field& f, Real level) {
  const Gas gas;
  field::for_each_cell<2>(f.cells(), [&](const std::array<Index, 2>& i) {
    Gas::Primitive w;
    w.rho = 1 + 0.1 * level + 0.01 * Real(i[0] + 2 * i[1]);
    w.u << 0.5 + 0.02 * level, -0.1 * level;
    w.p = 0.7 + 0.05 * level;
    w.phi[0] = 3e-3 * (1 + level);
    Eigen::Map<Gas::Conserved>(f.cell(i)) = gas.to_conserved(w);
  });
}
}  // namespace

TEST_CASE("extrapolate_levels: 2 Q^n - Q^{n-1} where physical, Q^n elsewhere, ghosts untouched",
          "[solver][time]") {
  const Gas gas;
  std::vector<Field> u, qn, qnm1;
  for (const std::array<Index, 2> n : {std::array<Index, 2>{4, 3}, std::array<Index, 2>{2, 5}}) {
    u.emplace_back(n, 2, Gas::n_vars);
    qn.emplace_back(n, 2, Gas::n_vars);
    qnm1.emplace_back(n, 2, Gas::n_vars);
    fill(qn.back(), 1);
    fill(qnm1.back(), 0);
    u.back() = qn.back();
  }
  // a ghost value to see it is left alone
  u[0].cell({-1, 0})[0] = 42;
  // block 1, cell (1, 4): Q^{n-1} with a density so high that 2 Q^n - Q^{n-1} is negative
  qnm1[1].cell({1, 4})[0] = 5;
  const std::vector<Index> kept = solver::extrapolate_levels<2>(u, qn, qnm1, gas);
  REQUIRE(kept == std::vector<Index>{0, 1});
  CHECK(u[0].cell({-1, 0})[0] == 42);
  for (std::size_t l = 0; l < u.size(); ++l)
    field::for_each_cell<2>(u[l].cells(), [&](const std::array<Index, 2>& i) {
      for (int v = 0; v < Gas::n_vars; ++v) {
        CAPTURE(l, i[0], i[1], v);
        if (l == 1 && i[0] == 1 && i[1] == 4)
          CHECK(u[l].cell(i)[v] == qn[l].cell(i)[v]);
        else
          CHECK(u[l].cell(i)[v] == 2.0 * qn[l].cell(i)[v] - qnm1[l].cell(i)[v]);
      }
    });
  std::vector<Field> other{Field({4, 3}, 2, Gas::n_vars)};
  CHECK_THROWS_WITH(solver::extrapolate_levels<2>(other, qn, qnm1, gas), Catch::Contains("same blocks"));
  std::vector<Field> wrong{Field({4, 3}, 2, Gas::n_vars), Field({2, 4}, 2, Gas::n_vars)};
  CHECK_THROWS_WITH(solver::extrapolate_levels<2>(wrong, qn, qnm1, gas), Catch::Contains("block 1 differs"));
}
