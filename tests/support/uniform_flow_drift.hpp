// The GCL check of the moving-grid tests (2D: tests/unit/mesh/test_rigid_motion.cpp, 3D:
// tests/regression/test_gcl_3d.cpp): a uniform flow through dual-time steps of a rigidly moving
// grid, and how far it drifts.
#pragma once

#include <algorithm>
#include <array>
#include <utility>

#include "hilde/core/types.hpp"
#include "hilde/mesh/block_topology.hpp"
#include "hilde/time/implicit_options.hpp"

namespace hilde::testing {

/// Largest |Q - Q_inf| over all cells after `steps` BDF dual-time steps (dt 0.05, 6 inner
/// iterations at pseudo CFL 50, no ramp) of the grid moved by motion_at(t) (a mesh::RigidMotion),
/// from the uniform free stream w.
template <class Solver, class MotionAt, class... Phys>
Real uniform_flow_drift(mesh::MultiBlockGrid<Solver::dim> grid, const typename Solver::Primitive& w, MotionAt&& motion_at,
                        int steps, Phys... phys) {
  constexpr int D = Solver::dim;
  Solver s(std::move(grid), w, {}, {}, {}, {}, {}, {}, phys...);
  time::ImplicitOptions io;
  io.cfl = 50;
  io.cfl_ramp = 0;
  time::DualTimeOptions dto;
  dto.dt = 0.05;
  dto.max_inner = 6;
  dto.min_inner = 6;
  s.start_physical_time();
  const auto q_inf = s.gas().to_conserved(w);
  Real drift = 0;
  for (int n = 0; n < steps; ++n) {
    s.set_motion(motion_at((n + 1) * dto.dt));
    s.dual_time_step(dto, io);
    for (int b = 0; b < s.blocks(); ++b)
      field::for_each_cell<D>(s.geometry(b).cells(), [&](const std::array<Index, D>& i) {
        drift = std::max(drift, (s.cell(b, i) - q_inf).cwiseAbs().maxCoeff());
      });
  }
  return drift;
}

}  // namespace hilde::testing
