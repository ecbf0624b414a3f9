// The one templated piece of the shock-tube example: build a 1D CartesianSolver for a
// reconstruction/flux pair, run it to the end time, return the primitive profile. Included only
// by the solver_<scheme>.cpp TUs, one configuration each (docs/contributing.md, "One configuration per TU").
#pragma once

#include <array>
#include <string>

#include "hilde/core/assert.hpp"
#include "hilde/gas/ideal_gas.hpp"
#include "hilde/io/state_csv.hpp"
#include "hilde/solver/errors.hpp"
#include "hilde/mesh/cartesian_grid.hpp"
#include "hilde/solver/boundary.hpp"
#include "hilde/solver/cartesian_solver.hpp"
#include "hilde/time/ssp_rk3.hpp"
#include "shock_tube/lib/configurations.hpp"

namespace hilde::examples::shock_tube::detail {

template <class Recon, class Flux>
Run simulate_with(const Problem& problem, long n_cells, double cfl, Recon recon = Recon{}, Flux flux = Flux{}) {
  using Solver = solver::CartesianSolver<1, Recon, Flux, time::SspRk3>;
  using Gas = typename Solver::gas_type;
  require(problem.initial != nullptr, "shock_tube: the problem has no initial condition");
  require(n_cells >= 1, "shock_tube: need at least one cell, got " + std::to_string(n_cells));
  const mesh::CartesianGrid<1> grid(Eigen::Matrix<Real, 1, 1>(problem.x_min), Eigen::Matrix<Real, 1, 1>(problem.x_max),
                                    {static_cast<Index>(n_cells)});
  const std::array<solver::BoundaryPair, 1> bcs{
      solver::BoundaryPair{solver::Boundary::transmissive, solver::Boundary::transmissive}};
  const Gas gas(problem.gamma);
  Solver s(grid, bcs, gas, recon, flux, solver::CartesianOptions{cfl});
  const auto init = problem.initial;
  s.set_cell_averages(
      [&](const Eigen::Matrix<Real, 1, 1>& x) {
        const RiemannState w = init(x[0]);
        typename Gas::Primitive q;
        q.rho = w.rho;
        q.u[0] = w.u;
        q.p = w.p;
        return gas.to_conserved(q);
      },
      4);
  Run run;
  try {
    run.steps = static_cast<long>(s.advance_to(problem.t_end));
  } catch (const solver::NonPhysicalState& e) {
    // keep the last good state (the solver has restored it) and say where it went
    const std::string path = "shock_tube_last_good_state.csv";
    io::write_state_csv<1>(path, grid, s.fields(), gas, s.time());
    throw solver::NonPhysicalState(std::string(e.what()) + "; last good state written to " + path, e.cell(), e.time(),
                                   e.last_good_time(), e.density(), e.pressure());
  }
  run.t_end = s.time();
  const auto n = static_cast<std::size_t>(n_cells);
  auto& pr = run.profile;
  pr.x.resize(n);
  pr.rho.resize(n);
  pr.u.resize(n);
  pr.p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::array<Index, 1> c{static_cast<Index>(i)};
    const auto w = s.primitive(c);
    pr.x[i] = grid.center(c)[0];
    pr.rho[i] = w.rho;
    pr.u[i] = w.u[0];
    pr.p[i] = w.p;
  }
  return run;
}

}  // namespace hilde::examples::shock_tube::detail
