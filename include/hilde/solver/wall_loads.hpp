// Wall loads of a multi-block flow: the surface data of every wall face (position, normal, area,
// pressure and c_p from the first cell, wall shear on no-slip walls of viscous runs) gathered in
// global block order, and the integrated force and moment coefficients. Operators over a BlockSet
// and its fields (solver/block_set.hpp); MultiBlockSolver::surface and ::forces call them.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "hilde/core/types.hpp"
#include "hilde/mesh/block_topology.hpp"
#include "hilde/solver/block_set.hpp"

namespace hilde::solver {

/// Integrated aerodynamic coefficients (per unit span, reference length `chord`; in 3D over the
/// reference area chord x span).
struct ForceCoefficients {
  Real cx = 0, cy = 0;  ///< force along x and y over q_inf chord (3D: q_inf chord span)
  Real cl = 0, cd = 0;  ///< lift and drag, perpendicular / parallel to the free stream (in the x-y plane)
  Real cm = 0;          ///< pitching moment about the reference point (the z axis through it), nose-up positive
  Real cz = 0;          ///< 3D: the force along z (side force) over q_inf chord span; 0 in 2D
};

/// One wall face: position, outward (into the fluid) area vector, pressure coefficient. The z
/// components are those of 3D grids (0 in 2D).
struct SurfacePoint {
  Real x = 0, y = 0;
  Real nx = 0, ny = 0;  ///< unit normal into the fluid
  Real area = 0;
  Real p = 0, cp = 0;
  int block = 0;
  Index index = 0;  ///< cell index along the wall (3D: the face's flat index within its block side)
  /// Wall shear stress on the body (no-slip walls of viscous runs, else 0), over q_inf:
  /// (mu/Re) (u_1 - u_wall)_tangential / d_1 from the first cell (centroid distance d_1).
  Real tau_x = 0, tau_y = 0;
  Real cf = 0;  ///< |tau| signed by the tangential velocity along the free-stream direction
  Real z = 0, nz = 0, tau_z = 0;
};

/// Wall faces of every block side of kind slip_wall or no_slip_wall (2D and 3D), pressure taken
/// in the first cell (first-order extrapolation to the wall). Collective: every rank gets the
/// whole surface, in global block order, the same values as one process would get.
/// \param physics Euler, NavierStokes or Rans (solver/physics.hpp): the shear needs its transport
template <int D, class C, class Gas, class Physics>
std::vector<SurfacePoint> wall_surface(const BlockSet<D, C>& bs, const std::vector<field::BlockField<D>>& u,
                                       const Gas& gas, const typename Gas::Primitive& free_stream,
                                       const Physics& physics) {
  static_assert(D == 2 || D == 3, "wall_surface(): 2D and 3D grids");
  using Vector = Eigen::Matrix<Real, D, 1>;
  using Conserved = typename Gas::Conserved;
  using CellIndex = std::array<Index, D>;
  // x (D), n (D), area, p, cp, block, index, tau (D), cf: in 2D the order of SurfacePoint
  constexpr int fields = 3 * D + 6;
  std::vector<Real> mine;
  const Real q_inf = 0.5 * free_stream.rho * free_stream.u.squaredNorm();
  for (int l = 0; l < bs.local_blocks(); ++l) {
    const int b = bs.global_id(l);
    const auto& geo = bs.geometry(l);
    const auto& sides = bs.grid().sides[std::size_t(b)];
    for (int a = 0; a < D; ++a)
      for (mesh::Side s : {mesh::Side::low, mesh::Side::high}) {
        if (!BlockSet<D, C>::is_wall(sides(a, s).kind)) continue;
        CellIndex ext = geo.cells();
        ext[a] = 1;  // the cells of the side, visited with the last axis fastest
        Index k = 0;
        field::for_each_cell<D>(ext, [&](const CellIndex& side_cell) {
          CellIndex c = side_cell, f = side_cell;
          c[a] = s == mesh::Side::low ? 0 : geo.cells()[a] - 1;
          f[a] = s == mesh::Side::low ? 0 : geo.cells()[a];
          const auto& face = geo.face(a, f);
          const Vector xm = geo.face_centre(a, f);
          const Real sign = s == mesh::Side::low ? 1.0 : -1.0;  // into the fluid
          const Real area = face.area();
          const auto w = gas.to_primitive(Conserved(Eigen::Map<const Conserved>(u[std::size_t(l)].cell(c))));
          const Real p = w.p;
          const Vector nh = sign * face.normal / area;
          Vector tau = Vector::Zero();
          Real cf = 0;
          if constexpr (Physics::viscous) {
            if (sides(a, s).kind == mesh::SideKind::no_slip_wall) {
              const auto& tr = physics.transport;
              const Real mu = tr.viscosity(tr.temperature(w.rho, w.p));
              const Real dist = (geo.centroid(c) - xm).dot(nh);
              const Vector uw = geo.face_velocity(a, f);
              Vector ut = w.u - uw;
              ut -= ut.dot(nh) * nh;
              tau = mu * ut / dist / q_inf;
              const Vector e = free_stream.u.normalized();
              cf = (ut.dot(e) >= 0 ? 1.0 : -1.0) * tau.norm();
            }
          }
          for (int d = 0; d < D; ++d) mine.push_back(xm[d]);
          for (int d = 0; d < D; ++d) mine.push_back(nh[d]);
          const Real mid[5] = {area, p, (p - free_stream.p) / q_inf, Real(b), Real(k++)};
          mine.insert(mine.end(), mid, mid + 5);
          for (int d = 0; d < D; ++d) mine.push_back(tau[d]);
          mine.push_back(cf);
        });
      }
  }
  std::vector<int> per_block(std::size_t(bs.blocks()), 0);
  for (int b = 0; b < bs.blocks(); ++b) per_block[std::size_t(b)] = fields * static_cast<int>(bs.wall_faces(b));
  const std::vector<Real> all = bs.gather_by_block(mine, per_block);
  std::vector<SurfacePoint> out(all.size() / fields);
  for (std::size_t m = 0; m < out.size(); ++m) {
    const Real* r = all.data() + m * fields;
    SurfacePoint& sp = out[m];
    sp.x = r[0];
    sp.y = r[1];
    sp.nx = r[D];
    sp.ny = r[D + 1];
    if constexpr (D == 3) {
      sp.z = r[2];
      sp.nz = r[5];
    }
    r += 2 * D;
    sp.area = r[0];
    sp.p = r[1];
    sp.cp = r[2];
    sp.block = static_cast<int>(r[3]);
    sp.index = static_cast<Index>(r[4]);
    sp.tau_x = r[5];
    sp.tau_y = r[6];
    if constexpr (D == 3) sp.tau_z = r[7];
    sp.cf = r[5 + D];
  }
  return out;
}

/// The z extent of the wall nodes of a grid (its slip and no-slip wall sides): the span of an
/// extruded wing section, the reference span of its forces. 0 without walls.
template <int D>
[[nodiscard]] Real wall_span(const mesh::MultiBlockGrid<D>& grid) {
  if constexpr (D < 3) {
    return 0;
  } else {
    Real lo = std::numeric_limits<Real>::infinity(), hi = -lo;
    for (int b = 0; b < grid.size(); ++b) {
      const auto& g = grid.blocks[std::size_t(b)];
      for (int a = 0; a < D; ++a)
        for (mesh::Side s : {mesh::Side::low, mesh::Side::high}) {
          const auto k = grid.sides[std::size_t(b)](a, s).kind;
          if (k != mesh::SideKind::slip_wall && k != mesh::SideKind::no_slip_wall) continue;
          std::array<Index, D> ext{};
          for (int t = 0; t < D; ++t) ext[t] = t == a ? 1 : g.nodes(t);
          field::for_each_cell<D>(ext, [&](std::array<Index, D> n) {
            n[a] = s == mesh::Side::low ? 0 : g.cells(a);
            const Real z = g.node(n)[2];
            lo = std::min(lo, z);
            hi = std::max(hi, z);
          });
        }
    }
    return hi > lo ? hi - lo : 0;
  }
}

/// Pressure (and shear) force and moment of a surface; moment about the z axis through (x_ref,
/// y_ref), nose-up positive; lift and drag relative to the direction of the free-stream velocity
/// (fs_u, in the x-y plane), for the free-stream density fs_rho and pressure fs_p; the reference
/// area chord x span (2D: span 1, per unit span).
template <class Velocity>
ForceCoefficients integrate_forces(const std::vector<SurfacePoint>& surface, Real fs_rho, const Velocity& fs_u, Real fs_p,
                                   Real chord = 1, Real x_ref = 0.25, Real y_ref = 0, Real span = 1) {
  ForceCoefficients c;
  const Real q_inf = 0.5 * fs_rho * fs_u.squaredNorm();
  Real mz = 0;
  for (const auto& p : surface) {
    // the fluid pushes on the body against the normal that points into the fluid
    // pressure pushes against the normal; the shear (over q_inf) drags along the flow
    const Real fx = -(p.p - fs_p) * p.nx * p.area + q_inf * p.tau_x * p.area,
               fy = -(p.p - fs_p) * p.ny * p.area + q_inf * p.tau_y * p.area,
               fz = -(p.p - fs_p) * p.nz * p.area + q_inf * p.tau_z * p.area;
    c.cx += fx;
    c.cy += fy;
    c.cz += fz;
    mz += (p.x - x_ref) * fy - (p.y - y_ref) * fx;
  }
  c.cx /= q_inf * chord * span;
  c.cy /= q_inf * chord * span;
  c.cz /= q_inf * chord * span;
  const Real alpha = std::atan2(fs_u[1], fs_u[0]);
  c.cd = c.cx * std::cos(alpha) + c.cy * std::sin(alpha);
  c.cl = -c.cx * std::sin(alpha) + c.cy * std::cos(alpha);
  c.cm = -mz / (q_inf * chord * chord * span);  // counter-clockwise z-moment is nose-down
  return c;
}

}  // namespace hilde::solver
