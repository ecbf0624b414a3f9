// The MUSCL (van Leer limiter) + Roe + SSP-RK3 solver of the vortex study, instantiated here once.
#include "hilde/flux/roe.hpp"
#include "hilde/reconstruction/muscl.hpp"
#include "isentropic_vortex/lib/run_vortex_impl.hpp"

template class hilde::solver::CartesianSolver<2, hilde::reconstruction::Muscl<hilde::reconstruction::VanLeer>,
                                              hilde::flux::Roe>;

namespace hilde::examples::detail {
VortexRun run_vortex_muscl_roe(const VortexConfig& cfg) {
  using Solver = solver::CartesianSolver<2, reconstruction::Muscl<reconstruction::VanLeer>, flux::Roe>;
  return run_vortex_with<Solver>(VortexScheme::muscl_roe, cfg, {}, flux::Roe{});
}
}  // namespace hilde::examples::detail
