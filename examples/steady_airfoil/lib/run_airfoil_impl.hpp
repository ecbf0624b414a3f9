// Internal to the airfoil examples: the steady pseudo-time loop, generic over the reconstruction
// and the flux. The per-configuration TUs (this folder: Euler; examples/airfoil/lib: RANS and
// laminar) include it, each for one solver type (docs/contributing.md); the facade
// (steady_airfoil.cpp) sees the plain structs below.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "hilde/analysis/force_oscillation.hpp"
#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/flux/roe.hpp"
#include "hilde/gas/ideal_gas.hpp"
#include "hilde/io/vtk.hpp"
#include "hilde/mesh/block_topology.hpp"
#include "hilde/solver/errors.hpp"
#include "hilde/solver/multiblock_solver.hpp"
#include "hilde/solver/scheme.hpp"
#include "hilde/solver/physics.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/viscous/central4.hpp"
#include "steady_airfoil/steady_airfoil.hpp"

namespace hilde::examples::detail {

/// The discrete problem handed to a solver configuration.
struct AirfoilProblem {
  mesh::MultiBlockGrid<2> grid;
  gas::IdealGas<2>::Primitive free_stream;
  Real chord = 1, x_ref = 0.25, y_ref = 0;
  Index ni = 0, nj = 0;  ///< nodes of the single O-grid block before the split (0: a multi-block grid)
  /// A multi-block grid: the line solver's axis per block (mesh::wall_normal_axes); empty for the
  /// split O-grid (lines along j everywhere).
  std::vector<int> line_axes;
  Eigen::Vector2d quarter_chord = Eigen::Vector2d::Zero();  ///< centre of the far field's point vortex
  Real farfield_distance = 0;  ///< smallest distance of the outer nodes from the quarter chord [chord]
};

/// What a configuration returns: the result (without files) and the cell fields per block.
struct AirfoilSolution {
  SteadyAirfoilResult result;
  std::vector<std::vector<io::VtkArray>> fields;
};

/// The grid (generated from cfg's geometry and grid keys, or read), split into cfg.blocks, the
/// free stream at cfg.alpha_deg and the chord and moment reference (steady_airfoil.cpp).
AirfoilProblem make_airfoil_problem(const SteadyAirfoilConfig& cfg, const AirfoilHooks& hooks);

// One function per solver configuration, each defined in its own TU.
AirfoilSolution solve_weno5_lde(const AirfoilProblem& pb, const SteadyAirfoilConfig& cfg, const AirfoilHooks& hooks);
AirfoilSolution solve_weno5_roe(const AirfoilProblem& pb, const SteadyAirfoilConfig& cfg, const AirfoilHooks& hooks);
AirfoilSolution solve_muscl_roe(const AirfoilProblem& pb, const SteadyAirfoilConfig& cfg, const AirfoilHooks& hooks);
AirfoilSolution solve_rans_weno5_lde(const AirfoilProblem& pb, const SteadyAirfoilConfig& cfg, const AirfoilHooks& hooks);
AirfoilSolution solve_rans_weno5_roe(const AirfoilProblem& pb, const SteadyAirfoilConfig& cfg, const AirfoilHooks& hooks);
AirfoilSolution solve_laminar_weno5_lde(const AirfoilProblem& pb, const SteadyAirfoilConfig& cfg, const AirfoilHooks& hooks);
AirfoilSolution solve_laminar_weno5_roe(const AirfoilProblem& pb, const SteadyAirfoilConfig& cfg, const AirfoilHooks& hooks);

/// RANS physics of the driver: WENO5, Shen-Zha 4th-order viscous terms, SA.
using AirfoilRans = solver::Rans<viscous::Central4>;
inline AirfoilRans airfoil_rans(const SteadyAirfoilConfig& cfg) {
  return AirfoilRans{viscous::Transport<>(cfg.flow_reynolds, cfg.mach, cfg.gamma, gas::Sutherland(cfg.t_inf))};
}

/// Laminar Navier-Stokes physics of the driver: Shen-Zha 4th-order viscous terms, Sutherland.
using AirfoilLaminar = solver::NavierStokes<viscous::Central4>;
inline AirfoilLaminar airfoil_laminar(const SteadyAirfoilConfig& cfg) {
  return AirfoilLaminar{viscous::Transport<>(cfg.flow_reynolds, cfg.mach, cfg.gamma, gas::Sutherland(cfg.t_inf))};
}
/// The two laminar solver types (solver_laminar_weno5_lde.cpp, solver_laminar_weno5_roe.cpp).
using LaminarSolverLDE = solver::FlowSolver<2, solver::Scheme<reconstruction::Weno5, flux::LowDiffusionECusp, AirfoilLaminar>>;
using LaminarSolverRoe = solver::FlowSolver<2, solver::Scheme<reconstruction::Weno5, flux::Roe, AirfoilLaminar>>;

/// Whether the far field of the run carries the point vortex (flow.vortex_correction), and why not
/// when it applies automatically and does not. Throws std::invalid_argument when the case asks for
/// it (true) and it cannot apply.
struct VortexDecision {
  bool on = false;
  std::string why_not;
};
inline VortexDecision decide_vortex(const SteadyAirfoilConfig& cfg, const AirfoilProblem& pb) {
  using V = SteadyAirfoilConfig::Vortex;
  if (cfg.vortex == V::off) return {false, "flow.vortex_correction = false"};
  std::string why;
  if (cfg.mach >= 1)
    why = "the free stream is supersonic";
  else if (pb.farfield_distance < vortex_min_farfield)
    why = "the far field is " + std::to_string(pb.farfield_distance) + " chords from the quarter chord, closer than " +
          std::to_string(vortex_min_farfield);
  if (why.empty()) return {true, {}};
  if (cfg.vortex == V::on)
    throw std::invalid_argument(cfg.source + ": flow.vortex_correction = true cannot apply: " + why +
                                " (raise grid.farfield or leave the key out)");
  return {false, why};
}

/// The two RANS solver types, each instantiated once (examples/airfoil/lib/solver_rans_weno5_lde.cpp,
/// solver_rans_weno5_roe.cpp) and used by steady_airfoil and lco2d.
using RansSolverLDE = solver::FlowSolver<2, solver::Scheme<reconstruction::Weno5, flux::LowDiffusionECusp, AirfoilRans>>;
using RansSolverRoe = solver::FlowSolver<2, solver::Scheme<reconstruction::Weno5, flux::Roe, AirfoilRans>>;

/// A stall is "no new minimum of the residual, lower than this factor times the best so far, for
/// cfg.stall_iterations iterations" (docs/cases.md, solver.stall_iterations).
inline constexpr Real stall_improvement = 0.99;

/// Cells of a multi-block grid.
template <int D>
[[nodiscard]] Index cells_of(const mesh::MultiBlockGrid<D>& g) {
  Index n = 0;
  for (const auto& b : g.blocks) n += b.total_cells();
  return n;
}

/// The line solver's axis per block of a grid of `blocks` blocks made from pb.grid (itself, or its
/// extrusion: 2D block b becomes blocks b m .. b m + m - 1); empty when pb has none (the split
/// O-grid: ImplicitOptions::line_axis for every block).
inline std::vector<int> line_axes_for(const AirfoilProblem& pb, int blocks) {
  std::vector<int> axes;
  if (pb.line_axes.empty()) return axes;
  const int per = blocks / pb.grid.size();
  for (const int a : pb.line_axes) axes.insert(axes.end(), std::size_t(per), a);
  return axes;
}

/// The implicit pseudo iteration of a case: its [solver] keys, with the CFL ramp of the steady
/// iterations or of every dual-time step (unsteady.cfl_ramp).
inline time::ImplicitOptions implicit_options(const SteadyAirfoilConfig& cfg, Index cfl_ramp) {
  time::ImplicitOptions io;
  io.cfl = cfg.cfl;
  io.cfl_start = cfg.cfl_start;
  io.cfl_ramp = cfl_ramp;
  io.sweeps = cfg.sweeps;
  io.roe_lhs = cfg.roe_lhs;
  io.cache_lines = cfg.cache_lines;
  io.lhs_every = cfg.lhs_every;
  return io;
}

/// The force oscillation of the dual-time phase over its second half (the first carries the
/// start-up transient), into r.shedding.
inline void analyse_shedding(SteadyAirfoilResult& r, const AirfoilProblem& pb) {
  const std::size_t n = r.unsteady_history.size();
  if (n < 8) return;
  std::vector<Real> t, cl, cd, cm;
  for (std::size_t k = n / 2; k < n; ++k) {
    t.push_back(r.unsteady_history[k][0]);
    cl.push_back(r.unsteady_history[k][1]);
    cd.push_back(r.unsteady_history[k][2]);
    cm.push_back(r.unsteady_history[k][3]);
  }
  const auto a = analysis::analyse_force_oscillation(t, cl, cd, cm, pb.chord, pb.free_stream.u.norm());
  auto& sh = r.shedding;
  sh.analysed = true;
  sh.status = analysis::to_string(a.status);
  sh.cycles = a.cycles;
  sh.cycles_used = a.cycles_used;
  sh.strouhal = a.strouhal;
  sh.period = a.period;
  sh.cl_mean = a.cl.mean;
  sh.cl_amplitude = a.cl.amplitude;
  sh.cd_mean = a.cd.mean;
  sh.cd_amplitude = a.cd.amplitude;
  sh.cm_mean = a.cm.mean;
  sh.cm_amplitude = a.cm.amplitude;
}

template <class Solver, class Physics = solver::Euler>
AirfoilSolution solve_with(const AirfoilProblem& pb, const SteadyAirfoilConfig& cfg, const AirfoilHooks& hooks,
                           typename Solver::gas_type gas, auto recon, auto flux, Physics physics = {}) {
  using clock = std::chrono::steady_clock;
  const auto t_setup = clock::now();
  typename Solver::Primitive fs;
  fs.rho = pb.free_stream.rho;
  fs.u = pb.free_stream.u;
  fs.p = pb.free_stream.p;
  if constexpr (Physics::turbulent) fs.phi = physics.model.far_field_values();
  const Real explicit_cfl = cfg.implicit ? 1.0 : cfg.cfl;  // the implicit CFL goes to ImplicitOptions
  Solver s(pb.grid, fs, gas, recon, flux, solver::MultiBlockOptions{explicit_cfl, true}, {}, {}, physics);
  AirfoilSolution out;
  SteadyAirfoilResult& r = out.result;
  r.scheme = cfg.scheme;
  r.cells = s.total_cells();
  r.blocks = s.blocks();
  r.ni = pb.ni;
  r.nj = pb.nj;
  r.chord = pb.chord;
  r.x_ref = pb.x_ref;
  r.y_ref = pb.y_ref;
  r.setup_seconds = std::chrono::duration<double>(clock::now() - t_setup).count();

  const auto t0 = clock::now();
  auto last_report = t0;
  Index last_report_it = 0;
  Real best = std::numeric_limits<Real>::infinity();
  Index since_best = 0;
  Real target = 0;
  r.stop = StopReason::max_iterations;
  r.stop_detail = "reached solver.max_iterations = " + std::to_string(cfg.max_iterations);
  solver::ForceCoefficients f = s.forces(pb.chord, pb.x_ref, pb.y_ref);
  const VortexDecision vortex = decide_vortex(cfg, pb);
  r.vortex_correction = vortex.on;
  r.vortex_detail = vortex.why_not;
  r.farfield_distance = pb.farfield_distance;
  // the vortex of the lift so far (Gamma = 0.5 |U| c c_l), for the next iteration's far field
  auto update_vortex = [&] {
    if (vortex.on)
      s.set_far_field_vortex({{pb.quarter_chord[0], pb.quarter_chord[1]}, 0.5 * pb.free_stream.u.norm() * pb.chord * f.cl});
  };
  update_vortex();

  auto report = [&](Index it, Real res) {
    if (!hooks.progress) return;
    const auto now = clock::now();
    AirfoilProgress p;
    p.iteration = it;
    p.residual = res;
    p.drop_orders = std::log10(r.first_residual / res);
    p.cl = f.cl;
    p.cd = f.cd;
    p.cm = f.cm;
    const Index done = std::max<Index>(1, it - last_report_it);
    p.seconds_per_iteration = std::chrono::duration<double>(now - last_report).count() / static_cast<double>(done);
    // rate of convergence over the last (up to) 2000 iterations, from the history
    Real left = static_cast<Real>(cfg.max_iterations - it);
    const std::size_t back = std::min<std::size_t>(r.history.size() - 1, 2000);
    if (back > 0) {
      const Real r_old = r.history[r.history.size() - 1 - back].residual;
      const Real rate = std::log10(r_old / res) / static_cast<Real>(back);  // orders per iteration
      const Real orders_left = std::log10(res / target);
      if (rate > 0 && orders_left > 0) left = std::min(left, orders_left / rate);
    }
    p.eta_seconds = std::max<Real>(0, left) * p.seconds_per_iteration;
    last_report = now;
    last_report_it = it;
    hooks.progress(p);
  };

  time::ImplicitOptions steady_io = implicit_options(cfg, cfg.cfl_ramp);
  steady_io.block_line_axis = pb.line_axes;
  for (Index it = 0; it < cfg.max_iterations; ++it) {
    if (hooks.stop != nullptr && *hooks.stop != 0) {
      r.stop = StopReason::interrupted;
      r.stop_detail = "interrupted (SIGINT) after iteration " + std::to_string(it);
      break;
    }
    Real res = 0;
    try {
      if (cfg.implicit) {
        res = s.implicit_pseudo_step(steady_io).l2;
      } else {
        res = s.pseudo_step();
      }
    } catch (const solver::NonPhysicalState& e) {
      r.stop = StopReason::non_physical;
      r.stop_detail = std::string("non-physical state in iteration ") + std::to_string(it + 1) +
                      " (the state of the iteration before is kept): " + e.what();
      break;
    }
    if (it == 0) {
      r.first_residual = res;
      target = res * std::pow(10.0, -cfg.residual_drop_orders);
    }
    if (!std::isfinite(res)) {
      r.stop = StopReason::non_physical;
      r.stop_detail = "the residual is not finite in iteration " + std::to_string(it + 1);
      break;
    }
    r.iterations = it + 1;
    r.last_residual = res;
    f = s.forces(pb.chord, pb.x_ref, pb.y_ref);
    update_vortex();
    r.history.push_back({it + 1, res, f.cl, f.cd, f.cm});
    if (res < stall_improvement * best) {
      best = res;
      since_best = 0;
    } else {
      ++since_best;
    }
    r.min_residual = std::min(best, res);
    if (res <= target) {
      r.stop = StopReason::converged;
      r.stop_detail = "residual dropped " + std::to_string(cfg.residual_drop_orders) + " orders";
      report(it + 1, res);
      break;
    }
    if (cfg.stall_iterations > 0 && since_best >= cfg.stall_iterations) {
      r.stop = StopReason::stalled;
      r.stop_detail = "stalled: no new residual minimum (1 % below the best, " + std::to_string(best) + ") for " +
                      std::to_string(cfg.stall_iterations) + " iterations";
      report(it + 1, res);
      break;
    }
    if (cfg.every > 0 && (it + 1) % cfg.every == 0) report(it + 1, res);
  }
  r.wall_seconds = std::chrono::duration<double>(clock::now() - t0).count();
  if (cfg.unsteady_steps > 0 && r.stop != StopReason::non_physical && r.stop != StopReason::interrupted) {
    // dual time stepping from the state reached (eq. 40-41): inner iterations per physical step
    time::DualTimeOptions dto;
    dto.dt = cfg.unsteady_dt;
    dto.max_inner = cfg.unsteady_max_inner;
    dto.l2_drop_orders = cfg.unsteady_drop_orders;
    time::ImplicitOptions io = implicit_options(cfg, cfg.unsteady_cfl_ramp);  // ramped within every step
    io.block_line_axis = pb.line_axes;
    const auto tu = clock::now();
    s.start_physical_time();
    Index total = 0;
    try {
      for (Index n = 0; n < cfg.unsteady_steps; ++n) {
        if (hooks.stop != nullptr && *hooks.stop != 0) break;
        const auto rep = s.dual_time_step(dto, io);
        r.inner_iterations.push_back(rep.inner);
        const auto fn = s.forces(pb.chord, pb.x_ref, pb.y_ref);
        r.unsteady_history.push_back({s.physical_time(), fn.cl, fn.cd, fn.cm});
        total += rep.inner;
        r.inner_max = std::max(r.inner_max, rep.inner);
        ++r.unsteady_steps;
        if (!rep.converged) {
          ++r.inner_not_converged;
          if (hooks.message)
            hooks.message("warning: physical step " + std::to_string(n + 1) + ": the inner iterations hit unsteady.max_inner = " +
                          std::to_string(dto.max_inner) + " with the residual " + std::to_string(rep.last_l2 / rep.first_l2) +
                          " of its first value");
        }
        if (hooks.message && cfg.every > 0 && (n + 1) % std::max<Index>(1, cfg.every / 10) == 0) {
          const auto fu = s.forces(pb.chord, pb.x_ref, pb.y_ref);
          hooks.message("step " + std::to_string(n + 1) + "  t = " + std::to_string(s.physical_time()) + "  inner " +
                        std::to_string(rep.inner) + "  cl " + std::to_string(fu.cl) + "  cd " + std::to_string(fu.cd));
        }
      }
    } catch (const solver::NonPhysicalState& e) {
      r.stop = StopReason::non_physical;
      r.stop_detail = std::string("non-physical state in the dual-time phase: ") + e.what();
    }
    r.inner_mean = r.unsteady_steps > 0 ? static_cast<Real>(total) / static_cast<Real>(r.unsteady_steps) : 0.0;
    analyse_shedding(r, pb);
    r.unsteady_seconds = std::chrono::duration<double>(clock::now() - tu).count();
  }
  r.drop_orders = r.iterations > 0 ? std::log10(r.first_residual / r.last_residual) : 0.0;
  f = s.forces(pb.chord, pb.x_ref, pb.y_ref);  // of the final state
  r.cl = f.cl;
  r.cd = f.cd;
  r.cm = f.cm;
  const auto surf = s.surface();
  for (const auto& p : surf) r.surface.push_back({p.x, p.y, p.cp, p.cf});
  if constexpr (Physics::viscous) {
    // first-cell-centre y+ = d u_tau rho_w Re / mu_w, u_tau = sqrt(|tau_w| / rho_w), wall values
    // taken in the first cell (the wall blocks have the wall at j = 0)
    const auto& tr = physics.transport;
    Real sum = 0;
    for (const auto& p : surf) {
      const auto& geo = s.geometry(p.block);
      const typename Solver::CellIndex c{p.index, 0};
      const auto w = gas.to_primitive(s.cell(p.block, c));
      const Real mu = tr.viscosity(tr.temperature(w.rho, w.p)) * tr.reynolds();
      const Real d = (geo.centroid(c) - Eigen::Vector2d(p.x, p.y)).dot(Eigen::Vector2d(p.nx, p.ny));
      const Real tau = std::hypot(p.tau_x, p.tau_y) * 0.5 * pb.free_stream.rho * pb.free_stream.u.squaredNorm();
      const Real yp = d * std::sqrt(tau / w.rho) * w.rho * tr.reynolds() / mu;
      r.y_plus_max = std::max(r.y_plus_max, yp);
      sum += yp;
    }
    r.y_plus_mean = surf.empty() ? 0.0 : sum / static_cast<Real>(surf.size());
  }

  const Real q_inf = 0.5 * pb.free_stream.rho * pb.free_stream.u.squaredNorm();
  for (int l = 0; l < s.local_blocks(); ++l) {
    const auto& q = s.state()[std::size_t(l)];
    auto arrays = io::flow_cell_arrays<2>(q, gas.gamma());
    std::vector<Real> p_values = arrays[2].values;  // pressure
    io::VtkArray cp{"cp", 1, std::move(p_values)};
    for (Real& v : cp.values) v = (v - pb.free_stream.p) / q_inf;
    arrays.push_back(std::move(cp));
    if constexpr (Physics::turbulent) {
      io::VtkArray nt{"nu_tilde", 1, {}};
      solver::for_each_cell<2>(q.cells(), [&](const typename Solver::CellIndex& i) {
        nt.values.push_back(q.cell(i)[4] / q.cell(i)[0]);
      });
      arrays.push_back(std::move(nt));
    }
    out.fields.push_back(std::move(arrays));
  }
  return out;
}

}  // namespace hilde::examples::detail

extern template class hilde::solver::MultiBlockSolver<2, hilde::reconstruction::Weno5, hilde::flux::LowDiffusionECusp,
                                                      hilde::time::SspRk3, 1, hilde::parallel::SerialCommunicator,
                                                      hilde::examples::detail::AirfoilRans>;
extern template class hilde::solver::MultiBlockSolver<2, hilde::reconstruction::Weno5, hilde::flux::Roe,
                                                      hilde::time::SspRk3, 1, hilde::parallel::SerialCommunicator,
                                                      hilde::examples::detail::AirfoilRans>;
extern template class hilde::solver::MultiBlockSolver<2, hilde::reconstruction::Weno5, hilde::flux::LowDiffusionECusp,
                                                      hilde::time::SspRk3, 0, hilde::parallel::SerialCommunicator,
                                                      hilde::examples::detail::AirfoilLaminar>;
extern template class hilde::solver::MultiBlockSolver<2, hilde::reconstruction::Weno5, hilde::flux::Roe,
                                                      hilde::time::SspRk3, 0, hilde::parallel::SerialCommunicator,
                                                      hilde::examples::detail::AirfoilLaminar>;
