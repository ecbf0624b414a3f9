// lco3d's configuration "weno5_lde" with SA: the only TU that instantiates this 3D MultiBlockSolver
// (docs/contributing.md, "One configuration per TU").
#include "lco3d/lib/solver3d.hpp"

template class hilde::solver::MultiBlockSolver<3, hilde::reconstruction::Weno5, hilde::flux::LowDiffusionECusp,
                                               hilde::time::SspRk3, 1, hilde::parallel::SerialCommunicator,
                                               hilde::examples::lco3d::Rans3d>;
