// Detached-eddy simulation on the Spalart-Allmaras model (source paper section 2, eq. 26; issue 19):
// the destruction term's length scale d becomes
//   DES97 (Spalart, Jou, Strelets & Allmaras 1997):  d_tilde = min(d, C_DES Delta),
//   DDES  (Spalart, Deck, Shur, Squires, Strelets & Travin, Theor. Comput. Fluid Dyn. 20 (2006) 181):
//         d_tilde = d - f_d max(0, d - C_DES Delta),  f_d = 1 - tanh((C_d1 r_d)^C_d2),
//         r_d = (nu_t + nu) / (sqrt(U_ij U_ij) kappa^2 d^2),
// with Delta the largest cell spacing, C_DES = 0.65 (Shur et al. 1999, decaying isotropic
// turbulence), C_d1 = 8, C_d2 = 3. The paper's c_t1 = c_t3 = 0: the trip term and f_t2 are off in
// SpalartAllmaras already (SA-noft2). Non-dimensional as the rest of turbulence/ (docs/turbulence.md):
// nu, nu_t in units of nu_inf = U c / Re, so r_d = (nu_t + nu) / (Re |grad u| kappa^2 d^2), like SA's r.
// Both are policies over SpalartAllmaras: the model variable, eddy viscosity, diffusion and boundary
// values are SA's; only the length scale of the destruction (and of S_tilde, r) changes.
#pragma once

#include <algorithm>
#include <concepts>
#include <cmath>
#include <limits>
#include <string>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"
#include "hilde/turbulence/concepts.hpp"
#include "hilde/turbulence/spalart_allmaras.hpp"

namespace hilde::turbulence {

/// Which DES length scale.
enum class DesVariant { des97, ddes };

/// Constants of the DES length scale.
struct DesConstants {
  Real c_des = 0.65;  ///< Shur et al. (1999) for SA
  Real c_d1 = 8.0;    ///< DDES shielding f_d = 1 - tanh((c_d1 r_d)^c_d2)
  Real c_d2 = 3.0;
  void validate() const {
    require(std::isfinite(c_des) && c_des > 0, "DesConstants: c_des must be > 0, got " + std::to_string(c_des));
    require(std::isfinite(c_d1) && c_d1 > 0 && std::isfinite(c_d2) && c_d2 > 0, "DesConstants: c_d1, c_d2 must be > 0");
  }
};

/// What the DES length scale of one cell is made of (for the RANS/LES switch output too).
struct DesLength {
  Real d = 0;          ///< wall distance
  Real les = 0;        ///< C_DES Delta
  Real r_d = 0;        ///< DDES: r_d (0 for DES97)
  Real f_d = 1;        ///< DDES: shielding, 0 = RANS kept, 1 = DES97 (1 for DES97)
  Real d_tilde = 0;    ///< the length scale used
  [[nodiscard]] bool les_mode() const { return d_tilde < d; }  ///< destruction with less than d
};

/// Spalart-Allmaras with the DES97 or DDES length scale (eq. 26 and its delayed variant).
template <DesVariant V>
class SpalartAllmarasDes {
 public:
  static constexpr int n_scalars = 1;
  static constexpr DesVariant variant = V;
  /// DDES needs |grad u| in CellState::velocity_gradient (the solver fills it for such models).
  static constexpr bool needs_velocity_gradient = V == DesVariant::ddes;
  /// The length scale needs Delta in CellState::cell_size (the solver fills it for such models).
  static constexpr bool needs_cell_size = true;
  using Scalars = SpalartAllmaras::Scalars;

  explicit SpalartAllmarasDes(DesConstants des = {}, SpalartAllmaras sa = SpalartAllmaras{}) : m_des(des), m_sa(sa) {
    m_des.validate();
  }

  [[nodiscard]] const SpalartAllmaras& rans() const { return m_sa; }
  [[nodiscard]] const DesConstants& constants() const { return m_des; }

  /// The length scale of a cell and its parts. DES97: min(d, C_DES Delta). DDES: the shielded
  /// d - f_d max(0, d - C_DES Delta) with r_d from the cell's nu, nu_t (SA's f_v1) and |grad u|
  /// (zero gradient: r_d = inf, f_d = 0, RANS).
  template <int D>
  [[nodiscard]] DesLength length(const CellState<D, 1>& cell, Real reynolds) const {
    DesLength L;
    L.d = cell.wall_distance;
    L.les = m_des.c_des * cell.cell_size;
    if constexpr (V == DesVariant::des97) {
      L.d_tilde = std::min(L.d, L.les);
      return L;
    } else {
      const Real kappa = m_sa.constants().kappa;
      const Real nt = cell.phi[0];
      const Real nu_t = nt > 0 ? nt * m_sa.f_v1(nt / cell.nu) : 0.0;
      const Real den = reynolds * cell.velocity_gradient * kappa * kappa * L.d * L.d;
      L.r_d = den > 0 ? (nu_t + cell.nu) / den : std::numeric_limits<Real>::infinity();
      L.f_d = std::isfinite(L.r_d) ? 1.0 - std::tanh(std::pow(m_des.c_d1 * L.r_d, m_des.c_d2)) : 0.0;
      L.d_tilde = L.d - L.f_d * std::max(Real(0), L.d - L.les);
      return L;
    }
  }

  // --- the TurbulenceModel concept: SA's with the DES length scale -----------------------------
  [[nodiscard]] Real eddy_viscosity(Real rho, const Scalars& phi, Real nu) const { return m_sa.eddy_viscosity(rho, phi, nu); }
  [[nodiscard]] Scalars diffusion_coefficients(Real rho, const Scalars& phi, Real nu) const {
    return m_sa.diffusion_coefficients(rho, phi, nu);
  }
  template <int D>
  [[nodiscard]] Scalars source(const CellState<D, 1>& cell, Real reynolds) const {
    return m_sa.source(with_length(cell, reynolds), reynolds);
  }
  template <int D>
  [[nodiscard]] Scalars source_jacobian(const CellState<D, 1>& cell, Real reynolds) const {
    return m_sa.source_jacobian(with_length(cell, reynolds), reynolds);
  }
  template <int D>
  [[nodiscard]] SpalartAllmarasSource source_terms(const CellState<D, 1>& cell, Real reynolds) const {
    return m_sa.source_terms(with_length(cell, reynolds), reynolds);
  }
  [[nodiscard]] Scalars wall_values() const { return m_sa.wall_values(); }
  [[nodiscard]] Scalars far_field_values() const { return m_sa.far_field_values(); }
  [[nodiscard]] Real far_field_value(Real nu_inf = 1.0) const { return m_sa.far_field_value(nu_inf); }
  /// Pr_t of the RANS model (0.9) everywhere: the paper's 0.5 in LES regions is not applied (the
  /// concept's Pr_t has no cell; docs/turbulence.md).
  [[nodiscard]] Real turbulent_prandtl() const { return m_sa.turbulent_prandtl(); }
  /// DES97's length scale min(d, C_DES Delta) from (d, Delta) alone (DDES needs the cell: length()).
  [[nodiscard]] Real length_scale(Real wall_distance, Real cell_size) const {
    return std::min(wall_distance, m_des.c_des * cell_size);
  }

 private:
  /// The cell as SA sees it: the DES length scale as its wall distance (SA's own hook is d).
  template <int D>
  [[nodiscard]] CellState<D, 1> with_length(const CellState<D, 1>& cell, Real reynolds) const {
    CellState<D, 1> c = cell;
    c.wall_distance = length(cell, reynolds).d_tilde;
    return c;
  }

  DesConstants m_des;
  SpalartAllmaras m_sa;
};

using Des97 = SpalartAllmarasDes<DesVariant::des97>;
using Ddes = SpalartAllmarasDes<DesVariant::ddes>;

static_assert(TurbulenceModel<Des97>);
static_assert(TurbulenceModel<Ddes>);

/// The length scale of SpalartAllmarasHybrid, chosen at run time.
enum class HybridMode { rans, des97, ddes };

/// SA, DES97 or DDES chosen at run time: one solver configuration for the three (lco3d's
/// turbulence.model), where the compile-time policies would need one each. rans is SA bit for bit
/// (d_tilde = d), des97 and ddes are Des97 and Ddes bit for bit; the solver fills the cell size and
/// the velocity gradient in every mode (their cost: a few operations per cell).
class SpalartAllmarasHybrid {
 public:
  static constexpr int n_scalars = 1;
  static constexpr bool needs_velocity_gradient = true;
  static constexpr bool needs_cell_size = true;
  using Scalars = SpalartAllmaras::Scalars;

  explicit SpalartAllmarasHybrid(HybridMode mode = HybridMode::rans, DesConstants des = {},
                                 SpalartAllmaras sa = SpalartAllmaras{})
      : m_mode(mode), m_des97(des, sa), m_ddes(des, sa), m_sa(sa) {}

  [[nodiscard]] HybridMode mode() const { return m_mode; }
  [[nodiscard]] const SpalartAllmaras& rans() const { return m_sa; }
  [[nodiscard]] const DesConstants& constants() const { return m_des97.constants(); }

  /// The length scale of a cell and its parts (rans: d_tilde = d, f_d = 0, les = C_DES Delta).
  template <int D>
  [[nodiscard]] DesLength length(const CellState<D, 1>& cell, Real reynolds) const {
    if (m_mode == HybridMode::des97) return m_des97.length(cell, reynolds);
    if (m_mode == HybridMode::ddes) return m_ddes.length(cell, reynolds);
    DesLength L;
    L.d = L.d_tilde = cell.wall_distance;
    L.les = constants().c_des * cell.cell_size;
    L.f_d = 0;
    return L;
  }

  [[nodiscard]] Real eddy_viscosity(Real rho, const Scalars& phi, Real nu) const { return m_sa.eddy_viscosity(rho, phi, nu); }
  [[nodiscard]] Scalars diffusion_coefficients(Real rho, const Scalars& phi, Real nu) const {
    return m_sa.diffusion_coefficients(rho, phi, nu);
  }
  template <int D>
  [[nodiscard]] Scalars source(const CellState<D, 1>& cell, Real reynolds) const {
    return m_mode == HybridMode::des97 ? m_des97.source(cell, reynolds)
           : m_mode == HybridMode::ddes ? m_ddes.source(cell, reynolds)
                                        : m_sa.source(cell, reynolds);
  }
  template <int D>
  [[nodiscard]] Scalars source_jacobian(const CellState<D, 1>& cell, Real reynolds) const {
    return m_mode == HybridMode::des97 ? m_des97.source_jacobian(cell, reynolds)
           : m_mode == HybridMode::ddes ? m_ddes.source_jacobian(cell, reynolds)
                                        : m_sa.source_jacobian(cell, reynolds);
  }
  template <int D>
  [[nodiscard]] SpalartAllmarasSource source_terms(const CellState<D, 1>& cell, Real reynolds) const {
    return m_mode == HybridMode::des97 ? m_des97.source_terms(cell, reynolds)
           : m_mode == HybridMode::ddes ? m_ddes.source_terms(cell, reynolds)
                                        : m_sa.source_terms(cell, reynolds);
  }
  [[nodiscard]] Scalars wall_values() const { return m_sa.wall_values(); }
  [[nodiscard]] Scalars far_field_values() const { return m_sa.far_field_values(); }
  [[nodiscard]] Real far_field_value(Real nu_inf = 1.0) const { return m_sa.far_field_value(nu_inf); }
  [[nodiscard]] Real turbulent_prandtl() const { return m_sa.turbulent_prandtl(); }
  /// rans: d; des97, ddes: DES97's min(d, C_DES Delta) (DDES needs the cell: length()).
  [[nodiscard]] Real length_scale(Real wall_distance, Real cell_size) const {
    return m_mode == HybridMode::rans ? wall_distance : m_des97.length_scale(wall_distance, cell_size);
  }

 private:
  HybridMode m_mode;
  Des97 m_des97;
  Ddes m_ddes;
  SpalartAllmaras m_sa;
};

static_assert(TurbulenceModel<SpalartAllmarasHybrid>);

/// Whether a model has a DES length scale (`length(cell, Re)` -> DesLength): the solver then keeps
/// the RANS/LES switch of every cell for output (solver/viscous_terms.hpp, ViscousData::des_switch).
template <class T>
concept HasDesLength = requires(const T& m, const CellState<2, 1>& c2, const CellState<3, 1>& c3, Real re) {
  { m.length(c2, re) } -> std::same_as<DesLength>;
  { m.length(c3, re) } -> std::same_as<DesLength>;
};

}  // namespace hilde::turbulence
