// What the multi-block solver solves besides the inviscid fluxes: the Euler equations, or the
// Navier–Stokes equations with a viscous scheme policy (viscous::Central4, viscous::Central2) and
// transport properties (viscous::Transport: Re, M, Sutherland, Pr), or the RANS equations with a
// turbulence model (turbulence::SpalartAllmaras) whose variables are the gas's extra scalars.
#pragma once

#include <Eigen/Core>

#include "hilde/core/types.hpp"
#include "hilde/gas/sutherland.hpp"
#include "hilde/turbulence/spalart_allmaras.hpp"
#include "hilde/viscous/concepts.hpp"
#include "hilde/viscous/transport.hpp"

namespace hilde::solver {

/// Inviscid flow.
struct Euler {
  static constexpr bool viscous = false;
  static constexpr bool turbulent = false;
};

/// Laminar Navier–Stokes flow.
template <viscous::ViscousScheme Sch, viscous::ViscosityLaw Law = gas::Sutherland>
struct NavierStokes {
  static constexpr bool viscous = true;
  static constexpr bool turbulent = false;
  using scheme_type = Sch;
  using law_type = Law;
  viscous::Transport<Law> transport;
  Sch scheme{};
};

/// The viscous operator's scalar-diffusion hook for a turbulence model: the diffusive flux of
/// rho phi_k is (1/Re) k_k grad phi_k with the model's k_k(rho, phi, nu), nu = mu/rho in units of
/// nu_inf (the face values carry mu/Re).
template <class Model>
struct ModelDiffusion {
  static constexpr bool active = true;
  Model model{};
  [[nodiscard]] Eigen::Matrix<Real, Model::n_scalars, 1> operator()(
      const viscous::ScalarFaceValues<Model::n_scalars>& v) const {
    const Real nu = v.mu * v.reynolds / v.rho;
    return model.diffusion_coefficients(v.rho, v.phi, nu) / v.reynolds;
  }
};

/// Reynolds-averaged Navier–Stokes with a turbulence model (its variables are the gas's extra
/// scalars: gas::IdealGas<D, Model::n_scalars>); the free stream carries the model's far-field
/// values (SpalartAllmaras: nu_tilde = 3 nu_inf, i.e. phi = 3).
template <viscous::ViscousScheme Sch, class Model = turbulence::SpalartAllmaras,
          viscous::ViscosityLaw Law = gas::Sutherland>
struct Rans {
  static constexpr bool viscous = true;
  static constexpr bool turbulent = true;
  using scheme_type = Sch;
  using law_type = Law;
  using model_type = Model;
  viscous::Transport<Law> transport;
  Model model{};
  Sch scheme{};
};

/// Ghost layers the physics' own stencils read: none for the Euler equations, the viscous scheme's
/// (viscous::ghost_layers) for Navier-Stokes and RANS. A solver keeps the maximum of this and its
/// reconstruction's, so any reconstruction composes with any viscous scheme.
template <class P>
inline constexpr int physics_ghost_layers = [] {
  if constexpr (P::viscous)
    return viscous::ghost_layers<typename P::scheme_type>;
  else
    return 0;
}();

}  // namespace hilde::solver
