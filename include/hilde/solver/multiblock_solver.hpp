// Explicit finite-volume Euler solver on curvilinear multi-block grids: interface halos, physical
// boundary kernels, the generic residual loop on each block's metrics, and (for steady flow)
// local time stepping with an explicit scheme. Integrated wall forces and surface data.
// Distributed: every rank holds the blocks a greedy partition gives it (parallel/), exchanges
// interface halos with non-blocking messages and reduces norms and surface data over the ranks;
// the blocks of a rank run on OpenMP threads. docs/parallel.md states what is bitwise.
// The implicit dual-time machinery of the RANS milestone plugs in at `pseudo_step`.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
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
#include "hilde/solver/curvilinear_boundary.hpp"
#include "hilde/solver/errors.hpp"
#include "hilde/solver/halo.hpp"
#include "hilde/solver/halo_exchange.hpp"
#include "hilde/solver/implicit_options.hpp"
#include "hilde/solver/line_gauss_seidel.hpp"
#include "hilde/mesh/wall_distance.hpp"
#include "hilde/solver/physics.hpp"
#include "hilde/solver/residual.hpp"
#include "hilde/time/concepts.hpp"
#include "hilde/time/ssp_rk3.hpp"
#include "hilde/viscous/viscous_metrics.hpp"
#include "hilde/viscous/viscous_residual.hpp"

namespace hilde::solver {

/// Options of the multi-block solver.
struct MultiBlockOptions {
  Real cfl = 1.0;                  ///< local pseudo-time step dt_i = cfl V_i / sum_d lambda_d
  bool local_time_stepping = true; ///< steady mode: every cell at its own stable step
  void validate() const {
    require(std::isfinite(cfl) && cfl > 0, "MultiBlockOptions: CFL must be > 0, got " + std::to_string(cfl));
  }
};

/// Integrated aerodynamic coefficients (per unit span, reference length `chord`).
struct ForceCoefficients {
  Real cx = 0, cy = 0;  ///< force along x and y over q_inf chord
  Real cl = 0, cd = 0;  ///< lift and drag, perpendicular / parallel to the free stream
  Real cm = 0;          ///< pitching moment about the reference point, nose-up positive
};

/// One wall face: position, outward (into the fluid) area vector, pressure coefficient.
struct SurfacePoint {
  Real x = 0, y = 0;
  Real nx = 0, ny = 0;  ///< unit normal into the fluid
  Real area = 0;
  Real p = 0, cp = 0;
  int block = 0;
  Index index = 0;  ///< cell index along the wall
  /// Wall shear stress on the body (no-slip walls of viscous runs, else 0), over q_inf:
  /// (mu/Re) (u_1 - u_wall)_tangential / d_1 from the first cell (centroid distance d_1).
  Real tau_x = 0, tau_y = 0;
  Real cf = 0;  ///< |tau| signed by the tangential velocity along the free-stream direction
};

/// Wall-clock time spent in residual() since the last reset (this rank): all of it, and the part
/// spent in the interface halo exchange (packing, messages, waiting for the neighbours).
struct ResidualTimings {
  double total_seconds = 0;
  double halo_seconds = 0;
  Index calls = 0;
};

/// Explicit multi-block Euler solver (2D or 3D), distributed over the ranks of a communicator.
/// Block ids are those of the global grid: `blocks()` counts all of them, the rank holds the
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
  using gas_type = gas::IdealGas<D, S>;
  using communicator_type = C;
  using Conserved = typename gas_type::Conserved;
  using Primitive = typename gas_type::Primitive;
  using Field = BlockField<D>;
  using State = std::vector<Field>;
  using CellIndex = std::array<Index, D>;
  using Vector = Eigen::Matrix<Real, D, 1>;
  static constexpr int ghosts = reconstruction::ghost_layers<R>;
  static constexpr int n_vars = gas_type::n_vars;

  /// \param grid the global multi-block grid, the same on every rank; the blocks are distributed
  ///        by parallel::partition_blocks over `comm.size()` ranks.
  /// \param physics Euler, or NavierStokes with its viscous scheme and transport properties
  MultiBlockSolver(mesh::MultiBlockGrid<D> grid, const Primitive& free_stream, gas_type gas = gas_type{}, R recon = R{},
                   F flux = F{}, MultiBlockOptions options = {}, T scheme = T{}, C comm = C{}, P physics = P{})
      : m_grid(std::move(grid)), m_gas(gas), m_recon(recon), m_flux(flux), m_scheme(scheme), m_options(options),
        m_free_stream(free_stream), m_comm(std::move(comm)), m_physics(std::move(physics)) {
    // every check below sees the same global data on every rank, so all ranks throw together
    m_options.validate();
    m_grid.validate();
    require(m_gas.is_physical(free_stream), "MultiBlockSolver: the free stream must have positive density and pressure");
    m_kernels.far_field.free_stream = free_stream;
    std::vector<Index> cells;
    for (int b = 0; b < m_grid.size(); ++b) {
      const auto& g = m_grid.blocks[std::size_t(b)];
      for (int a = 0; a < D; ++a)
        require(g.cells(a) >= ghosts, "MultiBlockSolver: block " + std::to_string(b) +
                                          " is thinner than the ghost layers along axis " + std::to_string(a));
      cells.push_back(g.total_cells());
    }
    m_part = parallel::BlockPartition(parallel::partition_blocks(cells, m_comm.size()), m_comm.rank(), m_comm.size());
    build_geometry();
    for (const auto& geo : m_geometry) {
      m_u.emplace_back(geo.cells(), ghosts, n_vars);
      m_dt.emplace_back(geo.cells(), 0, 1);
    }
    m_halo = HaloExchange<D, C>(m_grid, m_part);
    if constexpr (P::viscous) build_viscous();
    set_uniform(free_stream);
  }

  // --- state ---------------------------------------------------------------------------------
  void set_uniform(const Primitive& w) {
    const Conserved q = m_gas.to_conserved(w);
    for (auto& f : m_u)
      for_each_cell<D>(f.cells(), [&](const CellIndex& i) { Eigen::Map<Conserved>(f.cell(i)) = q; });
  }
  /// Blocks of the global grid.
  [[nodiscard]] int blocks() const { return m_grid.size(); }
  /// Blocks held by this rank; state()[l] is block partition().global_id(l).
  [[nodiscard]] int local_blocks() const { return m_part.local_blocks(); }
  [[nodiscard]] const parallel::BlockPartition& partition() const { return m_part; }
  [[nodiscard]] bool owns(int b) const { return m_part.owns(b); }
  [[nodiscard]] const C& communicator() const { return m_comm; }
  /// Fields of the local blocks (ghosts included), in ascending global block order.
  [[nodiscard]] const State& state() const { return m_u; }
  [[nodiscard]] State& state() { return m_u; }
  [[nodiscard]] const mesh::MultiBlockGrid<D>& grid() const { return m_grid; }
  /// Metrics of block b (global id; this rank must own it).
  [[nodiscard]] const mesh::CurvilinearGeometry<D>& geometry(int b) const { return m_geometry[local(b)]; }
  [[nodiscard]] const gas_type& gas() const { return m_gas; }
  [[nodiscard]] const Primitive& free_stream() const { return m_free_stream; }
  /// State of cell i of block b (global id; this rank must own it).
  [[nodiscard]] Conserved cell(int b, const CellIndex& i) const { return Eigen::Map<const Conserved>(m_u[local(b)].cell(i)); }
  /// Cells of the global grid.
  [[nodiscard]] Index total_cells() const {
    Index n = 0;
    for (const auto& g : m_grid.blocks) n += g.total_cells();
    return n;
  }
  /// Cells of this rank's blocks.
  [[nodiscard]] Index local_cells() const {
    Index n = 0;
    for (const auto& geo : m_geometry) n += total(geo.cells());
    return n;
  }

  // --- source term -----------------------------------------------------------------------------
  /// A fixed volume source S added to the residual: k = dQ/dt += S in every residual() call, so
  /// it enters every explicit and implicit iteration (the implicit left-hand side does not see
  /// it: S must not depend on the state). One field per local block (state()[l]'s block), n_vars
  /// per cell, per unit volume (the cell average of the source); ghosts are ignored. An empty
  /// State removes the source (residuals bit for bit as without one). Throws
  /// std::invalid_argument when the blocks, cells or variables do not match the local blocks.
  /// Used for manufactured solutions (tests/convergence/test_mms_steady.cpp).
  void set_source(State s) {
    if (!s.empty()) {
      require(s.size() == m_u.size(), "MultiBlockSolver::set_source: " + std::to_string(s.size()) +
                                          " fields for " + std::to_string(m_u.size()) + " local blocks");
      for (std::size_t l = 0; l < s.size(); ++l)
        require(s[l].cells() == m_u[l].cells() && s[l].n_vars() == n_vars,
                "MultiBlockSolver::set_source: the field of local block " + std::to_string(l) +
                    " does not match its cells or has not n_vars variables per cell");
    }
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
    m_halo(u, m_comm);
    const auto t1 = std::chrono::steady_clock::now();
    time::detail::ensure_layout(k, u);
    for_each_local_block([&](Index l) {
      const auto ls = std::size_t(l);
      const auto b = std::size_t(m_part.global_id(static_cast<int>(l)));
      apply_boundaries<D, S>(u[ls], m_geometry[ls], m_grid.sides[b], m_kernels, m_gas);
    });
    if constexpr (P::viscous) {
      // the viscous stencils read corner ghosts: the neighbours' (their side ghosts are final
      // now), then those between two physical sides
      m_halo(u, m_comm, true);
      for_each_local_block([&](Index l) {
        const auto ls = std::size_t(l);
        const auto b = std::size_t(m_part.global_id(static_cast<int>(l)));
        apply_boundary_corners<D, S>(u[ls], m_geometry[ls], m_grid.sides[b], m_kernels, m_gas);
      });
    }
    for_each_local_block([&](Index l) {
      const auto ls = std::size_t(l);
      Field& kb = k[ls];
      std::fill(kb.raw(), kb.raw() + kb.size(), 0.0);
      add_inviscid_residual<D>(u[ls], kb, m_geometry[ls], m_recon, m_flux, m_gas);
      if constexpr (P::turbulent) {
        add_turbulence(l, u[ls], kb);  // eddy viscosity first: the viscous fluxes need it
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
    std::vector<Real> block_min(m_u.size(), std::numeric_limits<Real>::infinity());
    for_each_local_block([&](Index l) {
      const auto ls = std::size_t(l);
      const auto& geo = m_geometry[ls];
      const Field& ub = m_u[ls];
      Real lo = std::numeric_limits<Real>::infinity();
      for_each_cell<D>(geo.cells(), [&](const CellIndex& i) {
        const auto w = m_gas.to_primitive(Conserved(Eigen::Map<const Conserved>(ub.cell(i))));
        const Real c = m_gas.sound_speed(w);
        Real lambda = 0;
        for (int d = 0; d < D; ++d) {
          CellIndex hi = i;
          hi[d] += 1;
          const Vector lv = 0.5 * (geo.face(d, i).normal + geo.face(d, hi).normal);
          const Real lt = 0.5 * (geo.face(d, i).lt + geo.face(d, hi).lt);
          lambda += std::abs(lt + lv.dot(w.u)) + c * lv.norm();
          if constexpr (P::viscous) {
            const auto& tr = m_physics.transport;
            const Real mu = tr.viscosity(tr.temperature(w.rho, w.p));
            lambda += 2.0 * std::max(4.0 / 3.0, m_gas.gamma() / tr.prandtl()) * mu / w.rho * lv.squaredNorm() /
                      geo.volume(i);
          }
        }
        const Real dt = cfl * geo.volume(i) / lambda;
        m_dt[ls].cell(i)[0] = dt;
        lo = std::min(lo, dt);
      });
      block_min[ls] = lo;
    });
    Real global = std::numeric_limits<Real>::infinity();
    for (Real x : block_min) global = std::min(global, x);
    global = parallel::allreduce_min(m_comm, global);
    if (!m_options.local_time_stepping)
      for (auto& f : m_dt) std::fill(f.raw(), f.raw() + f.size(), global);
    m_min_dt = global;
  }

  /// One explicit pseudo-time step with the local steps; returns the RMS density residual of
  /// the state at the start of the step (over all ranks). Throws NonPhysicalState (state
  /// restored) on failure, on every rank alike. Collective.
  Real pseudo_step() {
    update_time_steps();
    Real rms = 0;
    bool first = true;
    auto rhs = [&](State& u, State& k) {
      residual(u, k);
      if (first) {
        rms = density_rms(k);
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
  ResidualNorms implicit_pseudo_step(const ImplicitOptions& io) {
    io.validate();
    return implicit_iteration(io, io.cfl_at(m_iterations), false);
  }

  /// Starts the physical-time history at the current state (time 0, step 0): the next
  /// dual_time_step is a BDF1 step (no earlier level), the following ones BDF2 (eq. 40).
  void start_physical_time(Real t0 = 0) {
    m_qn = m_u;
    m_qnm1.clear();
    m_time = t0;
    m_steps = 0;
  }
  [[nodiscard]] Real physical_time() const { return m_time; }
  [[nodiscard]] Index physical_steps() const { return m_steps; }

  /// One physical step of size dt.dt by dual time stepping: inner implicit pseudo iterations of
  /// eq. 41 (BDF2 in physical time, BDF1 for the first step after start_physical_time or when
  /// dt.bdf2 is off) until the criterion of dt holds or dt.max_inner is reached (then the report
  /// says not converged: the caller warns). The pseudo CFL ramps from io.cfl_start within each
  /// step. Collective. The same as begin_physical_step, inner_iteration until the criterion,
  /// end_physical_step: a coupled solver (coupling/) calls those itself.
  DualTimeReport dual_time_step(const DualTimeOptions& dto, const ImplicitOptions& io) {
    begin_physical_step(dto);
    io.validate();
    DualTimeReport rep;
    for (Index m = 0; m < dto.max_inner; ++m) {
      const ResidualNorms r = inner_iteration(io, m);
      rep.add(r);
      if (m + 1 >= dto.min_inner && dto.satisfied(rep.first_l2, r)) {
        rep.converged = true;
        break;
      }
    }
    end_physical_step();
    return rep;
  }

  /// Starts physical step n -> n+1 of size dto.dt (BDF2 when dto.bdf2 and an earlier level
  /// exists, else BDF1); then inner_iteration() as often as the caller's criterion needs and
  /// end_physical_step(). Nothing moves in between but the state (and the grid, set_motion).
  void begin_physical_step(const DualTimeOptions& dto) {
    dto.validate();
    if (m_qn.empty()) start_physical_time();
    m_bdf = dto.bdf2 && !m_qnm1.empty() ? std::array<Real, 3>{1.5, 2.0, 0.5} : std::array<Real, 3>{1.0, 1.0, 0.0};
    m_physical_dt = dto.dt;
    m_in_step = true;
  }
  /// Inner iteration m (from 0) of the current physical step: one implicit pseudo iteration of
  /// eq. 41 at the pseudo CFL io.cfl_at(m); returns the norms of its right-hand side before the
  /// update. Throws NonPhysicalState (state restored). Collective.
  ResidualNorms inner_iteration(const ImplicitOptions& io, Index m) {
    require(m_in_step, "MultiBlockSolver::inner_iteration: call begin_physical_step first");
    return implicit_iteration(io, io.cfl_at(m), true);
  }
  /// Gives up the current physical step: the state goes back to level n (which a step never
  /// changes), so the step can be begun again (e.g. at a lower pseudo CFL after NonPhysicalState).
  void abandon_physical_step() {
    require(m_in_step && !m_qn.empty(), "MultiBlockSolver::abandon_physical_step: no physical step begun");
    m_u = m_qn;
    m_in_step = false;
  }
  /// Ends the current physical step: the state becomes level n+1, the time advances.
  void end_physical_step() {
    require(m_in_step, "MultiBlockSolver::end_physical_step: no physical step begun");
    m_qnm1 = std::move(m_qn);
    m_qn = m_u;
    m_time += m_physical_dt;
    ++m_steps;
    m_in_step = false;
  }

  /// Everything the physical-time history depends on, for checkpoints: a solver restored from it
  /// (same grid, options, motion) continues bit for bit as the one it was taken from.
  struct TimeLevels {
    State u, qn, qnm1;  ///< ghosts included (they are refilled before use)
    Real time = 0;
    Index steps = 0, iterations = 0;
  };
  [[nodiscard]] TimeLevels time_levels() const {
    require(!m_in_step, "MultiBlockSolver::time_levels: inside a physical step");
    return TimeLevels{m_u, m_qn, m_qnm1, m_time, m_steps, m_iterations};
  }
  void restore(TimeLevels t) {
    auto same_shape = [&](const State& x, bool may_be_empty) {
      if (may_be_empty && x.empty()) return true;
      if (x.size() != m_u.size()) return false;
      for (std::size_t l = 0; l < x.size(); ++l)
        if (x[l].size() != m_u[l].size() || x[l].cells() != m_u[l].cells()) return false;
      return true;
    };
    require(same_shape(t.u, false) && same_shape(t.qn, true) && same_shape(t.qnm1, true),
            "MultiBlockSolver::restore: the time levels do not match this solver's blocks");
    m_u = std::move(t.u);
    m_qn = std::move(t.qn);
    m_qnm1 = std::move(t.qnm1);
    m_time = t.time;
    m_steps = t.steps;
    m_iterations = t.iterations;
    m_in_step = false;
  }

  // --- moving grid ------------------------------------------------------------------------------
  /// Places the whole grid rigidly (mesh/rigid_motion.hpp, relative to the grid the solver was
  /// built with) and gives its faces the grid speeds of the motion: face vectors, centroids and
  /// the viscous metrics rotate, volumes and wall distances stay. Call it between iterations; a
  /// fully coupled run calls it after every structural update (coupling/).
  void set_motion(const mesh::RigidMotion<D>& m) {
    m_motion = m;
    for_each_local_block([&](Index l) {
      m_geometry[std::size_t(l)].move(m);
      if constexpr (P::viscous) m_viscous.metrics[std::size_t(l)].rotate(m.rotation);
    });
  }
  [[nodiscard]] const mesh::RigidMotion<D>& motion() const { return m_motion; }

  [[nodiscard]] Index iterations() const { return m_iterations; }
  [[nodiscard]] Real min_time_step() const { return m_min_dt; }

  // --- forces and surface data ------------------------------------------------------------------
  /// Wall faces of every block side of kind slip_wall or no_slip_wall (2D), pressure taken in
  /// the first cell (first-order extrapolation to the wall). Collective: every rank gets the
  /// whole surface, in global block order, the same values as one process would get.
  [[nodiscard]] std::vector<SurfacePoint> surface() const {
    static_assert(D == 2, "surface(): 2D for now");
    constexpr int fields = 12;  // x, y, nx, ny, area, p, cp, block, index, tau_x, tau_y, cf
    std::vector<Real> mine;
    const Real q_inf = 0.5 * m_free_stream.rho * m_free_stream.u.squaredNorm();
    for (int l = 0; l < local_blocks(); ++l) {
      const int b = m_part.global_id(l);
      const auto& geo = m_geometry[std::size_t(l)];
      for (int a = 0; a < D; ++a)
        for (mesh::Side s : {mesh::Side::low, mesh::Side::high}) {
          if (!is_wall(m_grid.sides[std::size_t(b)](a, s).kind)) continue;
          const int t = 1 - a;
          for (Index k = 0; k < geo.cells()[t]; ++k) {
            CellIndex c{}, f{};
            c[t] = f[t] = k;
            c[a] = s == mesh::Side::low ? 0 : geo.cells()[a] - 1;
            f[a] = s == mesh::Side::low ? 0 : geo.cells()[a];
            const auto& face = geo.face(a, f);
            const Vector xm = geo.face_centre(a, f);
            const Real sign = s == mesh::Side::low ? 1.0 : -1.0;  // into the fluid
            const Real area = face.area();
            const auto w = m_gas.to_primitive(cell(b, c));
            const Real p = w.p;
            const Vector nh = sign * face.normal / area;
            Vector tau = Vector::Zero();
            Real cf = 0;
            if constexpr (P::viscous) {
              if (m_grid.sides[std::size_t(b)](a, s).kind == mesh::SideKind::no_slip_wall) {
                const auto& tr = m_physics.transport;
                const Real mu = tr.viscosity(tr.temperature(w.rho, w.p));
                const Real dist = (geo.centroid(c) - xm).dot(nh);
                const Vector uw = geo.face_velocity(a, f);
                Vector ut = w.u - uw;
                ut -= ut.dot(nh) * nh;
                tau = mu * ut / dist / q_inf;
                const Vector e = m_free_stream.u.normalized();
                cf = (ut.dot(e) >= 0 ? 1.0 : -1.0) * tau.norm();
              }
            }
            const Real row[fields] = {xm[0], xm[1], nh[0], nh[1], area, p, (p - m_free_stream.p) / q_inf, Real(b),
                                      Real(k), tau[0], tau[1], cf};
            mine.insert(mine.end(), row, row + fields);
          }
        }
    }
    std::vector<int> per_block(std::size_t(blocks()), 0);
    for (int b = 0; b < blocks(); ++b) per_block[std::size_t(b)] = fields * static_cast<int>(wall_faces(b));
    const std::vector<Real> all = gather_by_block(mine, per_block);
    std::vector<SurfacePoint> out(all.size() / fields);
    for (std::size_t m = 0; m < out.size(); ++m) {
      const Real* r = all.data() + m * fields;
      out[m] = SurfacePoint{r[0], r[1], r[2], r[3], r[4], r[5], r[6], static_cast<int>(r[7]), static_cast<Index>(r[8]),
                            r[9], r[10], r[11]};
    }
    return out;
  }

  /// Pressure (and, viscous, shear) force and moment on the walls; moment about (x_ref, y_ref), nose-up positive;
  /// lift and drag relative to the free-stream direction. Collective; the same on every rank.
  [[nodiscard]] ForceCoefficients forces(Real chord = 1, Real x_ref = 0.25, Real y_ref = 0) const {
    ForceCoefficients c;
    const Real q_inf = 0.5 * m_free_stream.rho * m_free_stream.u.squaredNorm();
    Real mz = 0;
    for (const auto& p : surface()) {
      // the fluid pushes on the body against the normal that points into the fluid
      // pressure pushes against the normal; the shear (over q_inf) drags along the flow
      const Real fx = -(p.p - m_free_stream.p) * p.nx * p.area + q_inf * p.tau_x * p.area,
                 fy = -(p.p - m_free_stream.p) * p.ny * p.area + q_inf * p.tau_y * p.area;
      c.cx += fx;
      c.cy += fy;
      mz += (p.x - x_ref) * fy - (p.y - y_ref) * fx;
    }
    c.cx /= q_inf * chord;
    c.cy /= q_inf * chord;
    const Real alpha = std::atan2(m_free_stream.u[1], m_free_stream.u[0]);
    c.cd = c.cx * std::cos(alpha) + c.cy * std::sin(alpha);
    c.cl = -c.cx * std::sin(alpha) + c.cy * std::cos(alpha);
    c.cm = -mz / (q_inf * chord * chord);  // counter-clockwise z-moment is nose-down
    return c;
  }

 private:
  /// Calls f(l) for every local block l. With OpenMP, the blocks go to the threads when there are
  /// at least as many of them as threads, and each block's own line loops then run serially in
  /// its thread (parallel::for_each_index does not nest); with fewer blocks than threads the
  /// blocks run one after another, each with its line loops on all threads. Either way every
  /// value is computed by the same operations, so the thread count never changes a result.
  template <class Fn>
  void for_each_local_block(Fn&& f) const {
    const Index n = local_blocks();
    if (n > 1 && n >= parallel::max_threads())
      parallel::for_each_index(n, f);
    else
      for (Index l = 0; l < n; ++l) f(l);
  }

  static Index total(const CellIndex& n) {
    Index p = 1;
    for (int d = 0; d < D; ++d) p *= n[d];
    return p;
  }
  static bool is_wall(mesh::SideKind k) { return k == mesh::SideKind::slip_wall || k == mesh::SideKind::no_slip_wall; }

  /// Wall faces of block b (2D: the cells along each wall side).
  Index wall_faces(int b) const {
    Index n = 0;
    for (int a = 0; a < D; ++a)
      for (mesh::Side s : {mesh::Side::low, mesh::Side::high})
        if (is_wall(m_grid.sides[std::size_t(b)](a, s).kind)) n += m_grid.blocks[std::size_t(b)].cells(1 - a);
    return n;
  }

  std::size_t local(int b) const {
    require(b >= 0 && b < blocks() && m_part.owns(b),
            "MultiBlockSolver: block " + std::to_string(b) + " is not held by rank " + std::to_string(m_comm.rank()));
    return std::size_t(m_part.local_index(b));
  }

  /// Every rank's per-block data, in global block order on every rank: `mine` holds this rank's
  /// blocks one after another (ascending ids), per_block[b] Reals for block b (known everywhere).
  /// Values are copied, not combined, so they arrive bit for bit. Collective.
  std::vector<Real> gather_by_block(std::span<const Real> mine, const std::vector<int>& per_block) const {
    std::vector<int> counts(std::size_t(m_comm.size()), 0);
    for (int b = 0; b < blocks(); ++b) counts[std::size_t(m_part.owner(b))] += per_block[std::size_t(b)];
    std::vector<int> offset(counts.size(), 0);
    std::size_t total_count = 0;
    for (std::size_t r = 0; r < counts.size(); ++r) {
      offset[r] = static_cast<int>(total_count);
      total_count += std::size_t(counts[r]);
    }
    std::vector<Real> all(total_count), out;
    out.reserve(total_count);
    m_comm.allgatherv(mine, all, counts);
    // each rank's piece lists its blocks in ascending order, so walking the blocks in order
    // consumes every piece front to back
    for (int b = 0; b < blocks(); ++b) {
      int& at = offset[std::size_t(m_part.owner(b))];
      out.insert(out.end(), all.begin() + at, all.begin() + at + per_block[std::size_t(b)]);
      at += per_block[std::size_t(b)];
    }
    return out;
  }

  /// Metrics of the local blocks. A folded block throws on its owner only, so the ranks agree on
  /// the first failing block and all rebuild it to throw the same error as one process would.
  void build_geometry() {
    int first_bad = blocks();
    for (int l = 0; l < local_blocks(); ++l) {
      const int b = m_part.global_id(l);
      try {
        m_geometry.emplace_back(m_grid.blocks[std::size_t(b)]);
      } catch (const std::exception&) {
        first_bad = b;
        break;
      }
    }
    const Real bad = parallel::allreduce_min(m_comm, Real(first_bad));
    if (bad < Real(blocks())) {
      const mesh::CurvilinearGeometry<D> again(m_grid.blocks[std::size_t(bad)]);  // throws
      throw std::logic_error("MultiBlockSolver: block " + std::to_string(int(bad)) + " failed on its owner only");
    }
  }

  /// RMS of the density residual over all cells of all ranks: per-block sums in cell order, then
  /// the sum over blocks in global block order, so the number is the same for any partition
  /// and thread count.
  Real density_rms(const State& k) const {
    std::vector<Real> sums(k.size(), 0.0);
    for_each_local_block([&](Index l) {
      Real s = 0;
      const Field& kb = k[std::size_t(l)];
      for_each_cell<D>(kb.cells(), [&](const CellIndex& i) {
        const Real r = kb.cell(i)[0];
        s += r * r;
      });
      sums[std::size_t(l)] = s;
    });
    const std::vector<Real> all = gather_by_block(sums, std::vector<int>(std::size_t(blocks()), 1));
    Real s = 0;
    for (Real x : all) s += x;
    return std::sqrt(s / static_cast<Real>(total_cells()));
  }

  /// Throws NonPhysicalState for the first non-physical cell in global block order (cell order
  /// within the block), on every rank with the same message.
  void check_physical() const {
    constexpr int fields = 2 * D + 3;  // flag, cell index, rho, p, centroid
    std::vector<Real> mine(m_u.size() * fields, 0.0);
    for_each_local_block([&](Index l) {
      const Field& ub = m_u[std::size_t(l)];
      Real* row = mine.data() + l * fields;
      for_each_cell<D>(ub.cells(), [&](const CellIndex& i) {
        if (row[0] != 0) return;
        const auto w = m_gas.to_primitive(Conserved(Eigen::Map<const Conserved>(ub.cell(i))));
        if (m_gas.is_physical(w)) return;
        row[0] = 1;
        const Vector x = m_geometry[std::size_t(l)].centroid(i);
        for (int d = 0; d < D; ++d) {
          row[1 + d] = Real(i[d]);
          row[D + 3 + d] = x[d];
        }
        row[D + 1] = w.rho;
        row[D + 2] = w.p;
      });
    });
    const std::vector<Real> all = gather_by_block(mine, std::vector<int>(std::size_t(blocks()), fields));
    for (int b = 0; b < blocks(); ++b) {
      const Real* row = all.data() + std::size_t(b) * fields;
      if (row[0] == 0) continue;
      CellIndex where{};
      for (int d = 0; d < D; ++d) where[d] = static_cast<Index>(row[1 + d]);
      const Real rho = row[D + 1], p = row[D + 2];
      std::ostringstream os;
      os.precision(10);
      os << "non-physical state in block " << b << ", cell (";
      for (int d = 0; d < D; ++d) os << (d ? ", " : "") << where[d];
      os << ") at x = (";
      for (int d = 0; d < D; ++d) os << (d ? ", " : "") << row[D + 3 + d];
      os << "), pseudo iteration " << m_iterations + 1 << ": density = " << rho << ", pressure = " << p
         << "; the state of the previous iteration is kept";
      std::vector<Index> idx{b};
      idx.insert(idx.end(), where.begin(), where.end());
      throw NonPhysicalState(os.str(), idx, static_cast<Real>(m_iterations + 1), static_cast<Real>(m_iterations), rho,
                             p);
    }
  }

  /// One implicit pseudo iteration (see implicit_pseudo_step); with `unsteady`, the BDF term of
  /// m_bdf and m_physical_dt against m_qn, m_qnm1 (eq. 41).
  ResidualNorms implicit_iteration(const ImplicitOptions& io, Real cfl, bool unsteady) {
    residual(m_u, m_k);  // also fills every ghost of m_u
    update_time_steps(cfl);
    const Index nl = local_blocks();
    if (m_rhs.size() != std::size_t(nl)) {
      m_rhs.clear();
      m_diag.clear();
      m_dq.clear();
      m_radii.clear();
      m_lgs.assign(std::size_t(nl), LineGaussSeidel<D, gas_type>{});
      for (const auto& geo : m_geometry) {
        m_rhs.emplace_back(geo.cells(), 0, n_vars);
        m_diag.emplace_back(geo.cells(), 0, n_vars);
        m_dq.emplace_back(geo.cells(), ghosts, n_vars);
        m_radii.emplace_back(geo.cells());
      }
    }
    const Real a0 = m_bdf[0], a1 = m_bdf[1], a2 = m_bdf[2], idt = unsteady ? 1.0 / m_physical_dt : 0.0;
    std::vector<Real> sums(std::size_t(nl), 0.0), maxes(std::size_t(nl), 0.0);
    for_each_local_block([&](Index l) {
      const auto ls = std::size_t(l);
      const auto& geo = m_geometry[ls];
      auto& r = m_radii[ls];
      r.fill(0.0);
      if (!io.roe_lhs) add_inviscid_face_radii<D>(m_u[ls], geo, m_gas, io.jacobian_scale, r);
      m_lgs[ls].roe = io.roe_lhs;
      m_lgs[ls].delta = io.entropy_fix;
      m_lgs[ls].cache = io.cache_lines;
      if constexpr (P::viscous) add_viscous_face_radii(l, r);
      m_lgs[ls].prepare(m_u[ls], geo, r, m_gas);  // the faces' dissipation blocks, once for all sweeps
      Real s = 0, mx = 0;
      for_each_cell<D>(geo.cells(), [&](const CellIndex& i) {
        const Real v = geo.volume(i);
        const Real* k = m_k[ls].cell(i);
        const Real* q = m_u[ls].cell(i);
        Real* b = m_rhs[ls].cell(i);
        Real* d = m_diag[ls].cell(i);
        const Real dtau = m_dt[ls].cell(i)[0];
        for (int c = 0; c < n_vars; ++c) {
          Real rhs = k[c];
          if (unsteady) {
            const Real qnm1 = a2 != 0 ? m_qnm1[ls].cell(i)[c] : 0.0;
            rhs -= (a0 * q[c] - a1 * m_qn[ls].cell(i)[c] + a2 * qnm1) * idt;
          }
          b[c] = v * rhs;
          d[c] = v * (1.0 / dtau + a0 * idt);
        }
        if constexpr (P::turbulent) d[D + 2] -= v * m_viscous.source_jacobian[ls].cell(i)[0];
        const Real rho_rhs = b[0] / v;
        s += rho_rhs * rho_rhs;
        mx = std::max(mx, std::abs(rho_rhs));
      });
      sums[ls] = s;
      maxes[ls] = mx;
      Field& dq = m_dq[ls];
      std::fill(dq.raw(), dq.raw() + dq.size(), 0.0);
      update_boundary_jacobians(l);
    });
    ResidualNorms norms;
    {
      const std::vector<Real> all = gather_by_block(sums, std::vector<int>(std::size_t(blocks()), 1));
      Real s = 0;
      for (Real x : all) s += x;
      norms.l2 = std::sqrt(s / static_cast<Real>(total_cells()));
      Real mx = 0;
      for (Real x : maxes) mx = std::max(mx, x);
      norms.max = -parallel::allreduce_min(m_comm, -mx);
    }
    for (int sweep = 0; sweep < io.sweeps; ++sweep)
      for (bool forward : {true, false}) {
        m_halo(m_dq, m_comm);  // the neighbours' latest dQ; physical ghosts stay zero
        for_each_local_block([&](Index l) {
          const auto ls = std::size_t(l);
          const auto& jac = m_bc_jac[ls];
          const auto n = m_geometry[ls].cells();
          auto ghost_jacobian = [&](const CellIndex& c, int a, bool high) -> const Block* {
            const auto& side = jac[std::size_t(a)][high ? 1 : 0];
            return side.empty() ? nullptr : &side[side_index(n, a, c)];
          };
          m_lgs[ls].sweep(m_u[ls], m_geometry[ls], m_gas, m_diag[ls], m_rhs[ls], m_dq[ls], io.line_axis, forward,
                          ghost_jacobian);
        });
      }
    m_last_good = m_u;
    for_each_local_block([&](Index l) {
      const auto ls = std::size_t(l);
      for_each_cell<D>(m_geometry[ls].cells(), [&](const CellIndex& i) {
        Real* q = m_u[ls].cell(i);
        const Real* dq = m_dq[ls].cell(i);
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
      throw;
    }
    ++m_iterations;
  }

  using Block = Eigen::Matrix<Real, n_vars, n_vars>;

  /// Viscous operator data of the local blocks (empty for Euler).
  template <class Q, bool = Q::viscous>
  struct ViscousData {};
  template <class Q, bool = Q::turbulent>
  struct DiffusionOf {
    using type = viscous::NoScalarDiffusion;
  };
  template <class Q>
  struct DiffusionOf<Q, true> {
    using type = ModelDiffusion<typename Q::model_type>;
  };
  template <class Q>
  struct ViscousData<Q, true> {
    using Scheme = typename Q::scheme_type;
    using Diffusion = typename DiffusionOf<Q>::type;
    std::vector<Field> centres;  ///< cell-centre coordinates, ghosts and corners included
    std::vector<viscous::ViscousMetrics<D, Scheme>> metrics;
    std::vector<viscous::ViscousResidual<D, Scheme, gas_type, typename Q::law_type, Diffusion>> ops;
    // turbulence (RANS only)
    std::vector<Field> mu_t;            ///< eddy viscosity (units of mu_inf), ghosts included
    std::vector<Field> prim;            ///< u_1..u_D, rho, phi_1..phi_S, p per cell, ghosts included
    std::vector<Field> source_jacobian; ///< d(source of rho phi_0)/d(rho phi_0) <= 0 per cell
    std::vector<std::vector<Real>> wall_distance;  ///< per interior cell, in cell order
  };

  /// Cell centres with ghosts: the centroids inside, the neighbours' across interfaces (the same
  /// halo exchange as the state, corners included), the mirror images in the boundary face's
  /// line (plane) across physical sides; then the high-order viscous metrics from them.
  void build_viscous()
    requires P::viscous
  {
    static_assert(viscous::ghost_layers<typename P::scheme_type> <= ghosts,
                  "MultiBlockSolver: the viscous scheme needs more ghost layers than the reconstruction");
    auto& c = m_viscous.centres;
    for (const auto& geo : m_geometry) {
      c.emplace_back(geo.cells(), ghosts, D);
      for_each_cell<D>(geo.cells(), [&](const CellIndex& i) { Eigen::Map<Vector>(c.back().cell(i)) = geo.centroid(i); });
    }
    auto reflect_sides = [&](bool corners) {
      for (int l = 0; l < local_blocks(); ++l) {
        const auto ls = std::size_t(l);
        const int b = m_part.global_id(l);
        const auto& sides = m_grid.sides[std::size_t(b)];
        Field& x = c[ls];
        for (int a = 0; a < D; ++a)
          for (mesh::Side s : {mesh::Side::low, mesh::Side::high}) {
            if (sides(a, s).is_interface()) continue;
            detail::for_each_side_cell<D>(x, a, s, corners, [&](const CellIndex& i, Index m) {
              CellIndex mirror = i, node = i;
              bool corner = false, mine = true;
              for (int t = 0; t < D; ++t) {
                if (t == a) continue;
                const bool lo = i[t] < 0, hi = i[t] >= x.cells(t);
                if (!lo && !hi) continue;
                corner = true;
                if (sides(t, lo ? mesh::Side::low : mesh::Side::high).is_interface() || t > a) mine = false;
                node[t] = lo ? 0 : x.cells(t) - 1;
              }
              if (corners != corner || !mine) return;
              const bool low = s == mesh::Side::low;
              mirror[a] = low ? m - 1 : x.cells(a) - m;
              node[a] = low ? 0 : x.cells(a);
              // the boundary face through its nodes' mean, normal from the metrics
              const Vector xf = m_geometry[ls].face_centre(a, node);
              const Vector nf = m_geometry[ls].face(a, node).normal.normalized();
              const Vector xm = Eigen::Map<const Vector>(x.cell(mirror));
              Eigen::Map<Vector>(x.cell(i)) = xm - 2.0 * (xm - xf).dot(nf) * nf;
            });
          }
      }
    };
    m_halo(c, m_comm);
    reflect_sides(false);
    m_halo(c, m_comm, true);
    reflect_sides(true);
    for (std::size_t l = 0; l < c.size(); ++l) {
      m_viscous.metrics.emplace_back(c[l]);
      if constexpr (P::turbulent)
        m_viscous.ops.emplace_back(m_physics.scheme, m_gas, m_physics.transport,
                                   ModelDiffusion<typename P::model_type>{m_physics.model});
      else
        m_viscous.ops.emplace_back(m_physics.scheme, m_gas, m_physics.transport);
    }
    if constexpr (P::turbulent) {
      static_assert(S == P::model_type::n_scalars, "MultiBlockSolver: the gas must carry the model's scalars");
      // exact distance to the no-slip walls of the whole (global) grid
      const mesh::WallDistance<D> walls(mesh::wall_elements<D>(m_grid));
      for (std::size_t l = 0; l < c.size(); ++l) {
        const auto& geo = m_geometry[l];
        m_viscous.mu_t.emplace_back(geo.cells(), ghosts, 1);
        m_viscous.prim.emplace_back(geo.cells(), ghosts, D + 2 + S);
        m_viscous.source_jacobian.emplace_back(geo.cells(), 0, 1);
        std::vector<Vector> pts;
        for_each_cell<D>(geo.cells(), [&](const CellIndex& i) { pts.push_back(geo.centroid(i)); });
        m_viscous.wall_distance.push_back(walls.distances(pts));
      }
    }
  }

  /// RANS: the eddy viscosity of every cell of local block l (ghosts included), then the model's
  /// source terms added to k (gradients by Green–Gauss on the finite-volume faces) and their
  /// linearisation stored for the implicit diagonal.
  void add_turbulence(Index l, const Field& u, Field& k)
    requires P::turbulent
  {
    const auto ls = std::size_t(l);
    const auto& geo = m_geometry[ls];
    const auto& tr = m_physics.transport;
    const auto& model = m_physics.model;
    using Scalars = Eigen::Matrix<Real, S, 1>;
    Field& mut = m_viscous.mu_t[ls];
    Field& pw = m_viscous.prim[ls];
    constexpr int NQ = D + 1 + S;  // u_1..u_D, rho, phi_1..phi_S (then p)
    using Prim = Eigen::Matrix<Real, NQ, 1>;
    // primitive variables and eddy viscosity of every cell once (ghosts included)
    std::array<Index, D> box = geo.cells();
    for (int d = 0; d < D; ++d) box[d] += 2 * ghosts;
    for_each_index_in_box<D>(box, [&](CellIndex c) {
      for (int d = 0; d < D; ++d) c[d] -= ghosts;
      const Real* q = u.cell(c);
      Real* o = pw.cell(c);
      Real v = 0;
      if (q[0] > 0) {
        const auto w = m_gas.to_primitive(Conserved(Eigen::Map<const Conserved>(q)));
        for (int d = 0; d < D; ++d) o[d] = w.u[d];
        o[D] = w.rho;
        for (int j = 0; j < S; ++j) o[D + 1 + j] = w.phi[j];
        o[NQ] = w.p;
        if (m_gas.is_physical(w)) {
          const Real nu = tr.viscosity(tr.temperature(w.rho, w.p)) * tr.reynolds() / w.rho;
          v = model.eddy_viscosity(w.rho, Scalars(w.phi), nu);
        }
      } else {
        std::fill(o, o + NQ + 1, 0.0);
      }
      mut.cell(c)[0] = v;
    });
    auto prim = [&](const CellIndex& c) { return Prim(Eigen::Map<const Prim>(pw.cell(c))); };
    const auto& dist = m_viscous.wall_distance[ls];
    std::size_t n = 0;
    for_each_cell<D>(geo.cells(), [&](const CellIndex& c) {
      const Prim pc = prim(c);
      Eigen::Matrix<Real, D, NQ> grad = Eigen::Matrix<Real, D, NQ>::Zero();  // column: gradient
      for (int a = 0; a < D; ++a)
        for (int side = 0; side < 2; ++side) {
          CellIndex nb = c, f = c;
          nb[a] += side ? 1 : -1;
          f[a] += side;
          const Vector nout = (side ? 1.0 : -1.0) * geo.face(a, f).normal;
          grad += nout * (0.5 * (pc + prim(nb))).transpose();
        }
      grad /= geo.volume(c);
      Real vort = 0;
      if constexpr (D == 2) {
        vort = std::abs(grad(0, 1) - grad(1, 0));
      } else {
        const Vector curl(grad(1, 2) - grad(2, 1), grad(2, 0) - grad(0, 2), grad(0, 1) - grad(1, 0));
        vort = curl.norm();
      }
      const Real rho = pc[D], p = pw.cell(c)[NQ];
      turbulence::CellState<D, S> cs;
      cs.rho = rho;
      cs.nu = tr.viscosity(tr.temperature(rho, p)) * tr.reynolds() / rho;
      cs.wall_distance = dist[n++];
      cs.vorticity = vort;
      for (int j = 0; j < S; ++j) {
        cs.phi[j] = pc[D + 1 + j];
        cs.grad_phi.col(j) = grad.col(D + 1 + j);
      }
      cs.grad_rho = grad.col(D);
      const Scalars src = model.source(cs, tr.reynolds());
      const Scalars jac = model.source_jacobian(cs, tr.reynolds());
      Real* kc = k.cell(c);
      for (int j = 0; j < S; ++j) kc[D + 2 + j] += src[j];
      m_viscous.source_jacobian[ls].cell(c)[0] = jac[0];
    });
  }

  /// Viscous part of the implicit face coefficients: r_f += 2 nu_f with the viscous spectral
  /// radius nu_f = max(4/3, gamma/Pr) (mu/Re) / rho |l|^2 / V at the face's mean state and mean
  /// volume (the interior cell's at the block sides).
  void add_viscous_face_radii(Index l, FaceScalars<D>& r) const
    requires P::viscous
  {
    const auto ls = std::size_t(l);
    const auto& geo = m_geometry[ls];
    const Field& u = m_u[ls];
    const auto& tr = m_physics.transport;
    const Real factor = std::max(4.0 / 3.0, m_gas.gamma() / tr.prandtl());
    for (int d = 0; d < D; ++d)
      for_each_index_in_box<D>(r.shape(d), [&](const CellIndex& f) {
        CellIndex lo = f;
        lo[d] -= 1;
        const Conserved qm = 0.5 * (Eigen::Map<const Conserved>(u.cell(lo)) + Eigen::Map<const Conserved>(u.cell(f)));
        const auto w = m_gas.to_primitive(qm);
        Real mu = tr.viscosity(tr.temperature(w.rho, w.p));
        if constexpr (P::turbulent)
          mu += tr.eddy_viscosity(0.5 * (m_viscous.mu_t[ls].cell(lo)[0] + m_viscous.mu_t[ls].cell(f)[0]));
        Real v = 0;
        int nv = 0;
        if (f[d] > 0) {
          v += geo.volume(lo);
          ++nv;
        }
        if (f[d] < geo.cells()[d]) {
          v += geo.volume(f);
          ++nv;
        }
        v /= nv;
        r(d, f) += 2.0 * factor * mu / w.rho * geo.face(d, f).normal.squaredNorm() / v;
      });
  }

  /// Row-major index of cell c among the cells of a side of axis a (c[a] ignored).
  static std::size_t side_index(const CellIndex& n, int a, const CellIndex& c) {
    Index o = 0;
    for (int t = 0; t < D; ++t)
      if (t != a) o = o * n[t] + c[t];
    return std::size_t(o);
  }

  /// Linearised boundary conditions of local block l (boundary_ghost_jacobian for every cell next
  /// to a physical side); interface sides get none (their ghosts are the halo).
  void update_boundary_jacobians(Index l) {
    const auto ls = std::size_t(l);
    if (m_bc_jac.size() != m_u.size()) m_bc_jac.resize(m_u.size());
    const auto& geo = m_geometry[ls];
    const auto n = geo.cells();
    const auto& sides = m_grid.sides[std::size_t(m_part.global_id(static_cast<int>(l)))];
    for (int a = 0; a < D; ++a)
      for (mesh::Side s : {mesh::Side::low, mesh::Side::high}) {
        auto& out = m_bc_jac[ls][std::size_t(a)][static_cast<std::size_t>(s)];
        const mesh::SideSpec& sp = sides(a, s);
        if (sp.is_interface()) {
          out.clear();
          continue;
        }
        CellIndex ext = n;
        ext[a] = 1;
        Index count = 1;
        for (int t = 0; t < D; ++t) count *= ext[t];
        out.resize(std::size_t(count));
        for_each_cell<D>(ext, [&](CellIndex c) {
          c[a] = s == mesh::Side::low ? 0 : n[a] - 1;
          // the far field's ghost switches its donor where the normal velocity changes sign (flow
          // along the boundary): its linearisation is left out there (dQ_ghost = 0, the far field
          // lagged), which keeps the iteration robust at large CFL
          out[side_index(n, a, c)] =
              sp.kind == mesh::SideKind::far_field
                  ? Block::Zero()
                  : boundary_ghost_jacobian<D, S>(m_u[ls], geo, sp.kind, a, s, c, m_kernels, m_gas);
        });
      }
  }

  mesh::MultiBlockGrid<D> m_grid;
  std::vector<mesh::CurvilinearGeometry<D>> m_geometry;  ///< local blocks
  gas_type m_gas;
  [[no_unique_address]] R m_recon;
  [[no_unique_address]] F m_flux;
  [[no_unique_address]] T m_scheme;
  MultiBlockOptions m_options;
  Primitive m_free_stream;
  mutable C m_comm;  ///< collectives in const members (surface, forces)
  parallel::BlockPartition m_part;
  HaloExchange<D, C> m_halo;
  BoundaryKernels<D, S> m_kernels;
  State m_u, m_last_good;
  State m_source;  ///< set_source: per local block, per unit volume (empty: none)
  std::vector<Field> m_dt;
  std::array<State, 3> m_work;
  // implicit and dual-time state
  State m_k, m_rhs, m_diag, m_dq, m_qn, m_qnm1;
  std::vector<FaceScalars<D>> m_radii;
  std::vector<LineGaussSeidel<D, gas_type>> m_lgs;
  std::vector<std::array<std::array<std::vector<Block>, 2>, D>> m_bc_jac;  ///< [block][axis][side][cell]
  std::array<Real, 3> m_bdf{1.0, 1.0, 0.0};
  P m_physics;
  ViscousData<P> m_viscous;
  Real m_physical_dt = 1;
  bool m_in_step = false;
  mesh::RigidMotion<D> m_motion;
  Real m_time = 0;
  Index m_steps = 0;
  ResidualTimings m_timings;
  Index m_iterations = 0;
  Real m_min_dt = 0;
};

}  // namespace hilde::solver
