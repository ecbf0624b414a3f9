// Transport properties of the Navier-Stokes terms in hilde's non-dimensionalization (docs/conventions.md):
// lengths by c, velocity by U_inf, density by rho_inf, pressure and stress by rho_inf U_inf^2,
// energy flux by rho_inf U_inf^3, viscosity by mu_inf = mu(T_inf), temperature by T_inf, so that
// p_inf = 1/(gamma M^2) and T = gamma M^2 p/rho (T_inf = 1).
//
// Stress: tau* = mu* (grad u* + grad u*^T - 2/3 div u* I) becomes, divided by rho_inf U_inf^2,
//   tau = (mu/Re) (grad u + grad u^T - 2/3 div u I),   Re = rho_inf U_inf c / mu_inf.
// Heat flux: q* = -k* grad T*, k* = c_p mu*/Pr. Divided by rho_inf U_inf^3, with
// c_p T_inf = gamma R T_inf/(gamma - 1) = a_inf^2/(gamma - 1):
//   q = -(mu/Re) (c_p T_inf/(Pr U_inf^2)) grad T = -mu/(Re Pr (gamma - 1) M^2) grad T,
// i.e. kappa = mu/(Re Pr (gamma - 1) M^2) for the scaled T. In terms of p/rho (= T/(gamma M^2)) the
// same flux is q = -(mu/Re) gamma/((gamma - 1) Pr) grad(p/rho): the familiar
// k = mu gamma/((gamma - 1) Pr) of the scaled units (checked against the dimensional form in
// tests/unit/viscous/test_transport.cpp). With an eddy viscosity (Boussinesq):
//   tau uses (mu + mu_t)/Re,   kappa = (mu/Pr + mu_t/Pr_t)/(Re (gamma - 1) M^2).
#pragma once

#include <cmath>
#include <concepts>
#include <string>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"
#include "hilde/gas/reference_state.hpp"
#include "hilde/gas/sutherland.hpp"

namespace hilde::viscous {

/// Constant molecular viscosity: mu(T)/mu_inf = 1 (manufactured solutions, low-speed checks).
struct ConstantViscosity {
  [[nodiscard]] Real operator()(Real /*t_scaled*/) const { return 1.0; }
};

/// Viscosity law: mu(T)/mu_inf for the scaled temperature T = T*/T_inf (gas::Sutherland built
/// with t_ref = T_inf is one).
template <class L>
concept ViscosityLaw = std::copy_constructible<L> && requires(const L law, Real t) {
  { law(t) } -> std::convertible_to<Real>;
};

/// Reynolds, Mach and Prandtl numbers and the viscosity law: everything the viscous flux needs
/// to turn a temperature into mu/Re and kappa. All returned coefficients are non-dimensional and
/// already carry 1/Re. Eddy viscosities mu_t are given in units of mu_inf (like mu).
template <ViscosityLaw Law = gas::Sutherland>
class Transport {
 public:
  using law_type = Law;

  /// \param reynolds Re = rho_inf U_inf c / mu_inf (> 0)
  /// \param mach     free-stream Mach number (> 0), fixes T = gamma M^2 p/rho
  /// \param gamma    ratio of specific heats (> 1), must match the gas model
  /// \param law      mu(T)/mu_inf for scaled T (Sutherland with t_ref = T_inf in K)
  /// \param prandtl  molecular Prandtl number (0.72 for air)
  /// \param turbulent_prandtl Pr_t (0.9 for RANS, 0.5 in the LES region of DES)
  Transport(Real reynolds, Real mach, Real gamma = 1.4, Law law = Law{}, Real prandtl = 0.72,
            Real turbulent_prandtl = 0.9)
      : m_re(reynolds), m_mach(mach), m_gamma(gamma), m_pr(prandtl), m_prt(turbulent_prandtl), m_law(law) {
    require(std::isfinite(reynolds) && reynolds > 0,
            "Transport: Reynolds number must be a finite number > 0, got " + std::to_string(reynolds));
    require(std::isfinite(mach) && mach > 0, "Transport: Mach number must be a finite number > 0, got " +
                                                 std::to_string(mach));
    require(std::isfinite(gamma) && gamma > 1, "Transport: gamma must be a finite number > 1, got " +
                                                   std::to_string(gamma));
    require(std::isfinite(prandtl) && prandtl > 0,
            "Transport: Prandtl number must be a finite number > 0, got " + std::to_string(prandtl));
    require(std::isfinite(turbulent_prandtl) && turbulent_prandtl > 0,
            "Transport: turbulent Prandtl number must be a finite number > 0, got " +
                std::to_string(turbulent_prandtl));
    const Real mu1 = static_cast<Real>(m_law(1.0));
    require(std::isfinite(mu1) && mu1 > 0, "Transport: the viscosity law must give mu(T_inf) > 0, got " +
                                               std::to_string(mu1));
  }

  /// From the free stream: Sutherland's law with t_ref = T_inf.
  explicit Transport(const gas::ReferenceState& ref, Real prandtl = 0.72, Real turbulent_prandtl = 0.9)
    requires std::same_as<Law, gas::Sutherland>
      : Transport(ref.reynolds, ref.mach, ref.gamma, gas::Sutherland(ref.t_inf_kelvin), prandtl, turbulent_prandtl) {}

  [[nodiscard]] Real reynolds() const { return m_re; }
  [[nodiscard]] Real mach() const { return m_mach; }
  [[nodiscard]] Real gamma() const { return m_gamma; }
  [[nodiscard]] Real prandtl() const { return m_pr; }
  [[nodiscard]] Real turbulent_prandtl() const { return m_prt; }
  [[nodiscard]] const Law& law() const { return m_law; }

  /// Scaled temperature T = T*/T_inf = gamma M^2 p/rho.
  [[nodiscard]] Real temperature(Real rho, Real p) const { return m_gamma * m_mach * m_mach * p / rho; }

  /// Molecular viscosity coefficient of the stress, mu(T)/(mu_inf Re), for scaled T.
  [[nodiscard]] Real viscosity(Real t_scaled) const { return static_cast<Real>(m_law(t_scaled)) / m_re; }

  /// Eddy viscosity coefficient mu_t/(mu_inf Re) of an eddy viscosity mu_t given in units of mu_inf.
  [[nodiscard]] Real eddy_viscosity(Real mu_t) const { return mu_t / m_re; }

  /// kappa in q = -kappa grad T (scaled T): (mu/Pr + mu_t/Pr_t)/((gamma - 1) M^2), with mu and
  /// mu_t the coefficients returned by viscosity() and eddy_viscosity() (they carry 1/Re).
  [[nodiscard]] Real conductivity(Real mu, Real mu_t = 0) const {
    return (mu / m_pr + mu_t / m_prt) / ((m_gamma - 1.0) * m_mach * m_mach);
  }

 private:
  Real m_re;
  Real m_mach;
  Real m_gamma;
  Real m_pr;
  Real m_prt;
  Law m_law;
};

}  // namespace hilde::viscous
