// The source terms of a RANS turbulence model on one block: the primitive variables and eddy
// viscosity of every cell once (ghosts included), then the model's production, destruction and
// cross-diffusion terms added to the residual k (gradients by Green-Gauss on the finite-volume
// faces), and their linearisation stored for the implicit diagonal (solver/viscous_terms.hpp holds
// the fields).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

#include "hilde/core/index_loops.hpp"
#include "hilde/core/types.hpp"
#include "hilde/mesh/metrics.hpp"
#include "hilde/solver/viscous_terms.hpp"
#include "hilde/turbulence/concepts.hpp"

namespace hilde::solver {

/// Adds the turbulence sources of local block ls (state u with Ghosts ghost layers, geometry geo)
/// to k; fills vd.mu_t[ls], vd.prim[ls] and vd.source_jacobian[ls].
template <int Ghosts, int D, class Gas, class P>
void add_turbulence_sources(const mesh::CurvilinearGeometry<D>& geo, const field::BlockField<D>& u,
                            field::BlockField<D>& k, const Gas& gas, const P& physics, ViscousData<D, Gas, P>& vd,
                            std::size_t ls)
  requires P::turbulent
{
  using Conserved = typename Gas::Conserved;
  using Vector = Eigen::Matrix<Real, D, 1>;
  using CellIndex = std::array<Index, D>;
  using Field = field::BlockField<D>;
  constexpr int S = P::model_type::n_scalars;
  const auto& tr = physics.transport;
  const auto& model = physics.model;
  using Scalars = Eigen::Matrix<Real, S, 1>;
  Field& mut = vd.mu_t[ls];
  Field& pw = vd.prim[ls];
  constexpr int NQ = D + 1 + S;  // u_1..u_D, rho, phi_1..phi_S (then p)
  using Prim = Eigen::Matrix<Real, NQ, 1>;
  // primitive variables and eddy viscosity of every cell once (ghosts included)
  std::array<Index, D> box = geo.cells();
  for (int d = 0; d < D; ++d) box[d] += 2 * Ghosts;
  for_each_index_in_box<D>(box, [&](CellIndex c) {
    for (int d = 0; d < D; ++d) c[d] -= Ghosts;
    const Real* q = u.cell(c);
    Real* o = pw.cell(c);
    Real v = 0;
    if (q[0] > 0) {
      const auto w = gas.to_primitive(Conserved(Eigen::Map<const Conserved>(q)));
      for (int d = 0; d < D; ++d) o[d] = w.u[d];
      o[D] = w.rho;
      for (int j = 0; j < S; ++j) o[D + 1 + j] = w.phi[j];
      o[NQ] = w.p;
      if (gas.is_physical(w)) {
        const Real nu = tr.viscosity(tr.temperature(w.rho, w.p)) * tr.reynolds() / w.rho;
        v = model.eddy_viscosity(w.rho, Scalars(w.phi), nu);
      }
    } else {
      std::fill(o, o + NQ + 1, 0.0);
    }
    mut.cell(c)[0] = v;
  });
  auto prim = [&](const CellIndex& c) { return Prim(Eigen::Map<const Prim>(pw.cell(c))); };
  const auto& dist = vd.wall_distance[ls];
  std::size_t n = 0;
  field::for_each_cell<D>(geo.cells(), [&](const CellIndex& c) {
    const Prim pc = prim(c);
    Eigen::Matrix<Real, D, NQ> grad = Eigen::Matrix<Real, D, NQ>::Zero();  // column: gradient
    for (int a = 0; a < D; ++a)
      for (int side = 0; side < 2; ++side) {
        CellIndex nb = c, f = c;
        nb[a] += side ? 1 : -1;
        f[a] += side;
        const Vector nout = (side ? 1.0 : -1.0) * geo.face(a, f).normal;
        grad += nout * (0.5 * (pc + prim(nb))).transpose();
      }
    grad /= geo.volume(c);
    Real vort = 0;
    if constexpr (D == 2) {
      vort = std::abs(grad(0, 1) - grad(1, 0));
    } else {
      const Vector curl(grad(1, 2) - grad(2, 1), grad(2, 0) - grad(0, 2), grad(0, 1) - grad(1, 0));
      vort = curl.norm();
    }
    const Real rho = pc[D], p = pw.cell(c)[NQ];
    turbulence::CellState<D, S> cs;
    cs.rho = rho;
    cs.nu = tr.viscosity(tr.temperature(rho, p)) * tr.reynolds() / rho;
    if constexpr (turbulence::needs_cell_size<typename P::model_type>) cs.cell_size = vd.cell_size[ls][n];
    if constexpr (turbulence::needs_velocity_gradient<typename P::model_type>)
      cs.velocity_gradient = grad.template topRows<D>().template leftCols<D>().norm();  // sqrt(sum du_i/dx_j^2)
    cs.wall_distance = dist[n++];
    cs.vorticity = vort;
    for (int j = 0; j < S; ++j) {
      cs.phi[j] = pc[D + 1 + j];
      cs.grad_phi.col(j) = grad.col(D + 1 + j);
    }
    cs.grad_rho = grad.col(D);
    const Scalars src = model.source(cs, tr.reynolds());
    const Scalars jac = model.source_jacobian(cs, tr.reynolds());
    if constexpr (turbulence::HasDesLength<typename P::model_type>) {
      const turbulence::DesLength L = model.length(cs, tr.reynolds());
      Real* sw = vd.des_switch[ls].data() + 2 * (n - 1);
      sw[0] = L.les_mode() ? 1.0 : 0.0;
      sw[1] = L.f_d;
    }
    Real* kc = k.cell(c);
    for (int j = 0; j < S; ++j) kc[D + 2 + j] += src[j];
    vd.source_jacobian[ls].cell(c)[0] = jac[0];
  });
}

}  // namespace hilde::solver
