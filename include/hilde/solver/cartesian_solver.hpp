// Explicit finite-volume solver of the Euler equations on one uniform Cartesian block (1D/2D/3D),
// composed from a reconstruction, an inviscid flux and an explicit time scheme. It reuses the
// generic residual loop (solver/residual.hpp) that the curvilinear solver uses too.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"
#include "hilde/flux/concepts.hpp"
#include "hilde/gas/ideal_gas.hpp"
#include "hilde/mesh/cartesian_grid.hpp"
#include "hilde/reconstruction/concepts.hpp"
#include "hilde/solver/block_field.hpp"
#include "hilde/solver/boundary.hpp"
#include "hilde/solver/errors.hpp"
#include "hilde/solver/residual.hpp"
#include "hilde/solver/residual_form.hpp"
#include "hilde/solver/residual_transverse.hpp"
#include "hilde/time/concepts.hpp"
#include "hilde/time/ssp_rk3.hpp"

namespace hilde::solver {

/// Options of the Cartesian solver.
struct CartesianOptions {
  Real cfl = 0.5;  ///< dt = cfl / max_i sum_d (|u_d| + c) / h_d
  void validate() const {
    require(std::isfinite(cfl) && cfl > 0, "CartesianOptions: CFL must be > 0, got " + std::to_string(cfl));
  }
};

/// Euler solver on one Cartesian block.
/// \tparam D space dimension
/// \tparam R reconstruction policy
/// \tparam F inviscid flux policy
/// \tparam T explicit time scheme
/// \tparam S number of passive transported scalars
/// \tparam Form residual form: DimensionByDimension (the paper's) or TransverseCorrected (2D)
template <int D, reconstruction::Reconstruction R, class F, class T = time::SspRk3, int S = 0,
          class Form = DimensionByDimension>
  requires flux::InviscidFlux<F, gas::IdealGas<D, S>> && time::TimeScheme<T>
class CartesianSolver {
 public:
  using gas_type = gas::IdealGas<D, S>;
  using reconstruction_type = R;
  using flux_type = F;
  using time_scheme_type = T;
  using Conserved = typename gas_type::Conserved;
  using Primitive = typename gas_type::Primitive;
  using Vector = Eigen::Matrix<Real, D, 1>;
  using Field = BlockField<D>;
  using CellIndex = std::array<Index, D>;
  static constexpr int dim = D;
  static constexpr int n_vars = gas_type::n_vars;
  using residual_form_type = Form;
  static constexpr int ghosts = std::max(reconstruction::ghost_layers<R>, Form::ghost_layers);
  static_assert(!Form::multi_d_high_order || D <= 2, "TransverseCorrected is implemented for 1D and 2D blocks");

  CartesianSolver(const mesh::CartesianGrid<D>& grid, const std::array<BoundaryPair, D>& bcs, gas_type gas = gas_type{},
                  R recon = R{}, F flux = F{}, CartesianOptions options = {}, T scheme = T{})
      : m_grid(grid), m_geometry(grid), m_bcs(bcs), m_gas(gas), m_recon(recon), m_flux(flux), m_scheme(scheme),
        m_options(options), m_u(grid.cells(), ghosts, n_vars) {
    m_options.validate();
    for (int d = 0; d < D; ++d)
      require((bcs[d].low == Boundary::periodic) == (bcs[d].high == Boundary::periodic),
              "CartesianSolver: periodic boundaries must be set on both ends of axis " + std::to_string(d));
    for (auto& w : m_work) w = Field(grid.cells(), ghosts, n_vars);
  }

  // --- initial data -------------------------------------------------------------------------
  /// Sets cell averages of f(x) -> Conserved by an n_gauss-point Gauss-Legendre rule per axis
  /// (n_gauss = 1: point values at cell centres). Checks that every cell is physical.
  template <class Fn>
  void set_cell_averages(Fn&& f, int n_gauss = 4) {
    const auto rule = gauss_legendre(n_gauss);
    const std::vector<Real>& xg = rule.first;
    const std::vector<Real>& wg = rule.second;
    for_each_cell<D>(m_grid.cells(), [&](const CellIndex& i) {
      const Vector xc = m_grid.center(i);
      Conserved sum = Conserved::Zero();
      std::array<int, D> k{};
      const int total = static_cast<int>(std::pow(n_gauss, D));
      for (int m = 0; m < total; ++m) {
        int rem = m;
        Real w = 1;
        Vector x = xc;
        for (int d = 0; d < D; ++d) {
          k[d] = rem % n_gauss;
          rem /= n_gauss;
          x[d] += 0.5 * m_grid.spacing(d) * xg[static_cast<std::size_t>(k[d])];
          w *= 0.5 * wg[static_cast<std::size_t>(k[d])];
        }
        sum += w * Conserved(f(x));
      }
      Eigen::Map<Conserved>(m_u.cell(i)) = sum;
    });
    m_time = 0;
    check_physical(m_u, 0.0, 0.0);
  }
  /// Sets one interior cell.
  void set_cell(const CellIndex& i, const Conserved& q) { Eigen::Map<Conserved>(m_u.cell(i)) = q; }
  void set_time(Real t) { m_time = t; }

  // --- stepping -----------------------------------------------------------------------------
  /// Largest stable time step for the current state and the CFL of the options.
  [[nodiscard]] Real stable_dt() const {
    Real rate = 0;
    for_each_cell<D>(m_grid.cells(), [&](const CellIndex& i) {
      const auto w = m_gas.to_primitive(Conserved(Eigen::Map<const Conserved>(m_u.cell(i))));
      const Real c = m_gas.sound_speed(w);
      Real r = 0;
      for (int d = 0; d < D; ++d) r += (std::abs(w.u[d]) + c) / m_grid.spacing(d);
      rate = std::max(rate, r);
    });
    return m_options.cfl / rate;
  }

  /// Advances by dt. On a non-physical result the state of the start of the step is restored and
  /// NonPhysicalState is thrown.
  void step(Real dt) {
    require(std::isfinite(dt) && dt > 0, "CartesianSolver::step: dt must be > 0");
    auto rhs = [this](Field& u, Field& k) { residual(u, k); };
    m_last_good = m_u;
    m_scheme.step(m_u, dt, rhs, m_work);
    try {
      check_physical(m_u, m_time + dt, m_time);
    } catch (...) {
      m_u = m_last_good;
      throw;
    }
    m_time += dt;
    ++m_steps;
  }

  /// Advances to t_end with stable steps (the last one shortened); returns the number of steps.
  /// `max_dt` caps the step (e.g. to keep time error below space error in order studies).
  Index advance_to(Real t_end, Real max_dt = std::numeric_limits<Real>::infinity()) {
    Index n = 0;
    while (m_time < t_end * (1 - 1e-14)) {
      Real dt = std::min(stable_dt(), max_dt);
      if (m_time + dt > t_end) dt = t_end - m_time;
      step(dt);
      ++n;
    }
    return n;
  }

  /// du/dt of state u; fills the ghost layers of u first (its interior is not changed).
  void residual(Field& u, Field& k) {
    fill_ghosts<D>(u, m_bcs, [](int d) { return gas_type::layout::mom(d); });
    std::fill(k.raw(), k.raw() + k.size(), 0.0);
    if constexpr (Form::multi_d_high_order && D == 2)
      add_inviscid_residual_transverse(u, k, m_geometry, m_recon, m_flux, m_gas);
    else
      add_inviscid_residual<D>(u, k, m_geometry, m_recon, m_flux, m_gas);
  }

  // --- access -------------------------------------------------------------------------------
  [[nodiscard]] Real time() const { return m_time; }
  [[nodiscard]] Index steps() const { return m_steps; }
  [[nodiscard]] const Field& fields() const { return m_u; }
  [[nodiscard]] Field& fields() { return m_u; }
  /// State of the last completed step (equal to fields() unless a step just failed).
  [[nodiscard]] const Field& last_good_fields() const { return m_last_good; }
  [[nodiscard]] const mesh::CartesianGrid<D>& grid() const { return m_grid; }
  [[nodiscard]] const gas_type& gas() const { return m_gas; }
  [[nodiscard]] Conserved cell(const CellIndex& i) const { return Eigen::Map<const Conserved>(m_u.cell(i)); }
  [[nodiscard]] Primitive primitive(const CellIndex& i) const { return m_gas.to_primitive(cell(i)); }
  /// Integral of every conserved variable over the block.
  [[nodiscard]] Conserved totals() const {
    Conserved s = Conserved::Zero();
    for_each_cell<D>(m_grid.cells(), [&](const CellIndex& i) { s += cell(i); });
    return s * m_grid.cell_volume();
  }

  /// Gauss-Legendre nodes on [-1, 1] and weights (n = 1..5).
  static std::pair<std::vector<Real>, std::vector<Real>> gauss_legendre(int n) {
    require(n >= 1 && n <= 5, "gauss_legendre: 1..5 points supported, got " + std::to_string(n));
    switch (n) {
      case 1: return {{0.0}, {2.0}};
      case 2: { const Real a = 1.0 / std::sqrt(3.0); return {{-a, a}, {1.0, 1.0}}; }
      case 3: { const Real a = std::sqrt(0.6); return {{-a, 0.0, a}, {5.0 / 9, 8.0 / 9, 5.0 / 9}}; }
      case 4: {
        const Real a = std::sqrt(3.0 / 7 - 2.0 / 7 * std::sqrt(1.2)), b = std::sqrt(3.0 / 7 + 2.0 / 7 * std::sqrt(1.2));
        const Real wa = (18 + std::sqrt(30.0)) / 36, wb = (18 - std::sqrt(30.0)) / 36;
        return {{-b, -a, a, b}, {wb, wa, wa, wb}};
      }
      default: {
        const Real a = std::sqrt(5 - 2 * std::sqrt(10.0 / 7)) / 3, b = std::sqrt(5 + 2 * std::sqrt(10.0 / 7)) / 3;
        const Real wa = (322 + 13 * std::sqrt(70.0)) / 900, wb = (322 - 13 * std::sqrt(70.0)) / 900;
        return {{-b, -a, 0.0, a, b}, {wb, wa, 128.0 / 225, wa, wb}};
      }
    }
  }

 private:
  void check_physical(const Field& u, Real t, Real t_good) const {
    bool bad = false;
    CellIndex where{};
    Primitive wb;
    for_each_cell<D>(m_grid.cells(), [&](const CellIndex& i) {
      if (bad) return;
      const auto w = m_gas.to_primitive(Conserved(Eigen::Map<const Conserved>(u.cell(i))));
      if (!m_gas.is_physical(w)) {
        bad = true;
        where = i;
        wb = w;
      }
    });
    if (!bad) return;
    std::ostringstream os;
    os.precision(10);
    os << "non-physical state in cell (";
    for (int d = 0; d < D; ++d) os << (d ? ", " : "") << where[d];
    const Vector x = m_grid.center(where);
    os << ") at x = (";
    for (int d = 0; d < D; ++d) os << (d ? ", " : "") << x[d];
    os << "), t = " << t << ": density = " << wb.rho << ", pressure = " << wb.p
       << "; the last good state is that of t = " << t_good;
    throw NonPhysicalState(os.str(), std::vector<Index>(where.begin(), where.end()), t, t_good, wb.rho, wb.p);
  }

  mesh::CartesianGrid<D> m_grid;
  mesh::CartesianGeometry<D> m_geometry;
  std::array<BoundaryPair, D> m_bcs;
  gas_type m_gas;
  [[no_unique_address]] R m_recon;
  [[no_unique_address]] F m_flux;
  [[no_unique_address]] T m_scheme;
  CartesianOptions m_options;
  Field m_u, m_last_good;
  std::array<Field, 3> m_work;
  Real m_time = 0;
  Index m_steps = 0;
};

}  // namespace hilde::solver
