// Invalid physical and numerical parameters are rejected where they are given, with
// std::invalid_argument and a message naming the parameter (never silently clamped).
#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>

#include "hilde/flux/rusanov.hpp"
#include "hilde/gas/ideal_gas.hpp"
#include "hilde/mesh/cartesian_grid.hpp"
#include "hilde/reconstruction/first_order.hpp"
#include "hilde/solver/cartesian_solver.hpp"

using namespace hilde;

TEST_CASE("IdealGas rejects gamma <= 1 and non-finite gamma", "[gas][parameters]") {
  CHECK_THROWS_AS(gas::IdealGas<2>(1.0), std::invalid_argument);
  CHECK_THROWS_AS(gas::IdealGas<2>(0.5), std::invalid_argument);
  CHECK_THROWS_AS(gas::IdealGas<2>(-1.4), std::invalid_argument);
  CHECK_THROWS_AS(gas::IdealGas<2>(std::nan("")), std::invalid_argument);
  CHECK_THROWS_AS(gas::IdealGas<2>(HUGE_VAL), std::invalid_argument);
  CHECK_THROWS_WITH(gas::IdealGas<1>(1.0), Catch::Contains("gamma"));
  CHECK_NOTHROW(gas::IdealGas<3, 1>(1.0000001));
  CHECK(gas::IdealGas<2>().gamma() == 1.4);
}

TEST_CASE("CartesianOptions and CartesianSolver reject CFL <= 0", "[solver][parameters]") {
  using Solver = solver::CartesianSolver<1, reconstruction::FirstOrder, flux::Rusanov>;
  const mesh::CartesianGrid<1> grid(Eigen::Matrix<Real, 1, 1>(0.0), Eigen::Matrix<Real, 1, 1>(1.0), {8});
  const std::array<solver::BoundaryPair, 1> periodic{};
  for (Real cfl : {0.0, -0.5, std::nan(""), HUGE_VAL}) {
    CHECK_THROWS_AS(solver::CartesianOptions{cfl}.validate(), std::invalid_argument);
    CHECK_THROWS_AS(Solver(grid, periodic, gas::IdealGas<1>(), {}, {}, solver::CartesianOptions{cfl}),
                    std::invalid_argument);
  }
  CHECK_THROWS_WITH(solver::CartesianOptions{0.0}.validate(), Catch::Contains("CFL"));
  CHECK_NOTHROW(Solver(grid, periodic, gas::IdealGas<1>(), {}, {}, solver::CartesianOptions{0.9}));
  // periodic on one end only is an error too
  const std::array<solver::BoundaryPair, 1> half{{{solver::Boundary::periodic, solver::Boundary::transmissive}}};
  CHECK_THROWS_AS(Solver(grid, half, gas::IdealGas<1>()), std::invalid_argument);
}
