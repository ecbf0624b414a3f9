// Residual forms of a Cartesian block: how the face flux of a finite-volume cell is formed.
//  - DimensionByDimension: the paper's scheme. One flux per face from states reconstructed along
//    the grid line; formally 2nd order in multi-D for nonlinear problems (Zhang, Zhang & Shu 2011).
//  - TransverseCorrected: keeps WENO5's order in 2D on smooth flow by a 6th-order transverse
//    deconvolution of the cell averages to line values, point fluxes at face centres, and a
//    6th-order transverse average of those fluxes back to face averages (the approach of
//    Buchmueller & Helzel, J. Sci. Comput. 61 (2014), doi:10.1007/s10915-014-9825-1, taken here to
//    6th-order corrections). For smooth solutions; near shocks the linear corrections may overshoot.
#pragma once

namespace hilde::solver {

/// The paper's dimension-by-dimension residual (default).
struct DimensionByDimension {
  static constexpr int ghost_layers = 0;  // no more than the reconstruction needs
  static constexpr bool multi_d_high_order = false;
};

/// High-order multi-D residual by transverse corrections (2D Cartesian blocks).
struct TransverseCorrected {
  static constexpr int ghost_layers = 4;  // delta^4 of the deconvolved rows two lines out
  static constexpr bool multi_d_high_order = true;
};

}  // namespace hilde::solver
