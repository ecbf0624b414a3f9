// solver::Scheme and solver::FlowSolver: the ghost layers are the widest of the bundle's stencils,
// the gas's scalar count is the turbulence model's, and FlowSolver names exactly the solver types
// the drivers instantiate (so a bundle reuses their compiled configurations).
#include <catch2/catch.hpp>
#include <type_traits>

#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/flux/roe.hpp"
#include "hilde/reconstruction/first_order.hpp"
#include "hilde/reconstruction/muscl.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/scheme.hpp"
#include "hilde/turbulence/des.hpp"
#include "hilde/viscous/central2.hpp"
#include "hilde/viscous/central4.hpp"

using namespace hilde;

namespace {
using reconstruction::Weno5;
using Muscl = reconstruction::Muscl<reconstruction::VanLeer>;
using Lde = flux::LowDiffusionECusp;
using Rans2d = solver::Rans<viscous::Central4>;

// the widest stencil wins, whichever it is
static_assert(solver::Scheme<Weno5, Lde>::ghosts == 3);
static_assert(solver::Scheme<Muscl, flux::Roe>::ghosts == 2);
static_assert(solver::Scheme<Muscl, flux::Roe, Rans2d>::ghosts == 3);  // Central4 is wider than MUSCL
static_assert(solver::Scheme<reconstruction::FirstOrder, flux::Roe, solver::NavierStokes<viscous::Central2>>::ghosts == 1);
static_assert(solver::Scheme<reconstruction::FirstOrder, flux::Roe, solver::NavierStokes<viscous::Central4>>::ghosts == 3);

// the scalars come from the model
static_assert(solver::Scheme<Weno5, Lde>::scalars == 0);
static_assert(solver::Scheme<Weno5, Lde, solver::NavierStokes<viscous::Central4>>::scalars == 0);
static_assert(solver::Scheme<Weno5, Lde, Rans2d>::scalars == 1);
static_assert(std::is_same_v<solver::Scheme<Weno5, Lde, Rans2d>::gas_type<3>, gas::IdealGas<3, 1>>);

// FlowSolver is the solver the drivers spell out (examples/airfoil, examples/lco3d)
static_assert(std::is_same_v<solver::FlowSolver<2, solver::Scheme<Weno5, Lde, Rans2d>>,
                             solver::MultiBlockSolver<2, Weno5, Lde, time::SspRk3, 1, parallel::SerialCommunicator, Rans2d>>);
using Des3d = solver::Rans<viscous::Central4, turbulence::SpalartAllmarasHybrid>;
static_assert(std::is_same_v<solver::FlowSolver<3, solver::Scheme<Weno5, Lde, Des3d>>,
                             solver::MultiBlockSolver<3, Weno5, Lde, time::SspRk3, 1, parallel::SerialCommunicator, Des3d>>);
static_assert(std::is_same_v<solver::FlowSolver<2, solver::Scheme<Weno5, flux::Roe>>,
                             solver::MultiBlockSolver<2, Weno5, flux::Roe>>);
}  // namespace

TEST_CASE("Scheme and FlowSolver: ghost layers, scalars and the solver type of a bundle", "[solver][scheme]") {
  // the checks are the static_asserts above (compile time); the solver keeps the bundle's ghosts
  using S = solver::FlowSolver<2, solver::Scheme<Muscl, flux::Roe, Rans2d>>;
  CHECK(S::ghosts == solver::Scheme<Muscl, flux::Roe, Rans2d>::ghosts);
  CHECK(S::n_vars == 5);
}
