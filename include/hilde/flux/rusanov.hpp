// Rusanov (local Lax-Friedrichs) flux: F = (F_L + F_R)/2 - s_max (Q_R - Q_L)/2,
// s_max = max over both sides of |U| + c |l| (Rusanov 1961). Robust and very dissipative.
#pragma once

#include <algorithm>
#include <cmath>

#include "hilde/core/types.hpp"
#include "hilde/flux/concepts.hpp"
#include "hilde/flux/physical_flux.hpp"
#include "hilde/gas/ideal_gas.hpp"

namespace hilde::flux {

/// Local Lax-Friedrichs flux on a moving face.
struct Rusanov {
  template <int D, int S>
  [[nodiscard]] typename gas::IdealGas<D, S>::Conserved operator()(const typename gas::IdealGas<D, S>::Conserved& ql,
                                                                   const typename gas::IdealGas<D, S>::Conserved& qr,
                                                                   const FaceGeometry<D>& face,
                                                                   const gas::IdealGas<D, S>& gas) const {
    using G = gas::IdealGas<D, S>;
    const auto wl = gas.to_primitive(ql);
    const auto wr = gas.to_primitive(qr);
    const Real area = face.area();
    const Real sl = std::abs(face.lt + face.normal.dot(wl.u)) + gas.sound_speed(wl) * area;
    const Real sr = std::abs(face.lt + face.normal.dot(wr.u)) + gas.sound_speed(wr) * area;
    const Real s = std::max(sl, sr);
    return 0.5 * (physical_flux<G>(wl, face, gas) + physical_flux<G>(wr, face, gas) - s * (qr - ql));
  }
};

static_assert(InviscidFlux<Rusanov, gas::IdealGas<1>>);
static_assert(InviscidFlux<Rusanov, gas::IdealGas<2, 1>>);

}  // namespace hilde::flux
