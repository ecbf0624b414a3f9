// Local pseudo-time steps of a multi-block flow: dt_i = cfl V_i / sum_d (|U_d| + c |l_d| + the
// viscous radius), l_d the mean face vector of the cell along d; or, without local time stepping,
// the global minimum for every cell. An operator over a BlockSet and its fields
// (solver/block_set.hpp).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "hilde/core/types.hpp"
#include "hilde/parallel/communicator.hpp"
#include "hilde/solver/block_set.hpp"

namespace hilde::solver {

/// Fills dt (one field per local block, one value per cell) with every cell's stable step at
/// `cfl`; returns the smallest over all ranks (the global step when !local_stepping, which then
/// fills every cell). Collective.
/// \param physics Euler, NavierStokes or Rans (solver/physics.hpp): viscous flows add 2 max(4/3,
///        gamma/Pr) mu/rho |l|^2 / V per direction
template <int D, class C, class Gas, class Physics>
Real local_time_steps(const BlockSet<D, C>& bs, const std::vector<field::BlockField<D>>& u, const Gas& gas,
                      const Physics& physics, Real cfl, bool local_stepping, std::vector<field::BlockField<D>>& dt) {
  using Conserved = typename Gas::Conserved;
  using Vector = Eigen::Matrix<Real, D, 1>;
  using CellIndex = std::array<Index, D>;
  std::vector<Real> block_min(u.size(), std::numeric_limits<Real>::infinity());
  bs.for_each_local_block([&](Index l) {
    const auto ls = std::size_t(l);
    const auto& geo = bs.geometry(l);
    const auto& ub = u[ls];
    Real lo = std::numeric_limits<Real>::infinity();
    field::for_each_cell<D>(geo.cells(), [&](const CellIndex& i) {
      const auto w = gas.to_primitive(Conserved(Eigen::Map<const Conserved>(ub.cell(i))));
      const Real c = gas.sound_speed(w);
      Real lambda = 0;
      for (int d = 0; d < D; ++d) {
        CellIndex hi = i;
        hi[d] += 1;
        const Vector lv = 0.5 * (geo.face(d, i).normal + geo.face(d, hi).normal);
        const Real lt = 0.5 * (geo.face(d, i).lt + geo.face(d, hi).lt);
        lambda += std::abs(lt + lv.dot(w.u)) + c * lv.norm();
        if constexpr (Physics::viscous) {
          const auto& tr = physics.transport;
          const Real mu = tr.viscosity(tr.temperature(w.rho, w.p));
          lambda += 2.0 * std::max(4.0 / 3.0, gas.gamma() / tr.prandtl()) * mu / w.rho * lv.squaredNorm() /
                    geo.volume(i);
        }
      }
      const Real step = cfl * geo.volume(i) / lambda;
      dt[ls].cell(i)[0] = step;
      lo = std::min(lo, step);
    });
    block_min[ls] = lo;
  });
  Real global = std::numeric_limits<Real>::infinity();
  for (Real x : block_min) global = std::min(global, x);
  global = parallel::allreduce_min(bs.communicator(), global);
  if (!local_stepping)
    for (auto& f : dt) std::fill(f.raw(), f.raw() + f.size(), global);
  return global;
}

/// The local steps of every local block times f: the steps of CFL f cfl on the same state (they
/// are linear in the CFL). Returns the new smallest step `min_dt` f.
template <int D, class C>
Real scale_time_steps(const BlockSet<D, C>& bs, std::vector<field::BlockField<D>>& dt, Real min_dt, Real f) {
  bs.for_each_local_block([&](Index l) {
    auto& x = dt[std::size_t(l)];
    std::for_each(x.raw(), x.raw() + x.size(), [f](Real& y) { y *= f; });
  });
  return min_dt * f;
}

}  // namespace hilde::solver
