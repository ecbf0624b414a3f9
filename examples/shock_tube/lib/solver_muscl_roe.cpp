// Shock-tube solver configuration "muscl_roe": MUSCL with the van Leer limiter + Roe with Harten's
// entropy fix, SSP-RK3.
// The only TU that instantiates this CartesianSolver (docs/contributing.md, "One configuration per TU").
#include "hilde/flux/roe.hpp"
#include "hilde/reconstruction/muscl.hpp"
#include "shock_tube/lib/simulate_impl.hpp"

namespace hilde::examples::shock_tube::detail {

Run simulate_muscl_roe(const Problem& problem, long n_cells, double cfl) {
  return simulate_with<reconstruction::Muscl<reconstruction::VanLeer>, flux::Roe>(problem, n_cells, cfl);
}

}  // namespace hilde::examples::shock_tube::detail
