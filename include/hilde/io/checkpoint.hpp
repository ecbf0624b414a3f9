// The pieces of an exact-restart checkpoint on a binary archive (io/binary_archive.hpp): magic
// markers, the flow's block fields and time levels (solver::MultiBlockSolver::TimeLevels: every
// block's raw field, ghosts included), the 2-DOF structure's checkpoint, and runs of plain records
// (a history). A file built from them restarts a run bit for bit (tests/regression/test_lco2d.cpp);
// the layout of each piece is fixed, so files written by earlier versions still read.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "hilde/io/binary_archive.hpp"
#include "hilde/field/block_field.hpp"
#include "hilde/structure/pitch_plunge_2dof.hpp"

namespace hilde::io {

/// A 16-character file marker (15 characters and the terminating zero), written at both ends of a
/// checkpoint: the start says what the file is, the end that it is whole.
using Magic = char[16];

inline void put_magic(BinaryWriter& w, const Magic& m) {
  for (char ch : m) w.put(ch);
}
/// Reads 16 characters and fails with `why` when they are not `m`.
inline void expect_magic(BinaryReader& r, const Magic& m, const char* what, const std::string& why) {
  char got[16];
  for (char& ch : got) ch = r.get<char>(what);
  if (std::memcmp(got, m, 16) != 0) r.fail(why);
}

/// Fields of a set of blocks: their count, then each block's raw values (ghosts included).
template <int D>
void put_fields(BinaryWriter& w, const std::vector<field::BlockField<D>>& st) {
  w.put<std::uint64_t>(st.size());
  for (const auto& f : st) w.put_reals(f.raw(), f.size());
}
/// Reads what put_fields wrote into fields shaped as `shape`; zero blocks give an empty set (a time
/// level that does not exist yet). Fails when the blocks or their sizes differ from `shape`.
template <int D>
void get_fields(BinaryReader& r, std::vector<field::BlockField<D>>& st, const std::vector<field::BlockField<D>>& shape,
                const char* what) {
  const auto n = r.get<std::uint64_t>(what);
  if (n == 0) {
    st.clear();
    return;
  }
  if (n != shape.size())
    r.fail(std::string(what) + ": " + std::to_string(n) + " blocks, this case has " + std::to_string(shape.size()));
  st = shape;
  for (auto& f : st) r.get_reals(f.raw(), f.size(), what);
}

/// The flow's time levels (u, q^n, q^{n-1}, time, steps, iterations), e.g.
/// solver::MultiBlockSolver::TimeLevels.
template <class Levels>
void put_time_levels(BinaryWriter& w, const Levels& lv) {
  put_fields(w, lv.u);
  put_fields(w, lv.qn);
  put_fields(w, lv.qnm1);
  w.put(lv.time);
  w.put(lv.steps);
  w.put(lv.iterations);
}
/// Reads time levels into `lv`, whose u gives the shape of the blocks (take it from the solver's
/// time_levels()).
template <class Levels>
void get_time_levels(BinaryReader& r, Levels& lv) {
  const auto shape = lv.u;
  get_fields(r, lv.u, shape, "state");
  get_fields(r, lv.qn, shape, "level n");
  get_fields(r, lv.qnm1, shape, "level n-1");
  lv.time = r.get<decltype(lv.time)>("time");
  lv.steps = r.get<decltype(lv.steps)>("steps");
  lv.iterations = r.get<decltype(lv.iterations)>("iterations");
}

/// The 2-DOF structure's state and time levels.
inline void put_structure(BinaryWriter& w, const structure::PitchPlunge2Dof::Checkpoint& ck) {
  for (int k = 0; k < 4; ++k) w.put(ck.state[k]);
  for (int k = 0; k < 4; ++k) w.put(ck.state_n[k]);
  for (int k = 0; k < 4; ++k) w.put(ck.state_nm1[k]);
  w.put(ck.bdf2_available);
  w.put(ck.steps);
  w.put(ck.time);
  w.put(ck.dt);
}
inline structure::PitchPlunge2Dof::Checkpoint get_structure(BinaryReader& r) {
  structure::PitchPlunge2Dof::Checkpoint ck;
  for (int k = 0; k < 4; ++k) ck.state[k] = r.get<Real>("structure");
  for (int k = 0; k < 4; ++k) ck.state_n[k] = r.get<Real>("structure");
  for (int k = 0; k < 4; ++k) ck.state_nm1[k] = r.get<Real>("structure");
  ck.bdf2_available = r.get<bool>("structure");
  ck.steps = r.get<Index>("structure");
  ck.time = r.get<Real>("structure");
  ck.dt = r.get<Real>("structure");
  return ck;
}

/// A run of trivially copyable records (history rows): their count, then each record's bytes.
template <class T>
void put_records(BinaryWriter& w, const std::vector<T>& rows) {
  static_assert(std::is_trivially_copyable_v<T>);
  w.put<std::uint64_t>(rows.size());
  for (const auto& x : rows) w.put(x);
}
template <class T>
std::vector<T> get_records(BinaryReader& r, const char* what) {
  const auto n = r.get<std::uint64_t>(what);
  std::vector<T> rows;
  for (std::uint64_t k = 0; k < n; ++k) rows.push_back(r.get<T>(what));
  return rows;
}

}  // namespace hilde::io
