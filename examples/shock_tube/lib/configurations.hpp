// Entry points of the instantiated shock-tube solver configurations, one per lib/solver_<key>.cpp.
// Light on purpose: the facade includes this, not the solver headers.
#pragma once

#include "shock_tube/shock_tube.hpp"

namespace hilde::examples::shock_tube::detail {

Run simulate_weno5_lde(const Problem& problem, long n_cells, double cfl);
Run simulate_weno5_roe(const Problem& problem, long n_cells, double cfl);
Run simulate_muscl_roe(const Problem& problem, long n_cells, double cfl);

}  // namespace hilde::examples::shock_tube::detail
