// WENO5 + LDE + SSP-RK3 with the transverse-corrected residual form (solver/residual_form.hpp),
// the vortex study's high-order multi-D variant, instantiated here once.
#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/residual_form.hpp"
#include "isentropic_vortex/lib/run_vortex_impl.hpp"

template class hilde::solver::CartesianSolver<2, hilde::reconstruction::Weno5, hilde::flux::LowDiffusionECusp,
                                              hilde::time::SspRk3, 0, hilde::solver::TransverseCorrected>;

namespace hilde::examples::detail {
VortexRun run_vortex_weno5_lde_tc(const VortexConfig& cfg) {
  using Solver = solver::CartesianSolver<2, reconstruction::Weno5, flux::LowDiffusionECusp, time::SspRk3, 0,
                                         solver::TransverseCorrected>;
  return run_vortex_with<Solver>(VortexScheme::weno5_lde_tc, cfg,
                                 reconstruction::Weno5(cfg.weno_epsilon, cfg.weno_exponent), flux::LowDiffusionECusp{});
}
}  // namespace hilde::examples::detail
