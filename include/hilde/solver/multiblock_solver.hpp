// Explicit finite-volume Euler solver on curvilinear multi-block grids: interface halos, physical
// boundary kernels, the generic residual loop on each block's metrics, and (for steady flow)
// local time stepping with an explicit scheme. Integrated wall forces and surface data.
// The implicit dual-time machinery of the RANS milestone plugs in at `pseudo_step`.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"
#include "hilde/flux/concepts.hpp"
#include "hilde/gas/ideal_gas.hpp"
#include "hilde/mesh/block_topology.hpp"
#include "hilde/mesh/metrics.hpp"
#include "hilde/parallel/for_each.hpp"
#include "hilde/reconstruction/concepts.hpp"
#include "hilde/solver/block_field.hpp"
#include "hilde/solver/curvilinear_boundary.hpp"
#include "hilde/solver/errors.hpp"
#include "hilde/solver/halo.hpp"
#include "hilde/solver/residual.hpp"
#include "hilde/time/concepts.hpp"
#include "hilde/time/ssp_rk3.hpp"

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
};

/// Explicit multi-block Euler solver (2D or 3D).
template <int D, reconstruction::Reconstruction R, class F, class T = time::SspRk3, int S = 0>
  requires flux::InviscidFlux<F, gas::IdealGas<D, S>> && time::TimeScheme<T>
class MultiBlockSolver {
 public:
  using gas_type = gas::IdealGas<D, S>;
  using Conserved = typename gas_type::Conserved;
  using Primitive = typename gas_type::Primitive;
  using Field = BlockField<D>;
  using State = std::vector<Field>;
  using CellIndex = std::array<Index, D>;
  using Vector = Eigen::Matrix<Real, D, 1>;
  static constexpr int ghosts = reconstruction::ghost_layers<R>;
  static constexpr int n_vars = gas_type::n_vars;

  MultiBlockSolver(mesh::MultiBlockGrid<D> grid, const Primitive& free_stream, gas_type gas = gas_type{}, R recon = R{},
                   F flux = F{}, MultiBlockOptions options = {}, T scheme = T{})
      : m_grid(std::move(grid)), m_gas(gas), m_recon(recon), m_flux(flux), m_scheme(scheme), m_options(options),
        m_free_stream(free_stream) {
    m_options.validate();
    m_grid.validate();
    require(m_gas.is_physical(free_stream), "MultiBlockSolver: the free stream must have positive density and pressure");
    m_kernels.far_field.free_stream = free_stream;
    for (int b = 0; b < m_grid.size(); ++b) {
      m_geometry.emplace_back(m_grid.blocks[static_cast<std::size_t>(b)]);
      for (int a = 0; a < D; ++a)
        require(m_geometry.back().cells()[a] >= ghosts,
                "MultiBlockSolver: block " + std::to_string(b) + " is thinner than the ghost layers along axis " +
                    std::to_string(a));
      m_u.emplace_back(m_geometry.back().cells(), ghosts, n_vars);
      m_dt.emplace_back(m_geometry.back().cells(), 0, 1);
    }
    set_uniform(free_stream);
  }

  // --- state ---------------------------------------------------------------------------------
  void set_uniform(const Primitive& w) {
    const Conserved q = m_gas.to_conserved(w);
    for (int b = 0; b < blocks(); ++b)
      for_each_cell<D>(m_geometry[std::size_t(b)].cells(),
                       [&](const CellIndex& i) { Eigen::Map<Conserved>(m_u[std::size_t(b)].cell(i)) = q; });
  }
  [[nodiscard]] int blocks() const { return m_grid.size(); }
  [[nodiscard]] const State& state() const { return m_u; }
  [[nodiscard]] State& state() { return m_u; }
  [[nodiscard]] const mesh::MultiBlockGrid<D>& grid() const { return m_grid; }
  [[nodiscard]] const mesh::CurvilinearGeometry<D>& geometry(int b) const { return m_geometry[std::size_t(b)]; }
  [[nodiscard]] const gas_type& gas() const { return m_gas; }
  [[nodiscard]] const Primitive& free_stream() const { return m_free_stream; }
  [[nodiscard]] Conserved cell(int b, const CellIndex& i) const {
    return Eigen::Map<const Conserved>(m_u[std::size_t(b)].cell(i));
  }
  [[nodiscard]] Index total_cells() const {
    Index n = 0;
    for (const auto& g : m_grid.blocks) n += g.total_cells();
    return n;
  }

  // --- residual -------------------------------------------------------------------------------
  /// Fills halos and boundary ghosts of u, then k = du/dt (inviscid), block by block.
  void residual(State& u, State& k) {
    exchange_halos<D>(u, m_grid);
    for (int b = 0; b < blocks(); ++b)
      apply_boundaries<D, S>(u[std::size_t(b)], m_geometry[std::size_t(b)], m_grid.sides[std::size_t(b)], m_kernels,
                             m_gas);
    time::detail::ensure_layout(k, u);
    for (int b = 0; b < blocks(); ++b) {
      Field& kb = k[std::size_t(b)];
      std::fill(kb.raw(), kb.raw() + kb.size(), 0.0);
      add_inviscid_residual<D>(u[std::size_t(b)], kb, m_geometry[std::size_t(b)], m_recon, m_flux, m_gas);
    }
  }

  /// Local stable step of every cell: dt_i = cfl V_i / sum_d (|U_d| + c |l_d|), l_d the mean face
  /// vector of the cell along d. Without local time stepping, all cells get the global minimum.
  void update_time_steps() {
    Real global = std::numeric_limits<Real>::infinity();
    for (int b = 0; b < blocks(); ++b) {
      const auto& geo = m_geometry[std::size_t(b)];
      for_each_cell<D>(geo.cells(), [&](const CellIndex& i) {
        const auto w = m_gas.to_primitive(cell(b, i));
        const Real c = m_gas.sound_speed(w);
        Real lambda = 0;
        for (int d = 0; d < D; ++d) {
          CellIndex hi = i;
          hi[d] += 1;
          const Vector l = 0.5 * (geo.face(d, i).normal + geo.face(d, hi).normal);
          const Real lt = 0.5 * (geo.face(d, i).lt + geo.face(d, hi).lt);
          lambda += std::abs(lt + l.dot(w.u)) + c * l.norm();
        }
        const Real dt = m_options.cfl * geo.volume(i) / lambda;
        m_dt[std::size_t(b)].cell(i)[0] = dt;
        global = std::min(global, dt);
      });
    }
    if (!m_options.local_time_stepping)
      for (auto& f : m_dt) std::fill(f.raw(), f.raw() + f.size(), global);
    m_min_dt = global;
  }

  /// One explicit pseudo-time step with the local steps; returns the RMS density residual of
  /// the state at the start of the step. Throws NonPhysicalState (state restored) on failure.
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
      for (int b = 0; b < blocks(); ++b) {
        Field& kb = k[std::size_t(b)];
        const Field& dt = m_dt[std::size_t(b)];
        for_each_cell<D>(m_geometry[std::size_t(b)].cells(), [&](const CellIndex& i) {
          Real* r = kb.cell(i);
          const Real s = dt.cell(i)[0];
          for (int v = 0; v < n_vars; ++v) r[v] *= s;
        });
      }
    };
    m_last_good = m_u;
    m_scheme.step(m_u, 1.0, rhs, m_work);  // pseudo time in units of the local step
    try {
      check_physical();
    } catch (...) {
      m_u = m_last_good;
      throw;
    }
    ++m_iterations;
    return rms;
  }

  [[nodiscard]] Index iterations() const { return m_iterations; }
  [[nodiscard]] Real min_time_step() const { return m_min_dt; }

  // --- forces and surface data ------------------------------------------------------------------
  /// Wall faces of every block side of kind slip_wall or no_slip_wall (2D), pressure taken in
  /// the first cell (first-order extrapolation to the wall).
  [[nodiscard]] std::vector<SurfacePoint> surface() const {
    static_assert(D == 2, "surface(): 2D for now");
    std::vector<SurfacePoint> out;
    const Real q_inf = 0.5 * m_free_stream.rho * m_free_stream.u.squaredNorm();
    for (int b = 0; b < blocks(); ++b) {
      const auto& geo = m_geometry[std::size_t(b)];
      const auto& g = m_grid.blocks[std::size_t(b)];
      for (int a = 0; a < D; ++a)
        for (mesh::Side s : {mesh::Side::low, mesh::Side::high}) {
          const auto kind = m_grid.sides[std::size_t(b)](a, s).kind;
          if (kind != mesh::SideKind::slip_wall && kind != mesh::SideKind::no_slip_wall) continue;
          const int t = 1 - a;
          for (Index k = 0; k < geo.cells()[t]; ++k) {
            CellIndex c{}, f{};
            c[t] = f[t] = k;
            c[a] = s == mesh::Side::low ? 0 : geo.cells()[a] - 1;
            f[a] = s == mesh::Side::low ? 0 : geo.cells()[a];
            const auto& face = geo.face(a, f);
            SurfacePoint p;
            CellIndex n0 = f, n1 = f;
            n1[t] += 1;
            const Vector xm = 0.5 * (g.node(n0) + g.node(n1));
            p.x = xm[0];
            p.y = xm[1];
            const Real sign = s == mesh::Side::low ? 1.0 : -1.0;  // into the fluid
            p.area = face.area();
            p.nx = sign * face.normal[0] / p.area;
            p.ny = sign * face.normal[1] / p.area;
            p.p = m_gas.to_primitive(cell(b, c)).p;
            p.cp = (p.p - m_free_stream.p) / q_inf;
            p.block = b;
            p.index = k;
            out.push_back(p);
          }
        }
    }
    return out;
  }

  /// Pressure force and moment on the walls; moment about (x_ref, y_ref), nose-up positive;
  /// lift and drag relative to the free-stream direction.
  [[nodiscard]] ForceCoefficients forces(Real chord = 1, Real x_ref = 0.25, Real y_ref = 0) const {
    ForceCoefficients c;
    const Real q_inf = 0.5 * m_free_stream.rho * m_free_stream.u.squaredNorm();
    Real mz = 0;
    for (const auto& p : surface()) {
      // the fluid pushes on the body against the normal that points into the fluid
      const Real fx = -(p.p - m_free_stream.p) * p.nx * p.area, fy = -(p.p - m_free_stream.p) * p.ny * p.area;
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
  Real density_rms(const State& k) const {
    Real s = 0;
    Index n = 0;
    for (int b = 0; b < blocks(); ++b)
      for_each_cell<D>(m_geometry[std::size_t(b)].cells(), [&](const CellIndex& i) {
        const Real r = k[std::size_t(b)].cell(i)[0];
        s += r * r;
        ++n;
      });
    return std::sqrt(s / static_cast<Real>(n));
  }

  void check_physical() const {
    for (int b = 0; b < blocks(); ++b) {
      bool bad = false;
      CellIndex where{};
      Primitive wb;
      for_each_cell<D>(m_geometry[std::size_t(b)].cells(), [&](const CellIndex& i) {
        if (bad) return;
        const auto w = m_gas.to_primitive(cell(b, i));
        if (!m_gas.is_physical(w)) {
          bad = true;
          where = i;
          wb = w;
        }
      });
      if (!bad) continue;
      std::ostringstream os;
      os.precision(10);
      os << "non-physical state in block " << b << ", cell (";
      for (int d = 0; d < D; ++d) os << (d ? ", " : "") << where[d];
      const Vector x = m_geometry[std::size_t(b)].centroid(where);
      os << ") at x = (";
      for (int d = 0; d < D; ++d) os << (d ? ", " : "") << x[d];
      os << "), pseudo iteration " << m_iterations + 1 << ": density = " << wb.rho << ", pressure = " << wb.p
         << "; the state of the previous iteration is kept";
      std::vector<Index> idx{b};
      idx.insert(idx.end(), where.begin(), where.end());
      throw NonPhysicalState(os.str(), idx, static_cast<Real>(m_iterations + 1), static_cast<Real>(m_iterations),
                             wb.rho, wb.p);
    }
  }

  mesh::MultiBlockGrid<D> m_grid;
  std::vector<mesh::CurvilinearGeometry<D>> m_geometry;
  gas_type m_gas;
  [[no_unique_address]] R m_recon;
  [[no_unique_address]] F m_flux;
  [[no_unique_address]] T m_scheme;
  MultiBlockOptions m_options;
  Primitive m_free_stream;
  BoundaryKernels<D, S> m_kernels;
  State m_u, m_last_good;
  std::vector<Field> m_dt;
  std::array<State, 3> m_work;
  Index m_iterations = 0;
  Real m_min_dt = 0;
};

}  // namespace hilde::solver
