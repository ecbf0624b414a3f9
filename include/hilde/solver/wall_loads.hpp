// Wall loads of a multi-block flow: the surface data of every wall face (position, normal, area,
// pressure and c_p from the first cell, wall shear on no-slip walls of viscous runs) gathered in
// global block order (wall_surface, for output), and the force and moment coefficients integrated
// block by block with one small reduction (wall_forces, every inner iteration of a coupled run).
// Operators over a BlockSet and its fields (solver/block_set.hpp); MultiBlockSolver::surface and
// ::forces call them; integrate_forces does the same sums on a surface already gathered.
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
/// (A new Real member goes into detail::surface_reals too, which wall_surface sends.)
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

namespace detail {

/// The Real members of a SurfacePoint, in the order wall_surface sends them (block and index follow).
inline constexpr std::array<Real SurfacePoint::*, 13> surface_reals{
    &SurfacePoint::x,  &SurfacePoint::y,     &SurfacePoint::z,     &SurfacePoint::nx,    &SurfacePoint::ny,
    &SurfacePoint::nz, &SurfacePoint::area,  &SurfacePoint::p,     &SurfacePoint::cp,    &SurfacePoint::tau_x,
    &SurfacePoint::tau_y, &SurfacePoint::tau_z, &SurfacePoint::cf};

/// Calls f(point) for every wall face of the local block l (slip and no-slip wall sides, the cells
/// of each side with the last axis fastest): position, unit normal into the fluid, area, pressure
/// and c_p from the first cell, wall shear on no-slip walls of viscous physics. The one evaluation
/// behind wall_surface and wall_forces, so both see the same numbers bit for bit.
template <int D, class C, class Gas, class Physics, class F>
void for_each_wall_face(const BlockSet<D, C>& bs, int l, const field::BlockField<D>& u, const Gas& gas,
                        const typename Gas::Primitive& free_stream, const Physics& physics, F&& f) {
  using Vector = Eigen::Matrix<Real, D, 1>;
  using Conserved = typename Gas::Conserved;
  using CellIndex = std::array<Index, D>;
  const int b = bs.global_id(l);
  const auto& geo = bs.geometry(l);
  const auto& sides = bs.grid().sides[std::size_t(b)];
  const Real q_inf = 0.5 * free_stream.rho * free_stream.u.squaredNorm();
  for (int a = 0; a < D; ++a)
    for (mesh::Side s : {mesh::Side::low, mesh::Side::high}) {
      if (!BlockSet<D, C>::is_wall(sides(a, s).kind)) continue;
      CellIndex ext = geo.cells();
      ext[a] = 1;  // the cells of the side, visited with the last axis fastest
      Index k = 0;
      field::for_each_cell<D>(ext, [&](const CellIndex& side_cell) {
        CellIndex c = side_cell, fi = side_cell;
        c[a] = s == mesh::Side::low ? 0 : geo.cells()[a] - 1;
        fi[a] = s == mesh::Side::low ? 0 : geo.cells()[a];
        const auto& face = geo.face(a, fi);
        const Vector xm = geo.face_centre(a, fi);
        const Real sign = s == mesh::Side::low ? 1.0 : -1.0;  // into the fluid
        const Real area = face.area();
        const auto w = gas.to_primitive(Conserved(Eigen::Map<const Conserved>(u.cell(c))));
        const Vector nh = sign * face.normal / area;
        Vector tau = Vector::Zero();
        Real cf = 0;
        if constexpr (Physics::viscous) {
          if (sides(a, s).kind == mesh::SideKind::no_slip_wall) {
            const auto& tr = physics.transport;
            const Real mu = tr.viscosity(tr.temperature(w.rho, w.p));
            const Real dist = (geo.centroid(c) - xm).dot(nh);
            const Vector uw = geo.face_velocity(a, fi);
            Vector ut = w.u - uw;
            ut -= ut.dot(nh) * nh;
            tau = mu * ut / dist / q_inf;
            const Vector e = free_stream.u.normalized();
            cf = (ut.dot(e) >= 0 ? 1.0 : -1.0) * tau.norm();
          }
        }
        SurfacePoint sp;
        sp.x = xm[0];
        sp.y = xm[1];
        sp.nx = nh[0];
        sp.ny = nh[1];
        sp.tau_x = tau[0];
        sp.tau_y = tau[1];
        if constexpr (D == 3) {
          sp.z = xm[2];
          sp.nz = nh[2];
          sp.tau_z = tau[2];
        }
        sp.area = area;
        sp.p = w.p;
        sp.cp = (w.p - free_stream.p) / q_inf;
        sp.block = b;
        sp.index = k++;
        sp.cf = cf;
        f(sp);
      });
    }
}

/// The force (x, y, z) and the z moment about (x_ref, y_ref) of one wall face, in units of the
/// pressure (not yet coefficients): the pressure pushes against the normal into the fluid, the
/// shear (over q_inf) drags along the flow.
inline std::array<Real, 4> face_load(const SurfacePoint& p, Real fs_p, Real q_inf, Real x_ref, Real y_ref) {
  const Real fx = -(p.p - fs_p) * p.nx * p.area + q_inf * p.tau_x * p.area,
             fy = -(p.p - fs_p) * p.ny * p.area + q_inf * p.tau_y * p.area,
             fz = -(p.p - fs_p) * p.nz * p.area + q_inf * p.tau_z * p.area;
  return {fx, fy, fz, (p.x - x_ref) * fy - (p.y - y_ref) * fx};
}

/// The coefficients of summed face loads (fx, fy, fz, mz) for the free stream (fs_rho, fs_u).
template <class Velocity>
ForceCoefficients coefficients_of(const std::array<Real, 4>& sum, Real fs_rho, const Velocity& fs_u, Real chord,
                                  Real span) {
  ForceCoefficients c;
  const Real q_inf = 0.5 * fs_rho * fs_u.squaredNorm();
  c.cx = sum[0] / (q_inf * chord * span);
  c.cy = sum[1] / (q_inf * chord * span);
  c.cz = sum[2] / (q_inf * chord * span);
  const Real alpha = std::atan2(fs_u[1], fs_u[0]);
  c.cd = c.cx * std::cos(alpha) + c.cy * std::sin(alpha);
  c.cl = -c.cx * std::sin(alpha) + c.cy * std::cos(alpha);
  c.cm = -sum[3] / (q_inf * chord * chord * span);  // counter-clockwise z-moment is nose-down
  return c;
}

}  // namespace detail

/// Wall faces of every block side of kind slip_wall or no_slip_wall (2D and 3D), pressure taken
/// in the first cell (first-order extrapolation to the wall). Collective: every rank gets the
/// whole surface, in global block order, the same values as one process would get. For output
/// (surface files); the loads of an iteration are wall_forces (no surface is gathered there).
/// \param physics Euler, NavierStokes or Rans (solver/physics.hpp): the shear needs its transport
template <int D, class C, class Gas, class Physics>
std::vector<SurfacePoint> wall_surface(const BlockSet<D, C>& bs, const std::vector<field::BlockField<D>>& u,
                                       const Gas& gas, const typename Gas::Primitive& free_stream,
                                       const Physics& physics) {
  static_assert(D == 2 || D == 3, "wall_surface(): 2D and 3D grids");
  constexpr int fields = int(detail::surface_reals.size()) + 2;  // the Reals, then block and index
  std::vector<Real> mine;
  for (int l = 0; l < bs.local_blocks(); ++l)
    detail::for_each_wall_face(bs, l, u[std::size_t(l)], gas, free_stream, physics, [&](const SurfacePoint& sp) {
      for (Real SurfacePoint::*m : detail::surface_reals) mine.push_back(sp.*m);
      mine.push_back(Real(sp.block));
      mine.push_back(Real(sp.index));
    });
  std::vector<int> per_block(std::size_t(bs.blocks()), 0);
  for (int b = 0; b < bs.blocks(); ++b) per_block[std::size_t(b)] = fields * static_cast<int>(bs.wall_faces(b));
  const std::vector<Real> all = bs.gather_by_block(mine, per_block);
  std::vector<SurfacePoint> out(all.size() / fields);
  for (std::size_t m = 0; m < out.size(); ++m) {
    const Real* r = all.data() + m * fields;
    SurfacePoint& sp = out[m];
    for (Real SurfacePoint::*f : detail::surface_reals) sp.*f = *r++;
    sp.block = static_cast<int>(r[0]);
    sp.index = static_cast<Index>(r[1]);
  }
  return out;
}

/// Pressure (and shear) force and moment coefficients of the walls, as integrate_forces of
/// wall_surface gives them, without gathering the surface: each local block integrates its wall
/// faces, and one gather of four numbers per block adds them in global block order (the same on
/// every rank, for any partition; with one block bit for bit integrate_forces(wall_surface(...))).
/// Moment about the z axis through (x_ref, y_ref), nose-up positive; reference area chord x span.
/// Collective.
template <int D, class C, class Gas, class Physics>
ForceCoefficients wall_forces(const BlockSet<D, C>& bs, const std::vector<field::BlockField<D>>& u, const Gas& gas,
                              const typename Gas::Primitive& free_stream, const Physics& physics, Real chord = 1,
                              Real x_ref = 0.25, Real y_ref = 0, Real span = 1) {
  static_assert(D == 2 || D == 3, "wall_forces(): 2D and 3D grids");
  const Real q_inf = 0.5 * free_stream.rho * free_stream.u.squaredNorm();
  std::vector<Real> mine(std::size_t(4 * bs.local_blocks()), 0.0);
  for (int l = 0; l < bs.local_blocks(); ++l) {
    Real* s = mine.data() + 4 * l;
    detail::for_each_wall_face(bs, l, u[std::size_t(l)], gas, free_stream, physics, [&](const SurfacePoint& sp) {
      const auto f = detail::face_load(sp, free_stream.p, q_inf, x_ref, y_ref);
      for (int k = 0; k < 4; ++k) s[k] += f[std::size_t(k)];
    });
  }
  const std::vector<Real> all = bs.gather_by_block(mine, std::vector<int>(std::size_t(bs.blocks()), 4));
  std::array<Real, 4> sum{};
  for (std::size_t b = 0; b < all.size() / 4; ++b)
    for (std::size_t k = 0; k < 4; ++k) sum[k] += all[4 * b + k];
  return detail::coefficients_of(sum, free_stream.rho, free_stream.u, chord, span);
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
  const Real q_inf = 0.5 * fs_rho * fs_u.squaredNorm();
  std::array<Real, 4> sum{};
  for (const auto& p : surface) {
    const auto f = detail::face_load(p, fs_p, q_inf, x_ref, y_ref);
    for (std::size_t k = 0; k < 4; ++k) sum[k] += f[k];
  }
  return detail::coefficients_of(sum, fs_rho, fs_u, chord, span);
}

}  // namespace hilde::solver
