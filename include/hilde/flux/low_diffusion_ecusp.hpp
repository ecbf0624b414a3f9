// Low-diffusion E-CUSP flux (LDE) of Zha et al., section 4.1 of the source paper (eq. 27-35);
// Zha, Shen & Wang, Computers & Fluids 48 (2011) 214-220, doi:10.1016/j.compfluid.2011.03.012.
// Convective part C_1/2 [rho_L C+ f_L + rho_R C- f_R] with f = (1, u, E, phi); pressure part with
// the split P+-(M) and the energy term p (Ubar +- Cbar)/2 that carries the grid speed.
// Corrections and choices (docs/numerics.md): eq. 35 uses each side's own M and is only the
// subsonic branch (|M| >= 1: fully upwind); see `upwind_supersonic_energy` for the energy term.
#pragma once

#include <cmath>

#include "hilde/core/types.hpp"
#include "hilde/flux/concepts.hpp"
#include "hilde/flux/face_geometry.hpp"
#include "hilde/gas/ideal_gas.hpp"

namespace hilde::flux {

namespace detail {
inline Real sign0(Real x) { return static_cast<Real>((x > 0) - (x < 0)); }

/// Split pressure weight P+(M) (upper = true) or P-(M): subsonic polynomial of eq. 35,
/// fully upwind for |M| >= 1.
inline Real pressure_split(Real m, bool upper) {
  if (upper) {
    if (m >= 1) return 1;
    if (m <= -1) return 0;
    return 0.25 * (m + 1) * (m + 1) * (2 - m);
  }
  if (m <= -1) return 1;
  if (m >= 1) return 0;
  return 0.25 * (m - 1) * (m - 1) * (2 + m);
}
}  // namespace detail

/// Zha's low-diffusion E-CUSP flux with grid speed (l_t, Ubar, Cbar) and extra scalars carried
/// by the convective part.
struct LowDiffusionECusp {
  /// true (default): at |M| >= 1 a side's energy pressure term is fully upwind, p Ubar or 0, the
  /// supersonic branch that eq. 33 omits just as eq. 35 omits it for P+-; it joins the subsonic
  /// branch continuously at M = 1 (and at M = -1 when l_t = 0).
  /// false: eq. 33 as printed for every Mach number; then the energy flux of a supersonic face
  /// still depends on the downwind state (by p_R (Ubar_R - Cbar)/2), i.e. it is not upwind.
  bool upwind_supersonic_energy = true;

  template <int D, int S>
  [[nodiscard]] typename gas::IdealGas<D, S>::Conserved operator()(const typename gas::IdealGas<D, S>::Conserved& ql,
                                                                   const typename gas::IdealGas<D, S>::Conserved& qr,
                                                                   const FaceGeometry<D>& face,
                                                                   const gas::IdealGas<D, S>& gas) const {
    using G = gas::IdealGas<D, S>;
    using L = typename G::layout;
    const auto wl = gas.to_primitive(ql);
    const auto wr = gas.to_primitive(qr);
    const Real area = face.area();
    const Real cl = gas.sound_speed(wl) * area;  // C_L, eq. 31
    const Real cr = gas.sound_speed(wr) * area;
    const Real ch = 0.5 * (cl + cr);             // C_1/2
    const Real ubar_l = face.normal.dot(wl.u), ubar_r = face.normal.dot(wr.u);  // eq. 29
    const Real ul = face.lt + ubar_l, ur = face.lt + ubar_r;                    // eq. 28
    const Real ml = ul / ch, mr = ur / ch;

    using detail::sign0;
    const Real alpha_l = 0.5 * (1 + sign0(ml));
    const Real alpha_r = 0.5 * (1 - sign0(mr));
    const Real beta_l = std::abs(ml) < 1 ? -1.0 : 0.0;  // -max(0, 1 - int|M|)
    const Real beta_r = std::abs(mr) < 1 ? -1.0 : 0.0;
    const Real ml_p = 0.25 * (ml + 1) * (ml + 1), ml_m = -0.25 * (ml - 1) * (ml - 1);
    const Real mr_p = 0.25 * (mr + 1) * (mr + 1), mr_m = -0.25 * (mr - 1) * (mr - 1);
    const Real sgn_avg = sign0(0.5 * (ml + mr));
    const Real delta_p = 0.5 * (1 + sgn_avg), delta_m = 0.5 * (1 - sgn_avg);
    const Real m_half = beta_l * delta_p * ml_m - beta_r * delta_m * mr_p;
    // Phi = (rho C^2)_R / (rho C^2)_L = p_R / p_L for an ideal gas: keeps contacts exact.
    const Real phi = (wr.rho * cr * cr) / (wl.rho * cl * cl);
    const Real m_half_p = m_half * (cr + cl * phi) / (cr + cl);
    const Real m_half_m = m_half * (cl + cr / phi) / (cr + cl);
    const Real c_plus = alpha_l * (1 + beta_l) * ml - beta_l * ml_p - m_half_p;
    const Real c_minus = alpha_r * (1 + beta_r) * mr - beta_r * mr_m + m_half_m;

    const Real mass_l = ch * wl.rho * c_plus;  // C_1/2 rho_L C+
    const Real mass_r = ch * wr.rho * c_minus;
    const Real el = ql[L::energy] / wl.rho, er = qr[L::energy] / wr.rho;

    typename G::Conserved f;
    f[L::rho] = mass_l + mass_r;
    const Real pl = detail::pressure_split(ml, true) * wl.p;
    const Real pr = detail::pressure_split(mr, false) * wr.p;
    for (int d = 0; d < D; ++d) f[L::mom(d)] = mass_l * wl.u[d] + mass_r * wr.u[d] + (pl + pr) * face.normal[d];

    const Real cbar = ch - face.lt;  // eq. 34
    Real e_l = 0.5 * wl.p * (ubar_l + cbar);
    Real e_r = 0.5 * wr.p * (ubar_r - cbar);
    if (upwind_supersonic_energy) {
      if (ml >= 1) e_l = wl.p * ubar_l;
      else if (ml <= -1) e_l = 0;
      if (mr <= -1) e_r = wr.p * ubar_r;
      else if (mr >= 1) e_r = 0;
    }
    f[L::energy] = mass_l * el + mass_r * er + e_l + e_r;
    for (int k = 0; k < S; ++k) f[L::scalar(k)] = mass_l * wl.phi[k] + mass_r * wr.phi[k];
    return f;
  }
};

static_assert(InviscidFlux<LowDiffusionECusp, gas::IdealGas<1>>);
static_assert(InviscidFlux<LowDiffusionECusp, gas::IdealGas<2, 1>>);
static_assert(InviscidFlux<LowDiffusionECusp, gas::IdealGas<3, 1>>);

}  // namespace hilde::flux
