// Concept of an inviscid interface flux F(qL, qR; face) on conserved states.
#pragma once

#include <concepts>

#include "hilde/flux/face_geometry.hpp"
#include "hilde/gas/concepts.hpp"

namespace hilde::flux {

/// A two-point inviscid flux for gas model G: returns the flux through the face (already
/// multiplied by the face area, since |face.normal| is the area) from the reconstructed
/// conserved states left and right of the face.
template <class F, class G>
concept InviscidFlux = gas::GasModel<G> &&
    requires(const F f, const G& gas, const typename G::Conserved& q, const FaceGeometry<G::dim>& face) {
      { f(q, q, face, gas) } -> std::same_as<typename G::Conserved>;
    };

}  // namespace hilde::flux
