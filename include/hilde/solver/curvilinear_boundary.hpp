// Physical boundary conditions of curvilinear blocks: for each block side that is not an interface,
// every ghost layer gets the state the side's boundary kernel (boundary/) computes from the
// mirrored interior cell, the first interior cell and the boundary face's unit outward normal.
#pragma once

#include <array>
#include <stdexcept>
#include <string>

#include "hilde/boundary/concepts.hpp"
#include "hilde/boundary/far_field.hpp"
#include "hilde/boundary/no_slip_wall.hpp"
#include "hilde/boundary/slip_wall.hpp"
#include "hilde/core/types.hpp"
#include "hilde/mesh/block_topology.hpp"
#include "hilde/mesh/metrics.hpp"
#include "hilde/solver/block_field.hpp"
#include "hilde/solver/halo.hpp"

namespace hilde::solver {

/// The boundary kernels a block side kind maps to.
template <int D, int S = 0>
struct BoundaryKernels {
  boundary::CharacteristicFarField<D, S> far_field;
  boundary::SlipWall slip_wall;
  boundary::NoSlipAdiabaticWall no_slip_wall;
  boundary::Symmetry symmetry;
};

/// Fills the ghost layers of the physical (non-interface) sides of one block.
template <int D, int S, class Geometry>
void apply_boundaries(BlockField<D>& u, const Geometry& geometry, const mesh::BlockSides<D>& sides,
                      const BoundaryKernels<D, S>& kernels, const gas::IdealGas<D, S>& gas) {
  using G = gas::IdealGas<D, S>;
  using Conserved = typename G::Conserved;
  for (int a = 0; a < D; ++a)
    for (mesh::Side s : {mesh::Side::low, mesh::Side::high}) {
      const mesh::SideSpec& sp = sides(a, s);
      if (sp.is_interface()) continue;
      auto run = [&](const auto& kernel) {
        detail::for_each_side_cell<D>(u, a, s, false, [&](const std::array<Index, D>& i, Index m) {
          std::array<Index, D> mirror = i, first = i, fi = i;
          const bool low = s == mesh::Side::low;
          mirror[a] = low ? m - 1 : u.cells(a) - m;
          first[a] = low ? 0 : u.cells(a) - 1;
          fi[a] = low ? 0 : u.cells(a);
          const auto& face = geometry.face(a, fi);
          boundary::BoundaryFace<D> bf;
          bf.outward_normal = (low ? -1.0 : 1.0) * face.normal / face.area();
          // a face moving with velocity x_t has lt = -x_t . l: its normal velocity
          bf.velocity = -face.lt / face.area() * (face.normal / face.area());
          const Conserved qm = Eigen::Map<const Conserved>(u.cell(mirror));
          const Conserved qf = Eigen::Map<const Conserved>(u.cell(first));
          Eigen::Map<Conserved>(u.cell(i)) = kernel.ghost(qm, qf, bf, gas);
        });
      };
      switch (sp.kind) {
        case mesh::SideKind::far_field: run(kernels.far_field); break;
        case mesh::SideKind::slip_wall: run(kernels.slip_wall); break;
        case mesh::SideKind::no_slip_wall: run(kernels.no_slip_wall); break;
        case mesh::SideKind::symmetry: run(kernels.symmetry); break;
        case mesh::SideKind::interface: break;
      }
    }
}

}  // namespace hilde::solver
