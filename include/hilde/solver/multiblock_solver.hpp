// The multi-block flow solver: a composition of the data of a distributed block set
// (solver/block_set.hpp: grid, metrics, partition, halos) and the state fields with its operators
// (residual assembly, local time steps, wall loads, state checks, viscous and turbulence terms) and
// the pseudo-time schemes: explicit (a time::TimeScheme with local steps) and implicit Euler with
// line Gauss-Seidel relaxation (solver/implicit_workspace.hpp), inside BDF1/BDF2 dual time stepping
// (the levels: time/bdf_levels.hpp; the step loop: time/dual_time.hpp).
// Distributed: every rank holds the blocks a greedy partition gives it, exchanges interface halos
// and reduces norms and surface data over the ranks in global block order; the blocks of a rank
// run on OpenMP threads. docs/parallel.md states what is bitwise; docs/architecture.md the layers.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"
#include "hilde/flux/concepts.hpp"
#include "hilde/gas/ideal_gas.hpp"
#include "hilde/mesh/block_topology.hpp"
#include "hilde/mesh/metrics.hpp"
#include "hilde/mesh/rigid_motion.hpp"
#include "hilde/parallel/block_partition.hpp"
#include "hilde/parallel/communicator.hpp"
#include "hilde/parallel/for_each.hpp"
#include "hilde/reconstruction/concepts.hpp"
#include "hilde/solver/block_field.hpp"
#include "hilde/solver/block_set.hpp"
#include "hilde/solver/curvilinear_boundary.hpp"
#include "hilde/solver/errors.hpp"
#include "hilde/solver/implicit_workspace.hpp"
#include "hilde/solver/level_extrapolation.hpp"
#include "hilde/solver/local_time_step.hpp"
#include "hilde/solver/multiblock_options.hpp"
#include "hilde/solver/physics.hpp"
#include "hilde/solver/residual.hpp"
#include "hilde/solver/state_checks.hpp"
#include "hilde/solver/turbulence_source.hpp"
#include "hilde/solver/viscous_terms.hpp"
#include "hilde/solver/wall_loads.hpp"
#include "hilde/time/bdf_levels.hpp"
#include "hilde/time/concepts.hpp"
#include "hilde/time/dual_time.hpp"
#include "hilde/time/implicit_options.hpp"
#include "hilde/time/ssp_rk3.hpp"

namespace hilde::solver {

/// Multi-block flow solver (2D or 3D; Euler, Navier-Stokes or RANS by the physics P), distributed
/// over the ranks of a communicator: a BlockSet, the state and its time levels, and the operators of
/// solver/ composed into explicit and implicit pseudo steps and dual time. Block ids are those of the global grid: `blocks()` counts all of them, the rank holds the
/// fields and metrics of `local_blocks()` of them, and `state()[l]` is local block
/// `partition().global_id(l)`. Members that take a block id need a block of this rank. The nodes
/// of the global grid (`grid()`) stay on every rank for the topology. Everything that reduces over
/// ranks (pseudo_step, update_time_steps, surface, forces) is collective.
/// \tparam C communicator policy (parallel::Communicator): parallel::SerialCommunicator, the
///         default, for one process; parallel::MpiCommunicator (parallel/mpi_communicator.hpp).
template <int D, reconstruction::Reconstruction R, class F, class T = time::SspRk3, int S = 0,
          parallel::Communicator C = parallel::SerialCommunicator, class P = Euler>
  requires flux::InviscidFlux<F, gas::IdealGas<D, S>> && time::TimeScheme<T>
class MultiBlockSolver {
 public:
  static constexpr int dim = D;
  using gas_type = gas::IdealGas<D, S>;
  using communicator_type = C;
  using Conserved = typename gas_type::Conserved;
  using Primitive = typename gas_type::Primitive;
  using Field = BlockField<D>;
  using State = std::vector<Field>;
  using CellIndex = std::array<Index, D>;
  using Vector = Eigen::Matrix<Real, D, 1>;
  /// Ghost layers of the state: the widest of the reconstruction's and the viscous scheme's.
  static constexpr int ghosts = std::max(reconstruction::ghost_layers<R>, physics_ghost_layers<P>);
  static constexpr int n_vars = gas_type::n_vars;

  /// \param grid the global multi-block grid, the same on every rank; the blocks are distributed
  ///        by parallel::partition_blocks over `comm.size()` ranks.
  /// \param physics Euler, or NavierStokes with its viscous scheme and transport properties
  MultiBlockSolver(mesh::MultiBlockGrid<D> grid, const Primitive& free_stream, gas_type gas = gas_type{}, R recon = R{},
                   F flux = F{}, MultiBlockOptions options = {}, T scheme = T{}, C comm = C{}, P physics = P{})
      : m_options(checked(options, gas, free_stream)),
        m_blocks(std::move(grid), ghosts, std::move(comm)),
        m_gas(gas), m_recon(recon), m_flux(flux), m_scheme(scheme), m_free_stream(free_stream),
        m_physics(std::move(physics)), m_wall_span(D == 3 ? wall_span(m_blocks.grid()) : 1.0) {
    // every check sees the same global data on every rank, so all ranks throw together
    m_kernels.far_field.free_stream = free_stream;
    m_u = m_blocks.make_fields(ghosts, n_vars);
    m_dt = m_blocks.make_fields(0, 1);
    if constexpr (P::viscous) {
      if constexpr (P::turbulent)
        static_assert(S == P::model_type::n_scalars, "MultiBlockSolver: the gas must carry the model's scalars");
      m_viscous = build_viscous<ghosts>(m_blocks, m_gas, m_physics);
    }
    set_uniform(free_stream);
  }

  // --- state ---------------------------------------------------------------------------------
  void set_uniform(const Primitive& w) {
    const Conserved q = m_gas.to_conserved(w);
    m_implicit.invalidate_lhs();
    for (auto& f : m_u)
      for_each_cell<D>(f.cells(), [&](const CellIndex& i) { Eigen::Map<Conserved>(f.cell(i)) = q; });
  }
  /// Blocks of the global grid.
  [[nodiscard]] int blocks() const { return m_blocks.blocks(); }
  /// Blocks held by this rank; state()[l] is block partition().global_id(l).
  [[nodiscard]] int local_blocks() const { return m_blocks.local_blocks(); }
  [[nodiscard]] const parallel::BlockPartition& partition() const { return m_blocks.partition(); }
  [[nodiscard]] bool owns(int b) const { return m_blocks.owns(b); }
  [[nodiscard]] const C& communicator() const { return m_blocks.communicator(); }
  /// The block set: grid, partition, metrics, halos and the block-ordered collectives.
  [[nodiscard]] const BlockSet<D, C>& block_set() const { return m_blocks; }
  /// Fields of the local blocks (ghosts included), in ascending global block order.
  [[nodiscard]] const State& state() const { return m_u; }
  [[nodiscard]] State& state() { return m_u; }
  [[nodiscard]] const mesh::MultiBlockGrid<D>& grid() const { return m_blocks.grid(); }
  /// Metrics of block b (global id; this rank must own it).
  [[nodiscard]] const mesh::CurvilinearGeometry<D>& geometry(int b) const { return m_blocks.geometry()[local(b)]; }
  [[nodiscard]] const gas_type& gas() const { return m_gas; }
  [[nodiscard]] const Primitive& free_stream() const { return m_free_stream; }
  /// The far field's point vortex (2D, boundary::vortex_state) from the next residual on; zero
  /// circulation (the default): the plain free stream. The caller updates it as the lift converges.
  void set_far_field_vortex(const boundary::PointVortex& v) { m_kernels.far_field.vortex = v; }
  [[nodiscard]] const boundary::PointVortex& far_field_vortex() const { return m_kernels.far_field.vortex; }
  /// Models with a DES length scale: the RANS/LES switch of the last residual, per local block and
  /// interior cell in cell order (LES 1 or RANS 0, then f_d; ViscousData::des_switch).
  [[nodiscard]] const std::vector<std::vector<Real>>& des_switch() const
    requires has_des_switch<P> { return m_viscous.des_switch; }
  /// State of cell i of block b (global id; this rank must own it).
  [[nodiscard]] Conserved cell(int b, const CellIndex& i) const { return Eigen::Map<const Conserved>(m_u[local(b)].cell(i)); }
  /// Cells of the global grid.
  [[nodiscard]] Index total_cells() const { return m_blocks.total_cells(); }
  /// Cells of this rank's blocks.
  [[nodiscard]] Index local_cells() const { return m_blocks.local_cells(); }

  // --- source term -----------------------------------------------------------------------------
  /// A fixed volume source S added to the residual: k = dQ/dt += S in every residual() call, so
  /// it enters every explicit and implicit iteration (the implicit left-hand side does not see
  /// it: S must not depend on the state). One field per local block (state()[l]'s block), n_vars
  /// per cell, per unit volume (the cell average of the source); ghosts are ignored. An empty
  /// State removes the source (residuals bit for bit as without one). Throws
  /// std::invalid_argument when the blocks, cells or variables do not match the local blocks.
  /// Used for manufactured solutions (tests/convergence/test_mms_steady.cpp).
  void set_source(State s) {
    check_source_layout(s, m_u, n_vars);
    m_source = std::move(s);
  }
  /// The source set by set_source (empty: none).
  [[nodiscard]] const State& source() const { return m_source; }

  // --- residual -------------------------------------------------------------------------------
  /// Fills halos and boundary ghosts of u (the local blocks), then k = du/dt (inviscid, viscous,
  /// turbulence sources, then the set_source term), block by block. Collective when blocks have
  /// neighbours on other ranks.
  void residual(State& u, State& k) {
    const auto t0 = std::chrono::steady_clock::now();
    m_blocks.exchange(u);
    const auto t1 = std::chrono::steady_clock::now();
    time::detail::ensure_layout(k, u);
    for_each_local_block([&](Index l) {
      const auto ls = std::size_t(l);
      apply_boundaries<D, S>(u[ls], m_blocks.geometry(l), m_blocks.sides(l), m_kernels, m_gas);
    });
    if constexpr (P::viscous) {
      // the viscous stencils read corner ghosts: the neighbours' (their side ghosts are final
      // now), then those between two physical sides
      m_blocks.exchange(u, true);
      for_each_local_block([&](Index l) {
        apply_boundary_corners<D, S>(u[std::size_t(l)], m_blocks.geometry(l), m_blocks.sides(l), m_kernels, m_gas);
      });
    }
    for_each_local_block([&](Index l) {
      const auto ls = std::size_t(l);
      Field& kb = k[ls];
      std::fill(kb.raw(), kb.raw() + kb.size(), 0.0);
      add_inviscid_residual<D>(u[ls], kb, m_blocks.geometry(l), m_recon, m_flux, m_gas);
      if constexpr (P::turbulent) {
        // eddy viscosity first: the viscous fluxes need it
        add_turbulence_sources<ghosts>(m_blocks.geometry(l), u[ls], kb, m_gas, m_physics, m_viscous, ls);
        m_viscous.ops[ls].add(u[ls], kb, m_viscous.metrics[ls], &m_viscous.mu_t[ls]);
      } else if constexpr (P::viscous) {
        m_viscous.ops[ls].add(u[ls], kb, m_viscous.metrics[ls]);
      }
      if (!m_source.empty()) {
        const Field& sb = m_source[ls];
        for_each_cell<D>(kb.cells(), [&](const CellIndex& i) {
          Real* r = kb.cell(i);
          const Real* q = sb.cell(i);
          for (int v = 0; v < n_vars; ++v) r[v] += q[v];
        });
      }
    });
    const auto t2 = std::chrono::steady_clock::now();
    m_timings.halo_seconds += std::chrono::duration<double>(t1 - t0).count();
    m_timings.total_seconds += std::chrono::duration<double>(t2 - t0).count();
    ++m_timings.calls;
  }

  [[nodiscard]] const ResidualTimings& timings() const { return m_timings; }
  void reset_timings() { m_timings = {}; }

  /// Local stable step of every cell: dt_i = cfl V_i / sum_d (|U_d| + c |l_d|), l_d the mean face
  /// vector of the cell along d. Without local time stepping, all cells get the global minimum
  /// (over all ranks). Collective.
  void update_time_steps() { update_time_steps(m_options.cfl); }
  void update_time_steps(Real cfl) {
    m_min_dt = local_time_steps(m_blocks, m_u, m_gas, m_physics, cfl, m_options.local_time_stepping, m_dt);
  }

  /// One explicit pseudo-time step with the local steps; returns the RMS density residual of
  /// the state at the start of the step (over all ranks). Throws NonPhysicalState (state
  /// restored) on failure, on every rank alike. Collective.
  Real pseudo_step() {
    m_implicit.invalidate_lhs();  // the local steps change
    update_time_steps();
    Real rms = 0;
    bool first = true;
    auto rhs = [&](State& u, State& k) {
      residual(u, k);
      if (first) {
        rms = density_rms(m_blocks, k);
        first = false;
      }
      for_each_local_block([&](Index l) {
        Field& kb = k[std::size_t(l)];
        const Field& dt = m_dt[std::size_t(l)];
        for_each_cell<D>(kb.cells(), [&](const CellIndex& i) {
          Real* r = kb.cell(i);
          const Real s = dt.cell(i)[0];
          for (int v = 0; v < n_vars; ++v) r[v] *= s;
        });
      });
    };
    m_last_good = m_u;
    m_scheme.step(m_u, 1.0, rhs, m_work);  // pseudo time in units of the local step
    accept_or_restore();
    return rms;
  }

  // --- implicit pseudo time and dual time stepping (docs/numerics.md, "Implicit time stepping") --
  /// One implicit Euler step in pseudo time of the steady equations with the local steps of CFL
  /// `io.cfl_at(iterations())` and line Gauss–Seidel relaxation; returns the norms of the
  /// right-hand side at the start of the step (density component, per unit volume, over all
  /// ranks). Throws NonPhysicalState (state restored) on failure. Collective.
  time::ResidualNorms implicit_pseudo_step(const time::ImplicitOptions& io) {
    io.validate();
    return implicit_iteration(io, io.cfl_at(m_iterations), false);
  }

  /// Starts the physical-time history at the current state (time 0, step 0): the next
  /// dual_time_step is a BDF1 step (no earlier level), the following ones BDF2 (eq. 40).
  void start_physical_time(Real t0 = 0) { m_levels.start(m_u, t0); }
  [[nodiscard]] Real physical_time() const { return m_levels.time(); }
  [[nodiscard]] Index physical_steps() const { return m_levels.steps(); }
  /// The physical-time levels (time/bdf_levels.hpp): Q^n, Q^{n-1}, the step's BDF coefficients.
  [[nodiscard]] const time::BdfLevels<State>& levels() const { return m_levels; }

  /// One physical step of size dt.dt by dual time stepping: inner implicit pseudo iterations of
  /// eq. 41 (BDF2 in physical time, BDF1 for the first step after start_physical_time or when
  /// dt.bdf2 is off) until the criterion of dt holds or dt.max_inner is reached (then the report
  /// says not converged: the caller warns). The pseudo CFL ramps from io.cfl_start within each
  /// step. Collective. time::dual_time_step (time/dual_time.hpp) over begin_physical_step,
  /// inner_iteration and end_physical_step, which a coupled solver (coupling/) calls itself.
  time::DualTimeReport dual_time_step(const time::DualTimeOptions& dto, const time::ImplicitOptions& io) {
    return time::dual_time_step(*this, dto, io);
  }

  /// Starts physical step n -> n+1 of size dto.dt (BDF2 when dto.bdf2 and an earlier level
  /// exists, else BDF1); then inner_iteration() as often as the caller's criterion needs and
  /// end_physical_step(). Nothing moves in between but the state (and the grid, set_motion).
  void begin_physical_step(const time::DualTimeOptions& dto) {
    dto.validate();
    m_levels.begin_step(m_u, dto.dt, dto.bdf2);
    m_implicit.invalidate_lhs();
    if (dto.extrapolate && m_levels.second_order())
      m_extrapolation_kept = extrapolate_levels<D>(m_u, m_levels.level_n(), *m_levels.level_nm1(), m_gas,
                                                   [&](auto&& f) { for_each_local_block(f); });
  }
  /// Per local block, the cells that started the last extrapolated step from Q^n (not physical).
  [[nodiscard]] const std::vector<Index>& extrapolation_kept() const { return m_extrapolation_kept; }
  /// Inner iteration m (from 0) of the current physical step: one implicit pseudo iteration of
  /// eq. 41 at the pseudo CFL io.cfl_at(m); returns the norms of its right-hand side before the
  /// update. Throws NonPhysicalState (state restored). Collective.
  time::ResidualNorms inner_iteration(const time::ImplicitOptions& io, Index m) {
    require(m_levels.in_step(), "MultiBlockSolver::inner_iteration: call begin_physical_step first");
    return implicit_iteration(io, io.cfl_at(m), true);
  }
  /// Gives up the current physical step: the state goes back to level n (which a step never
  /// changes), so the step can be begun again (e.g. at a lower pseudo CFL after NonPhysicalState).
  void abandon_physical_step() {
    require(m_levels.in_step(), "MultiBlockSolver::abandon_physical_step: no physical step begun");
    m_levels.abandon(m_u);
    m_implicit.invalidate_lhs();
  }
  /// Ends the current physical step: the state becomes level n+1, the time advances.
  void end_physical_step() {
    require(m_levels.in_step(), "MultiBlockSolver::end_physical_step: no physical step begun");
    m_levels.end_step(m_u);
  }

  /// Everything the physical-time history depends on, for checkpoints: a solver restored from it
  /// (same grid, options, motion) continues bit for bit as the one it was taken from.
  struct TimeLevels {
    State u, qn, qnm1;  ///< ghosts included (they are refilled before use)
    Real time = 0;
    Index steps = 0, iterations = 0;
  };
  [[nodiscard]] TimeLevels time_levels() const {
    require(!m_levels.in_step(), "MultiBlockSolver::time_levels: inside a physical step");
    const State* qnm1 = m_levels.level_nm1();
    return TimeLevels{m_u, m_levels.started() ? m_levels.level_n() : State{}, qnm1 ? *qnm1 : State{},
                      m_levels.time(), m_levels.steps(), m_iterations};
  }
  void restore(TimeLevels t) {
    require(same_layout(t.u, m_u) && (t.qn.empty() || same_layout(t.qn, m_u)) &&
                (t.qnm1.empty() || same_layout(t.qnm1, m_u)),
            "MultiBlockSolver::restore: the time levels do not match this solver's blocks");
    m_u = std::move(t.u);
    const bool has_qn = !t.qn.empty(), has_qnm1 = has_qn && !t.qnm1.empty();
    m_levels.restore({std::move(t.qn), std::move(t.qnm1), has_qn, has_qnm1, t.time, t.steps});
    m_iterations = t.iterations;
    m_implicit.invalidate_lhs();
  }

  // --- moving grid ------------------------------------------------------------------------------
  /// Places the whole grid rigidly (mesh/rigid_motion.hpp, relative to the grid the solver was
  /// built with) and gives its faces the grid speeds of the motion: face vectors, centroids and
  /// the viscous metrics rotate, volumes and wall distances stay. Call it between iterations; a
  /// fully coupled run calls it after every structural update (coupling/).
  void set_motion(const mesh::RigidMotion<D>& m) {
    m_motion = m;
    for_each_local_block([&](Index l) {
      m_blocks.geometry()[std::size_t(l)].move(m);
      if constexpr (P::viscous) m_viscous.metrics[std::size_t(l)].rotate(m.rotation);
    });
  }
  [[nodiscard]] const mesh::RigidMotion<D>& motion() const { return m_motion; }

  [[nodiscard]] Index iterations() const { return m_iterations; }
  [[nodiscard]] Real min_time_step() const { return m_min_dt; }

  // --- forces and surface data ------------------------------------------------------------------
  /// Wall faces of every block side of kind slip_wall or no_slip_wall (2D, 3D), pressure taken in
  /// the first cell (first-order extrapolation to the wall). Collective: every rank gets the
  /// whole surface, in global block order, the same values as one process would get.
  [[nodiscard]] std::vector<SurfacePoint> surface() const {
    return wall_surface(m_blocks, m_u, m_gas, m_free_stream, m_physics);
  }

  /// Pressure (and, viscous, shear) force and moment on the walls; moment about (x_ref, y_ref), nose-up positive;
  /// lift and drag relative to the free-stream direction. Collective; the same on every rank.
  /// 3D: over chord x the z extent of the walls (wall_span). Block by block, one reduction (wall_forces).
  [[nodiscard]] ForceCoefficients forces(Real chord = 1, Real x_ref = 0.25, Real y_ref = 0) const {
    return wall_forces(m_blocks, m_u, m_gas, m_free_stream, m_physics, chord, x_ref, y_ref, m_wall_span);
  }

 private:
  /// Validates what the other members are built from (before the block set is).
  static MultiBlockOptions checked(const MultiBlockOptions& o, const gas_type& gas, const Primitive& free_stream) {
    o.validate();
    require(gas.is_physical(free_stream), "MultiBlockSolver: the free stream must have positive density and pressure");
    return o;
  }
  template <class Fn>
  void for_each_local_block(Fn&& f) const {
    m_blocks.for_each_local_block(std::forward<Fn>(f));
  }
  std::size_t local(int b) const { return m_blocks.local(b); }
  void check_physical() const { solver::check_physical(m_blocks, m_u, m_gas, m_iterations); }

  /// One implicit pseudo iteration (see implicit_pseudo_step); with `unsteady`, the BDF term of
  /// the step begun in m_levels (its coefficients, dt, Q^n and Q^{n-1}; eq. 41).
  time::ResidualNorms implicit_iteration(const time::ImplicitOptions& io, Real cfl, bool unsteady) {
    residual(m_u, m_k);  // also fills every ghost of m_u
    const Index nl = local_blocks();
    auto& w = m_implicit;
    w.ensure(m_blocks, ghosts);
    const LhsUpdate lhs = w.begin_iteration(io, cfl);  // io.lhs_every
    const bool rebuild = lhs == LhsUpdate::rebuild, new_diagonal = lhs != LhsUpdate::keep;
    if (rebuild) update_time_steps(cfl);
    if (lhs == LhsUpdate::refactor) m_min_dt = scale_time_steps(m_blocks, m_dt, m_min_dt, w.cfl_ratio());
    const Real idt = unsteady ? 1.0 / m_levels.dt() : 0.0;
    const State* qn = unsteady ? &m_levels.level_n() : nullptr;
    const State* qnm1 = unsteady && m_levels.second_order() ? m_levels.level_nm1() : nullptr;
    std::vector<Real> sums(std::size_t(nl), 0.0), maxes(std::size_t(nl), 0.0);
    for_each_local_block([&](Index l) {
      const auto ls = std::size_t(l);
      const auto& geo = m_blocks.geometry(l);
      if (rebuild) {
        auto& r = w.radii[ls];
        r.fill(0.0);
        if (!io.roe_lhs) add_inviscid_face_radii<D>(m_u[ls], geo, m_gas, io.jacobian_scale, r);
        w.lgs[ls].roe = io.roe_lhs;
        w.lgs[ls].delta = io.entropy_fix;
        w.lgs[ls].cache = io.cache_lines;
        w.lgs[ls].keep_blocks = io.lhs_refactor;
        w.lgs[ls].single = io.lhs_single;
        if constexpr (P::viscous) add_viscous_face_radii(geo, m_u[ls], m_gas, m_physics, m_viscous, ls, r);
        w.lgs[ls].prepare(m_u[ls], geo, r, m_gas);  // the faces' dissipation blocks, once for all sweeps
      }
      const Field* source = nullptr;
      if constexpr (P::turbulent) source = &m_viscous.source_jacobian[ls];
      std::tie(sums[ls], maxes[ls]) = assemble_bdf_system<D>(
          geo, n_vars, m_k[ls], m_u[ls], qn ? &(*qn)[ls] : nullptr, qnm1 ? &(*qnm1)[ls] : nullptr,
          m_levels.coefficients(), idt, m_dt[ls], new_diagonal, source, D + 2,
          w.rhs[ls], w.diag[ls]);
      Field& dq = w.dq[ls];
      std::fill(dq.raw(), dq.raw() + dq.size(), 0.0);
      if (rebuild) w.update_boundary_jacobians(m_blocks, m_u, m_kernels, m_gas, l);
      if (lhs == LhsUpdate::refactor) w.lgs[ls].refactor(w.diag[ls], io.line_axis_of(m_blocks.global_id(l)));
    });
    time::ResidualNorms norms;
    norms.l2 = std::sqrt(m_blocks.sum_by_block(sums) / static_cast<Real>(total_cells()));
    Real mx = 0;
    for (Real x : maxes) mx = std::max(mx, x);
    norms.max = -parallel::allreduce_min(m_blocks.communicator(), -mx);
    w.relax(m_blocks, m_u, m_gas, io);
    m_last_good = m_u;
    for_each_local_block([&](Index l) {
      const auto ls = std::size_t(l);
      for_each_cell<D>(m_blocks.geometry(l).cells(), [&](const CellIndex& i) {
        Real* q = m_u[ls].cell(i);
        const Real* dq = w.dq[ls].cell(i);
        for (int c = 0; c < n_vars; ++c) q[c] += dq[c];
      });
    });
    accept_or_restore();
    return norms;
  }

  /// Counts the iteration when every cell is physical; otherwise restores m_last_good and throws
  /// the NonPhysicalState of check_physical (on every rank alike).
  void accept_or_restore() {
    try {
      check_physical();
    } catch (...) {
      m_u = m_last_good;
      m_implicit.invalidate_lhs();
      throw;
    }
    ++m_iterations;
  }

  // the data: the block set, then the policies, then the fields
  MultiBlockOptions m_options;
  BlockSet<D, C> m_blocks;
  gas_type m_gas;
  [[no_unique_address]] R m_recon;
  [[no_unique_address]] F m_flux;
  [[no_unique_address]] T m_scheme;
  Primitive m_free_stream;
  P m_physics;
  Real m_wall_span = 1;  ///< the reference span of the forces (3D: wall_span of the grid; 2D: 1)
  BoundaryKernels<D, S> m_kernels;
  State m_u, m_last_good;
  State m_source;  ///< set_source: per local block, per unit volume (empty: none)
  std::vector<Field> m_dt;
  std::array<State, 3> m_work;
  // implicit and dual-time state
  State m_k;
  time::BdfLevels<State> m_levels;  ///< Q^n, Q^{n-1}, time, steps, the step's BDF coefficients
  ImplicitWorkspace<D, gas_type> m_implicit;
  std::vector<Index> m_extrapolation_kept;
  ViscousData<D, gas_type, P> m_viscous;
  mesh::RigidMotion<D> m_motion;
  ResidualTimings m_timings;
  Index m_iterations = 0;
  Real m_min_dt = 0;
};

}  // namespace hilde::solver
