// The 3D solver configurations of lco3d (issue 19): the 2D LCO solver's policies (WENO5, the
// low-diffusion E-CUSP flux, the Shen-Zha 4th-order viscous terms, Spalart-Allmaras) in three
// dimensions, the SA model with its length scale chosen at run time (SA, DES97 or DDES:
// turbulence::SpalartAllmarasHybrid, SA bit for bit in its RANS mode). Each is instantiated once,
// in its own TU (solver3d_rans_weno5_lde.cpp); users of the type include this header and link
// hilde_lco3d_lib.
#pragma once

#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/multiblock_solver.hpp"
#include "hilde/solver/physics.hpp"
#include "hilde/solver/scheme.hpp"
#include "hilde/turbulence/des.hpp"
#include "hilde/viscous/central4.hpp"

namespace hilde::examples::lco3d {

/// RANS / DES physics of the 3D solver: the 2D airfoil drivers' (steady_airfoil's AirfoilRans) with
/// the run-time hybrid length scale.
using Rans3d = solver::Rans<viscous::Central4, turbulence::SpalartAllmarasHybrid>;
/// WENO5 + LDE + Central4 + SA / DES97 / DDES on 3D multi-block grids, one process (OpenMP over the blocks).
using RansSolver3dLDE = solver::FlowSolver<3, solver::Scheme<reconstruction::Weno5, flux::LowDiffusionECusp, Rans3d>>;

}  // namespace hilde::examples::lco3d

extern template class hilde::solver::MultiBlockSolver<3, hilde::reconstruction::Weno5, hilde::flux::LowDiffusionECusp,
                                                      hilde::time::SspRk3, 1, hilde::parallel::SerialCommunicator,
                                                      hilde::examples::lco3d::Rans3d>;
