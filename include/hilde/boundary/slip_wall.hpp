// Inviscid slip wall (and symmetry plane): the ghost cell is the mirror image of the interior cell
// with the velocity relative to the wall reflected about the wall plane, u_g = u - 2 ((u - u_w).n) n,
// so the normal relative velocity vanishes at the wall and the tangential one is free.
#pragma once

#include "hilde/boundary/concepts.hpp"
#include "hilde/core/types.hpp"
#include "hilde/gas/ideal_gas.hpp"

namespace hilde::boundary {

/// Slip wall, moving with the face velocity of BoundaryFace.
struct SlipWall {
  template <int D, int S>
  [[nodiscard]] typename gas::IdealGas<D, S>::Conserved ghost(const typename gas::IdealGas<D, S>::Conserved& mirror,
                                                              const typename gas::IdealGas<D, S>::Conserved& /*first*/,
                                                              const BoundaryFace<D>& face,
                                                              const gas::IdealGas<D, S>& gas) const {
    auto w = gas.to_primitive(mirror);
    const Real un = (w.u - face.velocity).dot(face.outward_normal);
    w.u -= 2.0 * un * face.outward_normal;
    return gas.to_conserved(w);
  }
};

/// Symmetry plane: the same mirror condition as a slip wall, named for what it is.
struct Symmetry : SlipWall {};

static_assert(GhostBoundary<SlipWall, gas::IdealGas<2>>);
static_assert(GhostBoundary<Symmetry, gas::IdealGas<3, 1>>);

}  // namespace hilde::boundary
