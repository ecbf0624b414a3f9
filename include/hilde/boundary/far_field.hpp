// Characteristic far field from the Riemann invariants normal to the boundary (e.g. Blazek,
// Computational Fluid Dynamics, 3rd ed., sect. 8.10.1): R+ = u_n + 2c/(gamma-1) from the side the
// characteristic comes from, R- = u_n - 2c/(gamma-1) likewise; entropy and tangential velocity from
// the interior at outflow and from the free stream at inflow; supersonic: all from upstream.
#pragma once

#include <cmath>

#include "hilde/boundary/concepts.hpp"
#include "hilde/core/types.hpp"
#include "hilde/gas/ideal_gas.hpp"

namespace hilde::boundary {

/// Riemann-invariant far field towards the free stream `free_stream` (primitive state).
template <int D, int S = 0>
struct CharacteristicFarField {
  typename gas::IdealGas<D, S>::Primitive free_stream;

  [[nodiscard]] typename gas::IdealGas<D, S>::Conserved ghost(const typename gas::IdealGas<D, S>::Conserved& /*mirror*/,
                                                              const typename gas::IdealGas<D, S>::Conserved& first,
                                                              const BoundaryFace<D>& face,
                                                              const gas::IdealGas<D, S>& gas) const {
    const auto wi = gas.to_primitive(first);
    const auto& wf = free_stream;
    const auto& n = face.outward_normal;
    const Real g = gas.gamma();
    const Real ci = gas.sound_speed(wi), cf = gas.sound_speed(wf);
    const Real uni = (wi.u - face.velocity).dot(n), unf = (wf.u - face.velocity).dot(n);
    typename gas::IdealGas<D, S>::Primitive wb;
    if (uni >= ci) return first;           // supersonic outflow: all from inside
    if (unf <= -cf) return gas.to_conserved(wf);  // supersonic inflow: all from outside
    const Real r_out = uni + 2 * ci / (g - 1);  // leaves the domain: from inside
    const Real r_in = unf - 2 * cf / (g - 1);   // enters the domain: from outside
    const Real un = 0.5 * (r_out + r_in);
    const Real c = 0.25 * (g - 1) * (r_out - r_in);
    const auto& donor = un > 0 ? wi : wf;  // outflow: entropy and tangential state from inside
    const Real entropy = donor.p / std::pow(donor.rho, g);
    wb.rho = std::pow(c * c / (g * entropy), 1 / (g - 1));
    wb.p = wb.rho * c * c / g;
    const Real und = (donor.u - face.velocity).dot(n);
    wb.u = donor.u + (un - und) * n;
    wb.phi = donor.phi;
    return gas.to_conserved(wb);
  }
};

static_assert(GhostBoundary<CharacteristicFarField<2>, gas::IdealGas<2>>);

}  // namespace hilde::boundary
