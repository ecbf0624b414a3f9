// Internal to the flat_plate example: the pseudo-time loop, generic over the physics. Only the
// per-configuration TUs of this folder include it (docs/contributing.md).
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>

#include "flat_plate/flat_plate.hpp"
#include "hilde/flux/roe.hpp"
#include "hilde/mesh/block_topology.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/viscous/central4.hpp"
#include "hilde/solver/multiblock_solver.hpp"

namespace hilde::examples::detail {

FlatPlateResult solve_flat_plate_sa(const mesh::MultiBlockGrid<2>& grid, const FlatPlateConfig& cfg,
                                    const std::function<void(const FlatPlateProgress&)>& progress);
FlatPlateResult solve_flat_plate_laminar(const mesh::MultiBlockGrid<2>& grid, const FlatPlateConfig& cfg,
                                         const std::function<void(const FlatPlateProgress&)>& progress);
FlatPlateResult solve_flat_plate_des97(const mesh::MultiBlockGrid<2>& grid, const FlatPlateConfig& cfg,
                                       const std::function<void(const FlatPlateProgress&)>& progress);
FlatPlateResult solve_flat_plate_ddes(const mesh::MultiBlockGrid<2>& grid, const FlatPlateConfig& cfg,
                                      const std::function<void(const FlatPlateProgress&)>& progress);

/// c_f at x (linear between the wall faces of block 1, the plate) and the face nearest to x.
template <class Surface>
std::pair<Real, std::size_t> cf_at(const Surface& surf, Real x) {
  std::size_t best = 0;
  Real lo_x = -1e300, hi_x = 1e300, lo_cf = 0, hi_cf = 0, dist = 1e300;
  for (std::size_t m = 0; m < surf.size(); ++m) {
    const auto& p = surf[m];
    if (p.block != 1) continue;
    if (std::abs(p.x - x) < dist) {
      dist = std::abs(p.x - x);
      best = m;
    }
    if (p.x <= x && p.x > lo_x) lo_x = p.x, lo_cf = p.cf;
    if (p.x >= x && p.x < hi_x) hi_x = p.x, hi_cf = p.cf;
  }
  if (lo_x < -1e299) return {hi_cf, best};
  if (hi_x > 1e299 || hi_x == lo_x) return {lo_cf, best};
  return {lo_cf + (hi_cf - lo_cf) * (x - lo_x) / (hi_x - lo_x), best};
}

template <class Solver>
FlatPlateResult solve_with(Solver& s, const FlatPlateConfig& cfg,
                           const std::function<void(const FlatPlateProgress&)>& progress) {
  using clock = std::chrono::steady_clock;
  FlatPlateResult r;
  r.cells = s.total_cells();
  time::ImplicitOptions io;
  io.cfl = cfg.cfl;
  io.cfl_start = std::min<Real>(1, cfg.cfl);
  io.cfl_ramp = cfg.cfl_ramp;
  const auto t0 = clock::now();
  auto last = t0;
  for (Index it = 0; it < cfg.max_iterations; ++it) {
    const Real res = s.implicit_pseudo_step(io).l2;
    r.peak_residual = std::max(r.peak_residual, res);
    r.last_residual = res;
    r.iterations = it + 1;
    const Real cd = s.forces(cfg.plate_length, 0, 0).cd;
    r.history.push_back({Real(it + 1), res, cd});
    r.drop_orders = std::log10(r.peak_residual / res);
    const bool done = it > cfg.cfl_ramp && r.drop_orders >= cfg.drop_orders;
    if (progress && cfg.every > 0 && ((it + 1) % cfg.every == 0 || done)) {
      const auto now = clock::now();
      FlatPlateProgress p{it + 1, res, r.drop_orders, cd, cf_at(s.surface(), 0.97).first,
                          std::chrono::duration<double>(now - last).count() / double(cfg.every)};
      last = now;
      progress(p);
    }
    if (done) {
      r.converged = true;
      break;
    }
  }
  r.wall_seconds = std::chrono::duration<double>(clock::now() - t0).count();
  const auto surf = s.surface();
  const auto [cf, near] = cf_at(surf, 0.97);
  r.cf_097 = cf;
  r.cd = s.forces(cfg.plate_length, 0, 0).cd;
  // y+ of the first cell centre next to x = 0.97: d u_tau Re rho_w / mu_w ~ d sqrt(cf/2) Re
  {
    const auto& p = surf[near];
    const int b = p.block;
    const auto& geo = s.geometry(b);
    const Real d = (geo.centroid({p.index, 0}) - Eigen::Vector2d(p.x, p.y)).norm();
    r.y_plus_097 = d * std::sqrt(std::abs(p.cf) / 2) * cfg.reynolds;
  }
  for (const auto& p : surf)
    if (p.block == 1) r.surface.push_back({p.x, p.cf, p.cp});
  return r;
}

/// The turbulent plate with turbulence model Model (SA, DES97, DDES): WENO5 + Roe, Shen-Zha
/// 4th-order viscous terms, the model's free-stream value. Each model's TU instantiates it once.
template <class Model>
FlatPlateResult solve_turbulent_plate(const mesh::MultiBlockGrid<2>& grid, const FlatPlateConfig& cfg,
                                      const std::function<void(const FlatPlateProgress&)>& progress) {
  using Physics = solver::Rans<viscous::Central4, Model>;
  using Solver = solver::MultiBlockSolver<2, reconstruction::Weno5, flux::Roe, time::SspRk3, 1,
                                          parallel::SerialCommunicator, Physics>;
  gas::IdealGas<2, 1>::Primitive w;
  w.rho = 1;
  w.u << 1, 0;
  w.p = 1 / (1.4 * cfg.mach * cfg.mach);
  const Physics phys{viscous::Transport<>(cfg.reynolds, cfg.mach, 1.4, gas::Sutherland(cfg.t_inf))};
  w.phi[0] = phys.model.far_field_value();
  Solver s(grid, w, gas::IdealGas<2, 1>{}, {}, {}, {}, {}, {}, phys);
  return solve_with(s, cfg, progress);
}

}  // namespace hilde::examples::detail
