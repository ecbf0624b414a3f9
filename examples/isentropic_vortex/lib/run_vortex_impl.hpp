// Internal to the isentropic_vortex example: the run loop, generic over the solver type. Only the
// per-configuration TUs in this folder include it, each for one solver type (docs/contributing.md).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "hilde/gas/ideal_gas.hpp"
#include "hilde/io/state_csv.hpp"
#include "hilde/solver/errors.hpp"
#include "hilde/mesh/cartesian_grid.hpp"
#include "hilde/solver/cartesian_solver.hpp"
#include "isentropic_vortex/isentropic_vortex.hpp"

namespace hilde::examples::detail {

// One function per solver configuration, each defined in its own TU.
VortexRun run_vortex_weno5_lde(const VortexConfig& cfg);
VortexRun run_vortex_weno5_roe(const VortexConfig& cfg);
VortexRun run_vortex_weno5_lde_tc(const VortexConfig& cfg);
VortexRun run_vortex_muscl_roe(const VortexConfig& cfg);

template <class Solver>
VortexRun run_vortex_with(VortexScheme scheme, const VortexConfig& cfg, typename Solver::reconstruction_type recon,
                          typename Solver::flux_type flux) {
  cfg.validate();
  using G = typename Solver::gas_type;
  const Real L = cfg.half_width;
  const mesh::CartesianGrid<2> grid(Eigen::Vector2d(-L, -L), Eigen::Vector2d(L, L), {cfg.n, cfg.n});
  const G gas(cfg.gamma);
  Solver s(grid, {}, gas, recon, flux, solver::CartesianOptions{cfg.cfl});
  s.set_cell_averages(
      [&](const Eigen::Vector2d& x) {
        const auto v = vortex_state(cfg, x[0], x[1]);
        typename G::Primitive w;
        w.rho = v[0];
        w.u << v[1], v[2];
        w.p = v[3];
        return gas.to_conserved(w);
      },
      cfg.n_gauss);

  VortexRun run;
  run.scheme = scheme;
  run.n = cfg.n;
  run.h = grid.spacing(0);
  run.t_end = cfg.periods * vortex_period(cfg);
  if (cfg.dt_coefficient > 0)
    run.max_dt = cfg.dt_coefficient * std::pow(run.h, 5.0 / 3.0);
  else if (cfg.dt_coefficient < 0)
    run.max_dt = vortex_free_stream_dt(cfg, run.h);
  else
    run.max_dt = std::numeric_limits<Real>::infinity();
  // after whole periods the exact cell averages are the initial ones
  const std::size_t cells = static_cast<std::size_t>(cfg.n * cfg.n);
  std::vector<Real> exact(cells);
  for (Index i = 0; i < cfg.n; ++i)
    for (Index j = 0; j < cfg.n; ++j) exact[static_cast<std::size_t>(i * cfg.n + j)] = s.cell({i, j})[G::layout::rho];

  const auto start = std::chrono::steady_clock::now();
  try {
    run.steps = s.advance_to(run.t_end, run.max_dt);
  } catch (const solver::NonPhysicalState& e) {
    // keep the last good state (the solver has restored it) and say where it went
    const std::string path = "isentropic_vortex_last_good_state.csv";
    io::write_state_csv<2>(path, grid, s.fields(), s.gas(), s.time());
    throw solver::NonPhysicalState(std::string(e.what()) + "; last good state written to " + path, e.cell(), e.time(),
                                   e.last_good_time(), e.density(), e.pressure());
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  Real sum = 0, worst = 0;
  if (cfg.keep_fields) {
    run.x.resize(cells);
    run.y.resize(cells);
    run.rho.resize(cells);
  }
  for (Index i = 0; i < cfg.n; ++i) {
    for (Index j = 0; j < cfg.n; ++j) {
      const std::size_t k = static_cast<std::size_t>(i * cfg.n + j);
      const Real rho = s.cell({i, j})[G::layout::rho];
      const Real e = std::abs(rho - exact[k]);
      sum += e;
      worst = std::max(worst, e);
      if (cfg.keep_fields) {
        const Eigen::Vector2d c = grid.center({i, j});
        run.x[k] = c[0];
        run.y[k] = c[1];
        run.rho[k] = rho;
      }
    }
  }
  run.l1_rho = sum / static_cast<Real>(cells);  // = (1/area) sum |e| h^2
  run.linf_rho = worst;
  if (cfg.keep_fields) run.rho_exact = std::move(exact);
  return run;
}

}  // namespace hilde::examples::detail
