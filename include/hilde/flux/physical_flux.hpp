// Exact inviscid flux through a moving face (paper eq. 3-9 in finite-volume form):
// F = (rho U, rho u U + l p, (rho E + p) U - l_t p, rho phi U), U = l_t + l . u.
#pragma once

#include "hilde/core/types.hpp"
#include "hilde/flux/face_geometry.hpp"

namespace hilde::flux {

/// The exact (physical) flux of a primitive state through `face`.
template <class G>
[[nodiscard]] typename G::Conserved physical_flux(const typename G::Primitive& w, const FaceGeometry<G::dim>& face,
                                                  const G& gas) {
  using L = typename G::layout;
  typename G::Conserved f;
  const Real ubar = face.normal.dot(w.u);
  const Real u = face.lt + ubar;
  const Real rhoU = w.rho * u;
  const Real rho_e = w.p / (gas.gamma() - 1.0) + 0.5 * w.rho * w.u.squaredNorm();
  f[L::rho] = rhoU;
  for (int d = 0; d < G::dim; ++d) f[L::mom(d)] = rhoU * w.u[d] + face.normal[d] * w.p;
  f[L::energy] = rho_e * u + w.p * ubar;
  for (int k = 0; k < G::n_scalars; ++k) f[L::scalar(k)] = rhoU * w.phi[k];
  return f;
}

/// The exact flux of a conserved state.
template <class G>
[[nodiscard]] typename G::Conserved physical_flux(const typename G::Conserved& q, const FaceGeometry<G::dim>& face,
                                                  const G& gas) {
  return physical_flux<G>(gas.to_primitive(q), face, gas);
}

}  // namespace hilde::flux
