// No-slip adiabatic wall: ghost velocity u_g = 2 u_w - u (zero relative velocity at the wall),
// density and pressure mirrored (zero normal gradients: adiabatic, and dp/dn = 0 to first order);
// transported scalars negated (nu_tilde = 0 at a wall, the SA wall condition).
#pragma once

#include "hilde/boundary/concepts.hpp"
#include "hilde/core/types.hpp"
#include "hilde/gas/ideal_gas.hpp"

namespace hilde::boundary {

/// No-slip adiabatic wall, moving with the face velocity of BoundaryFace.
struct NoSlipAdiabaticWall {
  template <int D, int S>
  [[nodiscard]] typename gas::IdealGas<D, S>::Conserved ghost(const typename gas::IdealGas<D, S>::Conserved& mirror,
                                                              const typename gas::IdealGas<D, S>::Conserved& /*first*/,
                                                              const BoundaryFace<D>& face,
                                                              const gas::IdealGas<D, S>& gas) const {
    auto w = gas.to_primitive(mirror);
    w.u = 2.0 * face.velocity - w.u;
    w.phi = -w.phi;
    return gas.to_conserved(w);
  }
};

static_assert(GhostBoundary<NoSlipAdiabaticWall, gas::IdealGas<2, 1>>);

}  // namespace hilde::boundary
