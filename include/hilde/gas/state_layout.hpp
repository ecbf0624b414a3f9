// Layout of the conserved-variable vector for 1, 2 or 3 dimensions plus transported scalars.
// Order: rho, rho*u_0 .. rho*u_{D-1}, rho*E, rho*phi_0 .. rho*phi_{S-1}  (docs/conventions.md).
#pragma once

#include "hilde/core/types.hpp"

namespace hilde::gas {

/// Compile-time index map of the conserved vector.
/// \tparam D  space dimension (1, 2, 3)
/// \tparam S  number of extra transported scalars (e.g. 1 for Spalart-Allmaras' rho*nu_tilde)
template <int D, int S = 0>
struct StateLayout {
  static_assert(D >= 1 && D <= 3, "dimension must be 1, 2 or 3");
  static_assert(S >= 0, "number of scalars must be >= 0");
  static constexpr int dim = D;
  static constexpr int n_scalars = S;
  static constexpr int n_vars = D + 2 + S;
  static constexpr int rho = 0;
  static constexpr int energy = D + 1;
  /// index of the momentum component along axis `d`
  static constexpr int mom(int d) { return 1 + d; }
  /// index of the transported scalar `k` (stored as rho*phi_k)
  static constexpr int scalar(int k) { return D + 2 + k; }
  static constexpr int rho_u = 1;
  static constexpr int rho_v = D >= 2 ? 2 : -1;
  static constexpr int rho_w = D >= 3 ? 3 : -1;
};

}  // namespace hilde::gas
