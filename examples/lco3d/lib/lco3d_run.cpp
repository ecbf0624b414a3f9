// lco3d: the section's problem (steady_airfoil's set-up), extruded, and lco2d's coupled loop with
// the 3D solver (instantiated in solver3d_rans_weno5_lde.cpp): this TU instantiates only the
// coupling around it.
#include <fmt/format.h>

#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "lco2d/lib/lco_run_impl.hpp"
#include "lco3d/lco3d.hpp"
#include "lco3d/lib/solver3d.hpp"

namespace hilde::examples {

Lco2dResult run_lco3d(const Lco3dConfig& cfg, const LcoHooks& hooks, const std::string& restart) {
  SteadyAirfoilConfig a = cfg.base.airfoil;
  a.alpha_deg = 0;
  a.moment_x = cfg.base.elastic_axis;
  AirfoilHooks ah;
  ah.message = hooks.message;
  const detail::AirfoilProblem pb = detail::make_airfoil_problem(a, ah);
  const mesh::MultiBlockGrid<3> grid = mesh::extrude(pb.grid, cfg.span);
  if (hooks.message)
    hooks.message(fmt::format("{}; span {:.4g} c, {}; {} + Central4, "
                              "turbulence {}, dual time dt = {}, {} coupling with the {} structure; M = {}, Re = {:.4g}; "
                              "elastic axis at ({:.4f}, {:.4f})",
                              pb.ni > 0 ? fmt::format("{} blocks ({} x {} x {}), {} cells ({} x {} x {})", grid.size(),
                                                      a.blocks[0], a.blocks[1], cfg.span.blocks,
                                                      (pb.ni - 1) * (pb.nj - 1) * (cfg.span.nodes - 1), pb.ni - 1,
                                                      pb.nj - 1, cfg.span.nodes - 1)
                                        : fmt::format("{} blocks ({} x {} along the span), {} cells", grid.size(),
                                                      pb.grid.size(), cfg.span.blocks, detail::cells_of(grid)),
                              cfg.span.span,
                              cfg.span.boundary == mesh::SpanBoundary::periodic ? "periodic" : "slip-wall ends",
                              airfoil_scheme_label(a.scheme), turbulence_key(cfg.turbulence), cfg.base.dt, cfg.base.full_coupling ? "full" : "loose",
                              structure_kind_key(cfg.base.structure), a.mach, a.flow_reynolds, pb.x_ref, pb.y_ref));
  const lco3d::Rans3d physics{detail::airfoil_rans(a).transport, turbulence::SpalartAllmarasHybrid(cfg.turbulence, cfg.des)};
  return lco2d_detail::run_with<lco3d::RansSolver3dLDE>(cfg.base, hooks, restart, pb, grid, span_fingerprint(cfg),
                                                         gas::IdealGas<3, 1>(a.gamma), reconstruction::Weno5(a.weno_epsilon),
                                                         flux::LowDiffusionECusp{}, physics,
                                                         lco2d_detail::SectionStart{cfg.from_2d, cfg.span_perturbation,
                                                                                    cfg.span.span, cfg.span.blocks});
}

}  // namespace hilde::examples
