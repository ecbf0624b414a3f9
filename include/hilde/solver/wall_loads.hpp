// Wall loads of a multi-block flow: the surface data of every wall face (position, normal, area,
// pressure and c_p from the first cell, wall shear on no-slip walls of viscous runs) gathered in
// global block order, and the integrated force and moment coefficients. Operators over a BlockSet
// and its fields (solver/block_set.hpp); MultiBlockSolver::surface and ::forces call them.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "hilde/core/types.hpp"
#include "hilde/mesh/block_topology.hpp"
#include "hilde/solver/block_set.hpp"

namespace hilde::solver {

/// Integrated aerodynamic coefficients (per unit span, reference length `chord`).
struct ForceCoefficients {
  Real cx = 0, cy = 0;  ///< force along x and y over q_inf chord
  Real cl = 0, cd = 0;  ///< lift and drag, perpendicular / parallel to the free stream
  Real cm = 0;          ///< pitching moment about the reference point, nose-up positive
};

/// One wall face: position, outward (into the fluid) area vector, pressure coefficient.
struct SurfacePoint {
  Real x = 0, y = 0;
  Real nx = 0, ny = 0;  ///< unit normal into the fluid
  Real area = 0;
  Real p = 0, cp = 0;
  int block = 0;
  Index index = 0;  ///< cell index along the wall
  /// Wall shear stress on the body (no-slip walls of viscous runs, else 0), over q_inf:
  /// (mu/Re) (u_1 - u_wall)_tangential / d_1 from the first cell (centroid distance d_1).
  Real tau_x = 0, tau_y = 0;
  Real cf = 0;  ///< |tau| signed by the tangential velocity along the free-stream direction
};

/// Wall faces of every block side of kind slip_wall or no_slip_wall (2D), pressure taken in the
/// first cell (first-order extrapolation to the wall). Collective: every rank gets the whole
/// surface, in global block order, the same values as one process would get.
/// \param physics Euler, NavierStokes or Rans (solver/physics.hpp): the shear needs its transport
template <int D, class C, class Gas, class Physics>
std::vector<SurfacePoint> wall_surface(const BlockSet<D, C>& bs, const std::vector<field::BlockField<D>>& u,
                                       const Gas& gas, const typename Gas::Primitive& free_stream,
                                       const Physics& physics) {
  static_assert(D == 2, "wall_surface(): 2D for now");
  using Vector = Eigen::Matrix<Real, D, 1>;
  using Conserved = typename Gas::Conserved;
  using CellIndex = std::array<Index, D>;
  constexpr int fields = 12;  // x, y, nx, ny, area, p, cp, block, index, tau_x, tau_y, cf
  std::vector<Real> mine;
  const Real q_inf = 0.5 * free_stream.rho * free_stream.u.squaredNorm();
  for (int l = 0; l < bs.local_blocks(); ++l) {
    const int b = bs.global_id(l);
    const auto& geo = bs.geometry(l);
    const auto& sides = bs.grid().sides[std::size_t(b)];
    for (int a = 0; a < D; ++a)
      for (mesh::Side s : {mesh::Side::low, mesh::Side::high}) {
        if (!BlockSet<D, C>::is_wall(sides(a, s).kind)) continue;
        const int t = 1 - a;
        for (Index k = 0; k < geo.cells()[t]; ++k) {
          CellIndex c{}, f{};
          c[t] = f[t] = k;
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
          const Real row[fields] = {xm[0], xm[1], nh[0], nh[1], area, p, (p - free_stream.p) / q_inf, Real(b),
                                    Real(k), tau[0], tau[1], cf};
          mine.insert(mine.end(), row, row + fields);
        }
      }
  }
  std::vector<int> per_block(std::size_t(bs.blocks()), 0);
  for (int b = 0; b < bs.blocks(); ++b) per_block[std::size_t(b)] = fields * static_cast<int>(bs.wall_faces(b));
  const std::vector<Real> all = bs.gather_by_block(mine, per_block);
  std::vector<SurfacePoint> out(all.size() / fields);
  for (std::size_t m = 0; m < out.size(); ++m) {
    const Real* r = all.data() + m * fields;
    out[m] = SurfacePoint{r[0], r[1], r[2], r[3], r[4], r[5], r[6], static_cast<int>(r[7]), static_cast<Index>(r[8]),
                          r[9], r[10], r[11]};
  }
  return out;
}

/// Pressure (and shear) force and moment of a surface; moment about (x_ref, y_ref), nose-up
/// positive; lift and drag relative to the direction of the free-stream velocity (fs_u), for the
/// free-stream density fs_rho and pressure fs_p.
template <class Velocity>
ForceCoefficients integrate_forces(const std::vector<SurfacePoint>& surface, Real fs_rho, const Velocity& fs_u, Real fs_p,
                                   Real chord = 1, Real x_ref = 0.25, Real y_ref = 0) {
  ForceCoefficients c;
  const Real q_inf = 0.5 * fs_rho * fs_u.squaredNorm();
  Real mz = 0;
  for (const auto& p : surface) {
    // the fluid pushes on the body against the normal that points into the fluid
    // pressure pushes against the normal; the shear (over q_inf) drags along the flow
    const Real fx = -(p.p - fs_p) * p.nx * p.area + q_inf * p.tau_x * p.area,
               fy = -(p.p - fs_p) * p.ny * p.area + q_inf * p.tau_y * p.area;
    c.cx += fx;
    c.cy += fy;
    mz += (p.x - x_ref) * fy - (p.y - y_ref) * fx;
  }
  c.cx /= q_inf * chord;
  c.cy /= q_inf * chord;
  const Real alpha = std::atan2(fs_u[1], fs_u[0]);
  c.cd = c.cx * std::cos(alpha) + c.cy * std::sin(alpha);
  c.cl = -c.cx * std::sin(alpha) + c.cy * std::cos(alpha);
  c.cm = -mz / (q_inf * chord * chord);  // counter-clockwise z-moment is nose-down
  return c;
}

}  // namespace hilde::solver
