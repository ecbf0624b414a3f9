// Bad input and failure handling of the Cartesian solver: invalid parameters are rejected at
// construction; a non-physical state stops the run naming the cell and time, keeping the last
// good state.
#include <catch2/catch.hpp>

#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/flux/roe.hpp"
#include "hilde/reconstruction/first_order.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/cartesian_solver.hpp"

using namespace hilde;
using Solver1 = solver::CartesianSolver<1, reconstruction::Weno5, flux::LowDiffusionECusp>;
using G1 = gas::IdealGas<1>;

namespace {
mesh::CartesianGrid<1> unit_grid(Index n) {
  return mesh::CartesianGrid<1>(Eigen::Matrix<Real, 1, 1>(0.0), Eigen::Matrix<Real, 1, 1>(1.0), {n});
}
const std::array<solver::BoundaryPair, 1> transmissive{
    solver::BoundaryPair{solver::Boundary::transmissive, solver::Boundary::transmissive}};
}  // namespace

TEST_CASE("invalid solver parameters are rejected where they are constructed", "[solver][input]") {
  CHECK_THROWS_AS(reconstruction::Weno5(0.0), std::invalid_argument);
  CHECK_THROWS_AS(reconstruction::Weno5(-1e-3), std::invalid_argument);
  CHECK_THROWS_WITH(reconstruction::Weno5(0.0), Catch::Contains("epsilon"));
  CHECK_THROWS_AS(reconstruction::Weno5(1e-2, 0), std::invalid_argument);
  CHECK_THROWS_WITH(Solver1(unit_grid(10), transmissive, G1{}, {}, {}, solver::CartesianOptions{0.0}),
                    Catch::Contains("CFL"));
  CHECK_THROWS_AS(Solver1(unit_grid(10), transmissive, G1{}, {}, {}, solver::CartesianOptions{-0.5}),
                  std::invalid_argument);
  CHECK_THROWS_AS(unit_grid(0), std::invalid_argument);
  CHECK_THROWS_AS(mesh::CartesianGrid<1>(Eigen::Matrix<Real, 1, 1>(1.0), Eigen::Matrix<Real, 1, 1>(0.0), {4}),
                  std::invalid_argument);
  // periodic on one end only makes no sense
  const std::array<solver::BoundaryPair, 1> half{
      solver::BoundaryPair{solver::Boundary::periodic, solver::Boundary::transmissive}};
  CHECK_THROWS_AS(Solver1(unit_grid(10), half, G1{}), std::invalid_argument);
}

TEST_CASE("a non-physical initial state names the cell", "[solver][input]") {
  Solver1 s(unit_grid(20), transmissive, G1{});
  const G1 gas;
  auto init = [&](const Eigen::Matrix<Real, 1, 1>& x) {
    G1::Primitive w;
    w.rho = 1.0;
    w.p = (x[0] > 0.6 && x[0] < 0.65) ? -1.0 : 1.0;  // cell 12 has negative pressure
    return gas.to_conserved(w);
  };
  try {
    s.set_cell_averages(init, 1);
    FAIL("expected NonPhysicalState");
  } catch (const solver::NonPhysicalState& e) {
    CHECK(e.cell() == std::vector<Index>{12});
    CHECK(e.pressure() < 0);
    CHECK_THAT(std::string(e.what()), Catch::Contains("cell (12)") && Catch::Contains("pressure"));
  }
}

TEST_CASE("a run that goes non-physical stops with cell and time and keeps the last good state",
          "[solver][input]") {
  // A strong double rarefaction (Toro's test 2 made far more severe) run far beyond any stable
  // CFL produces negative pressure or NaN within a few steps.
  using Solver = solver::CartesianSolver<1, reconstruction::FirstOrder, flux::Roe>;
  Solver s(unit_grid(50), transmissive, G1{}, {}, {}, solver::CartesianOptions{5.0});
  const G1 gas;
  s.set_cell_averages(
      [&](const Eigen::Matrix<Real, 1, 1>& x) {
        G1::Primitive w;
        w.rho = 1.0;
        w.p = 0.4;
        w.u << (x[0] < 0.5 ? -6.0 : 6.0);
        return gas.to_conserved(w);
      },
      1);
  bool thrown = false;
  Real t_before = 0;
  for (int n = 0; n < 50 && !thrown; ++n) {
    const auto before = s.fields().data();
    t_before = s.time();
    try {
      s.step(s.stable_dt());
    } catch (const solver::NonPhysicalState& e) {
      thrown = true;
      CHECK(e.last_good_time() == t_before);
      CHECK(e.time() > t_before);
      CHECK(s.time() == t_before);                               // time not advanced
      const bool restored = s.fields().data() == before;  // state restored exactly
      CHECK(restored);
      CHECK_THAT(std::string(e.what()), Catch::Contains("non-physical state in cell") && Catch::Contains("t = "));
      REQUIRE(e.cell().size() == 1);
      CHECK(e.cell()[0] >= 0);
      CHECK(e.cell()[0] < 50);
    }
  }
  CHECK(thrown);
}
