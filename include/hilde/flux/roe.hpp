// Roe's approximate Riemann solver (Roe 1981, doi:10.1016/0021-9991(81)90128-5) on a moving face:
// F = (F_L + F_R)/2 - |A_hat| (Q_R - Q_L)/2 with eigenvalues shifted by the grid speed l_t and
// Harten's entropy fix on the acoustic waves; passive scalars travel with the entropy/shear wave.
#pragma once

#include <cmath>

#include "hilde/core/types.hpp"
#include "hilde/flux/concepts.hpp"
#include "hilde/flux/entropy_fix.hpp"
#include "hilde/flux/physical_flux.hpp"
#include "hilde/gas/ideal_gas.hpp"

namespace hilde::flux {

/// Roe flux with an entropy fix policy (default Harten, coefficient 0.1).
template <class Fix = HartenEntropyFix>
struct RoeFlux {
  Fix entropy_fix{};

  template <int D, int S>
  [[nodiscard]] typename gas::IdealGas<D, S>::Conserved operator()(const typename gas::IdealGas<D, S>::Conserved& ql,
                                                                   const typename gas::IdealGas<D, S>::Conserved& qr,
                                                                   const FaceGeometry<D>& face,
                                                                   const gas::IdealGas<D, S>& gas) const {
    using G = gas::IdealGas<D, S>;
    using L = typename G::layout;
    using Vec = Eigen::Matrix<Real, D, 1>;
    const auto wl = gas.to_primitive(ql);
    const auto wr = gas.to_primitive(qr);
    const Real area = face.area();
    const Vec n = face.normal / area;
    const Real vt = face.lt / area;  // grid-speed contribution per unit area

    const Real sl = std::sqrt(wl.rho), sr = std::sqrt(wr.rho);
    const Real wgt = 1.0 / (sl + sr);
    const Vec u = (sl * wl.u + sr * wr.u) * wgt;
    const Real h = (sl * gas.total_enthalpy(wl) + sr * gas.total_enthalpy(wr)) * wgt;
    const Real rho = sl * sr;
    const Real q2 = u.squaredNorm();
    const Real c = std::sqrt((gas.gamma() - 1.0) * (h - 0.5 * q2));
    const Real qn = n.dot(u);
    const Real un = qn + vt;

    const Real dp = wr.p - wl.p, drho = wr.rho - wl.rho;
    const Vec du = wr.u - wl.u;
    const Real dun = n.dot(du);
    const Real a1 = (dp - rho * c * dun) / (2 * c * c);
    const Real a3 = (dp + rho * c * dun) / (2 * c * c);
    const Real a2 = drho - dp / (c * c);
    const Vec dut = du - dun * n;  // shear jump

    const Real radius = std::abs(un) + c;
    const Real l1 = entropy_fix(un - c, radius);
    const Real l2 = std::abs(un);
    const Real l3 = entropy_fix(un + c, radius);

    typename G::Conserved diss;
    diss[L::rho] = l1 * a1 + l2 * a2 + l3 * a3;
    for (int d = 0; d < D; ++d)
      diss[L::mom(d)] = l1 * a1 * (u[d] - c * n[d]) + l2 * (a2 * u[d] + rho * dut[d]) + l3 * a3 * (u[d] + c * n[d]);
    diss[L::energy] = l1 * a1 * (h - c * qn) + l2 * (a2 * 0.5 * q2 + rho * u.dot(dut)) + l3 * a3 * (h + c * qn);
    for (int k = 0; k < S; ++k) {
      const Real phi = (sl * wl.phi[k] + sr * wr.phi[k]) * wgt;
      diss[L::scalar(k)] = (l1 * a1 + l2 * a2 + l3 * a3) * phi + l2 * rho * (wr.phi[k] - wl.phi[k]);
    }
    return 0.5 * (physical_flux<G>(wl, face, gas) + physical_flux<G>(wr, face, gas) - area * diss);
  }
};

using Roe = RoeFlux<HartenEntropyFix>;

static_assert(InviscidFlux<Roe, gas::IdealGas<1>>);
static_assert(InviscidFlux<Roe, gas::IdealGas<2, 1>>);

}  // namespace hilde::flux
