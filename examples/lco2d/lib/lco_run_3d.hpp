// The pieces of the coupled loop (lco_run_impl.hpp) that only lco3d's runs use: the RANS/LES
// switch of a DES run as snapshot arrays, and the start from an lco2d checkpoint extruded over the
// span (startup.from_2d).
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "hilde/core/types.hpp"
#include "hilde/io/vtk.hpp"
#include "hilde/solver/block_field.hpp"

namespace hilde::examples::lco2d_detail {

/// The RANS/LES switch of a DES run as two more cell arrays per block: "des_les" (1 where the
/// length scale is below the wall distance) and "des_fd" (DDES's shielding f_d; 0 in RANS), from
/// the solver's per-cell values in cell order (last axis fastest) into VTK's order.
template <int D>
void add_des_switch(std::vector<std::vector<io::VtkArray>>& fields, const std::vector<solver::BlockField<D>>& state,
                    const std::vector<std::vector<Real>>& sw) {
  for (std::size_t l = 0; l < fields.size(); ++l) {
    const auto n = state[l].cells();
    auto flat = [&](const std::array<Index, D>& i) {
      Index o = 0;
      for (int d = 0; d < D; ++d) o = o * n[d] + i[d];
      return std::size_t(o);
    };
    for (int part = 0; part < 2; ++part)
      fields[l].push_back(io::make_cell_array<D>(part == 0 ? "des_les" : "des_fd", 1, n,
                                                 [&](const std::array<Index, D>& i, Real* o) { o[0] = sw[l][2 * flat(i) + std::size_t(part)]; }));
  }
}

/// lco3d's start from an lco2d checkpoint of the same section case: its time levels extruded over
/// the span (the 2D block b fills the 3D blocks b * span_blocks + m), plus a spanwise velocity
/// w = amplitude U_inf sin(2 pi z / span) at constant pressure; the structure, the phase and the
/// history go on from the checkpoint.
struct SectionStart {
  std::string checkpoint;  ///< empty: none
  Real amplitude = 0;
  Real span = 1;
  int span_blocks = 1;
};

/// The 2D fields f2 (conserved, 2 + 2 + S per cell) extruded into fields shaped as f3 (3 + 2 + S).
template <int S, class Geometry>
void extrude_fields(const std::vector<solver::BlockField<2>>& f2, std::vector<solver::BlockField<3>>& f3,
                    const std::vector<Geometry>& geometry, const SectionStart& st, Real u_inf) {
  constexpr Real two_pi = 2 * 3.14159265358979323846;
  for (std::size_t b = 0; b < f3.size(); ++b) {
    const auto& src = f2[b / std::size_t(st.span_blocks)];
    auto& dst = f3[b];
    solver::for_each_cell<3>(dst.cells(), [&](const std::array<Index, 3>& i) {
      const Real* q = src.cell({i[0], i[1]});
      Real* o = dst.cell(i);
      const Real w = st.amplitude * u_inf * std::sin(two_pi * geometry[b].centroid(i)[2] / st.span);
      o[0] = q[0];
      o[1] = q[1];
      o[2] = q[2];
      o[3] = q[0] * w;
      o[4] = q[3] + 0.5 * q[0] * w * w;  // the same pressure
      for (int k = 0; k < S; ++k) o[5 + k] = q[4 + k];
    });
  }
}

}  // namespace hilde::examples::lco2d_detail
