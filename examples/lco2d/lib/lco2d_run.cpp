// lco2d: the problem of the case and the choice of its solver; the coupled loop is run_with
// (lco_run_impl.hpp), instantiated here for the four 2D solvers steady_airfoil instantiates.
#include <fmt/format.h>

#include <stdexcept>

#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/flux/roe.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "lco2d/lco2d.hpp"
#include "lco2d/lib/lco_run_impl.hpp"
#include "steady_airfoil/lib/run_airfoil_impl.hpp"

namespace hilde::examples {

using lco2d_detail::run_with;

Lco2dResult run_lco2d(const Lco2dConfig& cfg, const LcoHooks& hooks, const std::string& restart) {
  SteadyAirfoilConfig a = cfg.airfoil;
  a.alpha_deg = 0;
  a.moment_x = cfg.elastic_axis;
  AirfoilHooks ah;
  ah.message = hooks.message;
  const detail::AirfoilProblem pb = detail::make_airfoil_problem(a, ah);
  if (cfg.vortex_correction && pb.farfield_distance < vortex_min_farfield)
    throw std::invalid_argument(fmt::format("{}: flow.vortex_correction = true needs the far field at least {} chords "
                                            "from the quarter chord; the grid's is {:.3g} (raise grid.farfield)",
                                            cfg.source, vortex_min_farfield, pb.farfield_distance));
  if (hooks.message)
    hooks.message(fmt::format("{} blocks, {} cells; {} + Central4 + {}, dual time dt = {}, {} coupling with the {} "
                              "structure; M = {}, Re = {:.4g}; elastic axis at ({:.4f}, {:.4f})",
                              pb.grid.size(), detail::cells_of(pb.grid), airfoil_scheme_label(a.scheme),
                              a.rans() ? "SA" : "laminar", cfg.dt,
                              cfg.full_coupling ? "full" : "loose", structure_kind_key(cfg.structure), a.mach,
                              a.flow_reynolds, pb.x_ref, pb.y_ref));
  const reconstruction::Weno5 weno(a.weno_epsilon);
  const bool roe = a.scheme == AirfoilScheme::weno5_roe;
  if (!a.rans()) {
    const auto physics = detail::airfoil_laminar(a);
    return roe ? run_with<detail::LaminarSolverRoe>(cfg, hooks, restart, pb, pb.grid, "", gas::IdealGas<2>(a.gamma), weno, flux::Roe{},
                                                    physics)
               : run_with<detail::LaminarSolverLDE>(cfg, hooks, restart, pb, pb.grid, "", gas::IdealGas<2>(a.gamma), weno,
                                                    flux::LowDiffusionECusp{}, physics);
  }
  const auto physics = detail::airfoil_rans(a);
  return roe ? run_with<detail::RansSolverRoe>(cfg, hooks, restart, pb, pb.grid, "", gas::IdealGas<2, 1>(a.gamma), weno, flux::Roe{},
                                               physics)
             : run_with<detail::RansSolverLDE>(cfg, hooks, restart, pb, pb.grid, "", gas::IdealGas<2, 1>(a.gamma), weno,
                                               flux::LowDiffusionECusp{}, physics);
}

}  // namespace hilde::examples
