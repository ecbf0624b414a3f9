// The checkpoint magic of the coupled loop (lco_run_impl.hpp), and the pieces of it that only
// lco3d's runs use: the RANS/LES switch of a DES run as snapshot arrays, and the start from an
// lco2d checkpoint extruded over the span (startup.from_2d).
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "hilde/core/types.hpp"
#include "hilde/io/checkpoint.hpp"
#include "hilde/io/vtk.hpp"
#include "hilde/solver/block_field.hpp"
#include "steady_airfoil/lib/run_airfoil_impl.hpp"

namespace hilde::examples::lco2d_detail {

// --- checkpoint file ------------------------------------------------------------------------------
// Binary, native byte order (io/checkpoint.hpp): magic, the case fingerprint, the phase, the flow's
// time levels, the structure's checkpoint and the history so far; then the magic again. Written to
// <file>.tmp and renamed, so a crash or Ctrl-C during the write leaves the previous checkpoint intact.
/// The checkpoint magic of the 2D and 3D drivers: a 3D run does not read a 2D checkpoint as its own.
template <int D>
inline constexpr io::Magic ck_magic = "hilde-lco2d-ck1";
template <>
inline constexpr io::Magic ck_magic<3> = "hilde-lco3d-ck1";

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

/// What an lco2d checkpoint carries beside the flow's levels: the phase (0 forced, 1 free, 2
/// rigid), the structure's checkpoint and the history.
template <class Row>
struct SectionCheckpoint {
  int phase = 0;
  structure::PitchPlunge2Dof::Checkpoint structure{};
  std::vector<Row> history;
};

/// The cells of the 2D section grid.
[[nodiscard]] inline Index section_cells(const detail::AirfoilProblem& pb) {
  Index n = 0;
  for (const auto& g : pb.grid.blocks) n += g.total_cells();
  return n;
}

/// Reads the lco2d checkpoint `section.checkpoint` of the section case whose fingerprint is
/// `expected`, and sets the 3D solver's time levels to its levels extruded over the span
/// (extrude_fields); returns the rest (fails naming the file when it is not an lco2d checkpoint of
/// that case, or damaged).
template <class Row, class Solver>
SectionCheckpoint<Row> start_from_section(Solver& s, const SectionStart& section, const detail::AirfoilProblem& pb,
                                          const std::string& expected) {
  io::BinaryReader in(section.checkpoint);
  io::expect_magic(in, ck_magic<2>, "magic", "startup.from_2d: not an lco2d checkpoint (wrong magic)");
  const std::string f = in.get_string("fingerprint");
  if (f != expected)
    in.fail("startup.from_2d: written for another section case:\n  checkpoint: " + f + "\n  this case:  " + expected);
  SectionCheckpoint<Row> out;
  out.phase = in.get<int>("phase");
  std::vector<solver::BlockField<2>> shape;
  for (const auto& g : pb.grid.blocks) shape.emplace_back(g.cells(), Solver::ghosts, Solver::n_vars - 1);
  std::vector<solver::BlockField<2>> u2, qn2, qnm12;
  io::get_fields(in, u2, shape, "state");
  io::get_fields(in, qn2, shape, "level n");
  io::get_fields(in, qnm12, shape, "level n-1");
  auto levels = s.time_levels();
  levels.time = in.get<decltype(levels.time)>("time");
  levels.steps = in.get<decltype(levels.steps)>("steps");
  levels.iterations = in.get<decltype(levels.iterations)>("iterations");
  constexpr int S = Solver::n_vars - 5;
  const Real u_inf = pb.free_stream.u.norm();
  extrude_fields<S>(u2, levels.u, s.block_set().geometry(), section, u_inf);
  levels.qn = qn2.empty() ? decltype(levels.qn){} : levels.u;
  levels.qnm1 = qnm12.empty() ? decltype(levels.qnm1){} : levels.u;
  if (!qn2.empty()) extrude_fields<S>(qn2, levels.qn, s.block_set().geometry(), section, u_inf);
  if (!qnm12.empty()) extrude_fields<S>(qnm12, levels.qnm1, s.block_set().geometry(), section, u_inf);
  s.restore(std::move(levels));
  out.structure = io::get_structure(in);
  out.history = io::get_records<Row>(in, "history");
  io::expect_magic(in, ck_magic<2>, "end marker", "no end marker: the file is damaged");
  return out;
}

}  // namespace hilde::examples::lco2d_detail
