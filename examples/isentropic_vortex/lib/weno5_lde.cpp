// The WENO5 + LDE + SSP-RK3 solver of the vortex study, instantiated here once.
#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "isentropic_vortex/lib/run_vortex_impl.hpp"

template class hilde::solver::CartesianSolver<2, hilde::reconstruction::Weno5, hilde::flux::LowDiffusionECusp>;

namespace hilde::examples::detail {
VortexRun run_vortex_weno5_lde(const VortexConfig& cfg) {
  using Solver = solver::CartesianSolver<2, reconstruction::Weno5, flux::LowDiffusionECusp>;
  return run_vortex_with<Solver>(VortexScheme::weno5_lde, cfg,
                                 reconstruction::Weno5(cfg.weno_epsilon, cfg.weno_exponent), flux::LowDiffusionECusp{});
}
}  // namespace hilde::examples::detail
