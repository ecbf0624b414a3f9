// The viscous operators' data and set-up on a BlockSet: cell centres with ghosts (mirrored across
// physical sides), the high-order viscous metrics built from them and one viscous residual
// operator per local block; for RANS the eddy viscosity, primitive-variable and source-Jacobian
// fields and the exact wall distance of every cell. Also the viscous part of the implicit face
// coefficients. The turbulence source terms: solver/turbulence_source.hpp.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <string>
#include <vector>

#include "hilde/core/types.hpp"
#include "hilde/mesh/metrics.hpp"
#include "hilde/mesh/wall_distance.hpp"
#include "hilde/solver/block_set.hpp"
#include "hilde/solver/halo.hpp"
#include "hilde/solver/line_gauss_seidel.hpp"
#include "hilde/solver/physics.hpp"
#include "hilde/turbulence/concepts.hpp"
#include "hilde/turbulence/des.hpp"
#include "hilde/viscous/viscous_metrics.hpp"
#include "hilde/viscous/viscous_residual.hpp"

namespace hilde::solver {

namespace detail {
template <class P, bool = P::turbulent>
struct DiffusionOf {
  using type = viscous::NoScalarDiffusion;
};
template <class P>
struct DiffusionOf<P, true> {
  using type = ModelDiffusion<typename P::model_type>;
};
}  // namespace detail

/// Viscous operator data of the local blocks; empty for inviscid physics (P::viscous false).
template <int D, class Gas, class P, bool = P::viscous>
struct ViscousData {};
template <int D, class Gas, class P>
struct ViscousData<D, Gas, P, true> {
  using Field = field::BlockField<D>;
  using Scheme = typename P::scheme_type;
  using Diffusion = typename detail::DiffusionOf<P>::type;
  std::vector<Field> centres;  ///< cell-centre coordinates, ghosts and corners included
  std::vector<viscous::ViscousMetrics<D, Scheme>> metrics;
  std::vector<viscous::ViscousResidual<D, Scheme, Gas, typename P::law_type, Diffusion>> ops;
  // turbulence (RANS only)
  std::vector<Field> mu_t;            ///< eddy viscosity (units of mu_inf), ghosts included
  std::vector<Field> prim;            ///< u_1..u_D, rho, phi_1..phi_S, p per cell, ghosts included
  std::vector<Field> source_jacobian; ///< d(source of rho phi_0)/d(rho phi_0) <= 0 per cell
  std::vector<std::vector<Real>> wall_distance;  ///< per interior cell, in cell order
  /// Largest cell spacing Delta per interior cell, in cell order: only for models that read it
  /// (turbulence::needs_cell_size, DES); empty otherwise.
  std::vector<std::vector<Real>> cell_size;
  /// The RANS/LES switch of the last residual, for models with a DES length scale
  /// (turbulence::HasDesLength; empty otherwise): per interior cell in cell order two values,
  /// 1 where the length scale is below the wall distance (LES) else 0, and DDES's f_d.
  std::vector<std::vector<Real>> des_switch;
};

/// Whether the physics P keeps the RANS/LES switch of its cells: a turbulence model with a DES
/// length scale (turbulence::HasDesLength).
template <class P>
inline constexpr bool has_des_switch = [] {
  if constexpr (P::turbulent)
    return turbulence::HasDesLength<typename P::model_type>;
  else
    return false;
}();

/// Cell centres with ghosts: the centroids inside, the neighbours' across interfaces (the same
/// halo exchange as the state, corners included, shifted across translated periodic sides), the mirror images in the boundary face's line
/// (plane) across physical sides; then the high-order viscous metrics from them, the operators,
/// and for RANS the turbulence fields and wall distances. Collective.
template <int Ghosts, int D, class C, class Gas, class P>
ViscousData<D, Gas, P> build_viscous(BlockSet<D, C>& bs, const Gas& gas, const P& physics)
  requires P::viscous
{
  using Vector = Eigen::Matrix<Real, D, 1>;
  using CellIndex = std::array<Index, D>;
  using Field = field::BlockField<D>;
  static_assert(viscous::ghost_layers<typename P::scheme_type> <= Ghosts,
                "MultiBlockSolver: the viscous scheme needs more ghost layers than the reconstruction");
  ViscousData<D, Gas, P> vd;
  auto& c = vd.centres;
  for (const auto& geo : bs.geometry()) {
    c.emplace_back(geo.cells(), Ghosts, D);
    field::for_each_cell<D>(geo.cells(), [&](const CellIndex& i) { Eigen::Map<Vector>(c.back().cell(i)) = geo.centroid(i); });
  }
  auto reflect_sides = [&](bool corners) {
    for (int l = 0; l < bs.local_blocks(); ++l) {
      const auto ls = std::size_t(l);
      const auto& sides = bs.sides(l);
      Field& x = c[ls];
      for (int a = 0; a < D; ++a)
        for (mesh::Side s : {mesh::Side::low, mesh::Side::high}) {
          if (sides(a, s).is_interface()) continue;
          detail::for_each_side_cell<D>(x, a, s, corners, [&](const CellIndex& i, Index m) {
            CellIndex mirror = i, node = i;
            bool corner = false, mine = true;
            for (int t = 0; t < D; ++t) {
              if (t == a) continue;
              const bool lo = i[t] < 0, hi = i[t] >= x.cells(t);
              if (!lo && !hi) continue;
              corner = true;
              if (sides(t, lo ? mesh::Side::low : mesh::Side::high).is_interface() || t > a) mine = false;
              node[t] = lo ? 0 : x.cells(t) - 1;
            }
            if (corners != corner || !mine) return;
            const bool low = s == mesh::Side::low;
            mirror[a] = low ? m - 1 : x.cells(a) - m;
            node[a] = low ? 0 : x.cells(a);
            // the boundary face through its nodes' mean, normal from the metrics
            const Vector xf = bs.geometry(l).face_centre(a, node);
            const Vector nf = bs.geometry(l).face(a, node).normal.normalized();
            const Vector xm = Eigen::Map<const Vector>(x.cell(mirror));
            Eigen::Map<Vector>(x.cell(i)) = xm - 2.0 * (xm - xf).dot(nf) * nf;
          });
        }
    }
  };
  bs.exchange_coordinates(c);
  reflect_sides(false);
  bs.exchange_coordinates(c, true);
  reflect_sides(true);
  for (std::size_t l = 0; l < c.size(); ++l) {
    try {
      vd.metrics.emplace_back(c[l]);
    } catch (const mesh::FoldedGrid& e) {
      throw mesh::FoldedGrid(
          "block " + std::to_string(bs.global_id(int(l))) + ": " + e.what() +
          ". The viscous stencils take the cell centres, mirrored across the block's physical sides (cell "
          "indices outside 0..n-1 are such ghost centres): cells too skewed or stretched at a wall or far-field "
          "side fold their mirror images; smooth or refine the grid near that side (an interior cell: the grid "
          "itself is folded there)");
    }
    if constexpr (P::turbulent)
      vd.ops.emplace_back(physics.scheme, gas, physics.transport, ModelDiffusion<typename P::model_type>{physics.model});
    else
      vd.ops.emplace_back(physics.scheme, gas, physics.transport);
  }
  if constexpr (P::turbulent) {
    constexpr int S = P::model_type::n_scalars;
    // exact distance to the no-slip walls of the whole (global) grid
    const mesh::WallDistance<D> walls(mesh::wall_elements<D>(bs.grid()));
    for (std::size_t l = 0; l < c.size(); ++l) {
      const auto& geo = bs.geometry()[l];
      vd.mu_t.emplace_back(geo.cells(), Ghosts, 1);
      vd.prim.emplace_back(geo.cells(), Ghosts, D + 2 + S);
      vd.source_jacobian.emplace_back(geo.cells(), 0, 1);
      std::vector<Vector> pts;
      field::for_each_cell<D>(geo.cells(), [&](const CellIndex& i) { pts.push_back(geo.centroid(i)); });
      vd.wall_distance.push_back(walls.distances(pts));
      if constexpr (turbulence::needs_cell_size<typename P::model_type>) {
        // Delta = max over the index directions of the distance between the cell's two face centres
        std::vector<Real> delta;
        field::for_each_cell<D>(geo.cells(), [&](const CellIndex& i) {
          Real m = 0;
          for (int a = 0; a < D; ++a) {
            CellIndex hi = i;
            hi[a] += 1;
            m = std::max(m, (geo.face_centre(a, hi) - geo.face_centre(a, i)).norm());
          }
          delta.push_back(m);
        });
        vd.cell_size.push_back(std::move(delta));
      }
      if constexpr (turbulence::HasDesLength<typename P::model_type>)
        vd.des_switch.emplace_back(2 * std::size_t(BlockSet<D, C>::total(geo.cells())), 0.0);
    }
  }
  return vd;
}

/// Viscous part of the implicit face coefficients of local block ls: r_f += 2 nu_f with the
/// viscous spectral radius nu_f = max(4/3, gamma/Pr) (mu/Re) / rho |l|^2 / V at the face's mean
/// state and mean volume (the interior cell's at the block sides).
template <int D, class Gas, class P>
void add_viscous_face_radii(const mesh::CurvilinearGeometry<D>& geo, const field::BlockField<D>& u, const Gas& gas,
                            const P& physics, const ViscousData<D, Gas, P>& vd, std::size_t ls, FaceScalars<D>& r)
  requires P::viscous
{
  using Conserved = typename Gas::Conserved;
  using CellIndex = std::array<Index, D>;
  const auto& tr = physics.transport;
  const Real factor = std::max(4.0 / 3.0, gas.gamma() / tr.prandtl());
  for (int d = 0; d < D; ++d)
    for_each_index_in_box<D>(r.shape(d), [&](const CellIndex& f) {
      CellIndex lo = f;
      lo[d] -= 1;
      const Conserved qm = 0.5 * (Eigen::Map<const Conserved>(u.cell(lo)) + Eigen::Map<const Conserved>(u.cell(f)));
      const auto w = gas.to_primitive(qm);
      Real mu = tr.viscosity(tr.temperature(w.rho, w.p));
      if constexpr (P::turbulent) mu += tr.eddy_viscosity(0.5 * (vd.mu_t[ls].cell(lo)[0] + vd.mu_t[ls].cell(f)[0]));
      Real v = 0;
      int nv = 0;
      if (f[d] > 0) {
        v += geo.volume(lo);
        ++nv;
      }
      if (f[d] < geo.cells()[d]) {
        v += geo.volume(f);
        ++nv;
      }
      v /= nv;
      r(d, f) += 2.0 * factor * mu / w.rho * geo.face(d, f).normal.squaredNorm() / v;
    });
}

}  // namespace hilde::solver
