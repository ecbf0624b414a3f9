// Viscous (Navier-Stokes) part of the right-hand side of one block, in the conservative form of
// generalized coordinates (unit computational spacing):
//   dQ_i/dt += (1/J_i) sum_k (Fhat_{k, i+1/2} - Fhat_{k, i-1/2}),   F_k = F_v . S_k,
// with the face fluxes F_v . S_k of viscous_flux.hpp, face states and gradients from the stencils
// of the scheme (Central4 or Central2) and the metrics S_k, J of ViscousMetrics (the same
// stencils). The sign matches solver::add_inviscid_residual, which adds -(1/V) sum F . n: both
// build k = dQ/dt. The viscous values are point values at the cell centres (a conservative finite
// difference scheme), as in the paper.
//
// Preconditions: `u` (and the eddy viscosity field, if given) has at least ghost_layers<Sch>
// ghost layers, filled INCLUDING the corner ghosts: the residual reads cells up to
// normal_reach<Sch> (Central4: 3) away along a direction and, in the corner regions, up to
// cell_radius (Central4: 2) along the others.
//
// Cost: the primitive work array (u, T, mu, mu_t, rho, phi of every cell, ghosts included) is
// computed once per call; then one pass over the faces of each grid line.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "hilde/core/assert.hpp"
#include "hilde/core/index_loops.hpp"
#include "hilde/core/types.hpp"
#include "hilde/gas/sutherland.hpp"
#include "hilde/parallel/for_each.hpp"
#include "hilde/field/block_field.hpp"
#include "hilde/viscous/concepts.hpp"
#include "hilde/viscous/detail/stencils.hpp"
#include "hilde/viscous/no_scalar_diffusion.hpp"
#include "hilde/viscous/transport.hpp"
#include "hilde/viscous/viscous_flux.hpp"
#include "hilde/viscous/viscous_metrics.hpp"

namespace hilde::viscous {

/// The viscous operator of one block: a scheme, a gas model, transport properties and the
/// scalar-diffusion hook, plus the work array it reuses from call to call.
/// \tparam G gas model with the interface of gas::IdealGas<D, S> (n_vars, n_scalars, to_primitive)
template <int D, ViscousScheme Sch, class G, ViscosityLaw Law = gas::Sutherland,
          class Diffusion = NoScalarDiffusion>
  requires ScalarDiffusion<Diffusion, G::n_scalars>
class ViscousResidual {
 public:
  static constexpr int n_vars = G::n_vars;
  static constexpr int n_scalars = G::n_scalars;
  using Conserved = Eigen::Matrix<Real, n_vars, 1>;
  using CellIndex = std::array<Index, D>;
  using Metrics = ViscousMetrics<D, Sch>;
  /// Ghost layers read (corner ghosts included).
  static constexpr int ghosts = ghost_layers<Sch>;

  ViscousResidual(Sch scheme, G gas, Transport<Law> transport, Diffusion diffusion = {})
      : m_scheme(scheme), m_gas(gas), m_transport(transport), m_diffusion(diffusion) {
    static_assert(G::dim == D, "ViscousResidual: the gas model's dimension must be D");
    require(std::abs(gas.gamma() - transport.gamma()) <= 1e-12 * gas.gamma(),
            "ViscousResidual: gamma of the gas (" + std::to_string(gas.gamma()) + ") and of the transport (" +
                std::to_string(transport.gamma()) + ") differ");
  }

  [[nodiscard]] const Transport<Law>& transport() const { return m_transport; }

  /// Adds the viscous right-hand side of `u` to `k` (k = dQ/dt) for every interior cell.
  /// \param mu_t eddy viscosity per cell in units of mu_inf (1 component, ghosts filled), or
  ///             nullptr for laminar flow
  void add(const field::BlockField<D>& u, field::BlockField<D>& k, const Metrics& metrics,
           const field::BlockField<D>* mu_t = nullptr) {
    require(k.cells() == u.cells() && k.n_vars() == n_vars,
            "add_viscous_residual: the right-hand side must have the shape of the state");
    prepare(u, metrics, mu_t);
    for (int d = 0; d < D; ++d) {
      std::array<Index, D> tn = u.cells();
      tn[d] = 1;
      Index n_lines = 1;
      for (int a = 0; a < D; ++a) n_lines *= tn[a];
      const Index sd = k.stride(d);
      parallel::for_each_index(n_lines, [&](Index line) {
        CellIndex i{};
        Index rem = line;
        for (int a = D - 1; a >= 0; --a) {
          i[a] = rem % tn[a];
          rem /= tn[a];
        }
        i[d] = 0;
        std::vector<Conserved> face, fhat;
        line_fluxes(metrics, d, i, face, fhat);
        Real* out = k.cell(i);
        CellIndex c = i;
        for (Index m = 0; m < u.cells(d); ++m) {
          c[d] = m;
          Eigen::Map<Conserved> r(out + m * sd);
          r += (fhat[static_cast<std::size_t>(m + 1)] - fhat[static_cast<std::size_t>(m)]) / metrics.jacobian(c);
        }
      });
    }
  }

  /// Computes the work array (velocity, T, mu/Re, mu_t/Re, rho, phi of every cell of the box
  /// of `ghosts` layers, corners included) from `u`; add() calls it. Exposed with line_fluxes for
  /// tests and diagnostics. The outermost corner cells of the box are converted too but never
  /// read by the stencils, so their content does not matter.
  void prepare(const field::BlockField<D>& u, const Metrics& metrics, const field::BlockField<D>* mu_t) {
    require(u.n_vars() == n_vars, "add_viscous_residual: the state has " + std::to_string(u.n_vars()) +
                                      " components, the gas model " + std::to_string(n_vars));
    require(u.ghosts() >= ghosts, "add_viscous_residual: the scheme needs " + std::to_string(ghosts) +
                                      " ghost layers, the state has " + std::to_string(u.ghosts()));
    require(metrics.cells() == u.cells(), "add_viscous_residual: metrics and state have different cell counts");
    if (mu_t) {
      require(mu_t->n_vars() == 1 && mu_t->cells() == u.cells() && mu_t->ghosts() >= ghosts,
              "add_viscous_residual: the eddy viscosity field must have 1 component, the state's cells and " +
                  std::to_string(ghosts) + " ghost layers");
    }
    if (m_work.cells() != u.cells() || m_work.n_vars() != n_work) m_work = field::BlockField<D>(u.cells(), ghosts, n_work);
    std::array<Index, D> box = u.cells();
    for (int d = 0; d < D; ++d) box[d] += 2 * ghosts;
    for_each_index_in_box<D>(box, [&](CellIndex c) {
      for (int d = 0; d < D; ++d) c[d] -= ghosts;
      const auto w = m_gas.to_primitive(Eigen::Map<const Conserved>(u.cell(c)));
      Real* out = m_work.cell(c);
      for (int d = 0; d < D; ++d) out[d] = w.u[d];
      const Real t = m_transport.temperature(w.rho, w.p);
      out[D] = t;
      for (int s = 0; s < n_scalars; ++s) out[D + 1 + s] = w.phi[s];
      out[i_mu] = m_transport.viscosity(t);
      out[i_mu_t] = mu_t ? m_transport.eddy_viscosity(*mu_t->cell(c)) : 0.0;
      out[i_rho] = w.rho;
    });
  }

  /// Viscous fluxes of the line along d through interior cell `i` (i[d] ignored): `face[f + fr]`
  /// = F_v . S_d at faces f = -fr .. n_d + fr (fr = Sch::flux_radius), and `fhat[f]` the
  /// conservative face fluxes at f = 0 .. n_d; the residual of cell m is fhat[m+1] - fhat[m]
  /// over J. Needs prepare() first.
  void line_fluxes(const Metrics& metrics, int d, CellIndex i, std::vector<Conserved>& face,
                   std::vector<Conserved>& fhat) const {
    constexpr int fr = Sch::flux_radius;
    constexpr int r = Sch::face_radius;
    const Index n = m_work.cells(d);
    std::array<Index, D> stride;
    for (int m = 0; m < D; ++m) stride[m] = m_work.stride(m);
    const Index sd = stride[d];
    // derivatives across the line (m != d) of every cell the faces read, computed once per cell
    const Index lo = -fr - r;
    std::vector<Gradient> across(static_cast<std::size_t>(n + 2 * (fr + r)));
    for (std::size_t c = 0; c < across.size(); ++c) {
      i[d] = lo + static_cast<Index>(c);
      const Real* p = m_work.cell(i);
      for (int m = 0; m < D; ++m)
        across[c].col(m) = m == d ? detail::Vec<n_grad>::Zero() : detail::cell_derivative<Sch, n_grad>(p, stride[m]);
    }
    face.resize(static_cast<std::size_t>(n + 1 + 2 * fr));
    for (Index f = -fr; f <= n + fr; ++f) {
      i[d] = f - r;  // first stencil cell
      const Real* first = m_work.cell(i);
      const auto c0 = static_cast<std::size_t>(f - r - lo);
      // the computational gradient of detail::face_gradient, with the cached cell derivatives
      Gradient gxi = Gradient::Zero();
      for (std::size_t j = 0; j < Sch::face_value_weights.size(); ++j) gxi += Sch::face_value_weights[j] * across[c0 + j];
      gxi.col(d) = detail::face_derivative<Sch, n_grad>(first, sd);
      i[d] = f;
      face[static_cast<std::size_t>(f + fr)] =
          face_flux(metrics, d, i, detail::face_value<Sch, n_work>(first, sd), gxi);
    }
    fhat.resize(static_cast<std::size_t>(n + 1));
    for (Index f = 0; f <= n; ++f) {
      Conserved s = Conserved::Zero();
      for (int j = 0; j <= 2 * fr; ++j)
        s += Sch::flux_weights[static_cast<std::size_t>(j)] * face[static_cast<std::size_t>(f + j)];
      fhat[static_cast<std::size_t>(f)] = s;
    }
  }

 private:
  // work array: u_0 .. u_{D-1}, T, phi_0 .. phi_{S-1} (differentiated), mu, mu_t, rho
  static constexpr int n_grad = D + 1 + (Diffusion::active ? n_scalars : 0);
  static constexpr int i_mu = D + 1 + n_scalars;
  static constexpr int i_mu_t = i_mu + 1;
  static constexpr int i_rho = i_mu + 2;
  static constexpr int n_work = i_mu + 3;
  using Gradient = Eigen::Matrix<Real, n_grad, D>;

  /// F_v . S_d at face f along d (f[d]: between cells f[d]-1 and f[d]) from the face values of
  /// the work array and the computational gradient gxi of its first n_grad components.
  Conserved face_flux(const Metrics& metrics, int d, const CellIndex& f, const detail::Vec<n_work>& v,
                      const Gradient& gxi) const {
    const Gradient grad = gxi * metrics.face_gradient_matrix(d, f).transpose();
    FaceState<D, n_scalars> s;
    s.u = v.template head<D>();
    s.mu = v[i_mu];
    s.mu_t = v[i_mu_t];
    s.conductivity = m_transport.conductivity(s.mu, s.mu_t);
    s.grad_u = grad.template topRows<D>();
    s.grad_t = grad.row(D).transpose();
    if constexpr (Diffusion::active && n_scalars > 0) {
      ScalarFaceValues<n_scalars> sv;
      sv.rho = v[i_rho];
      sv.mu = s.mu;
      sv.mu_t = s.mu_t;
      sv.reynolds = m_transport.reynolds();
      sv.phi = v.template segment<n_scalars>(D + 1);
      s.diffusivity = m_diffusion(sv);
      s.grad_phi = grad.template middleRows<n_scalars>(D + 1).transpose();
    }
    return viscous_flux<D, n_scalars>(s, metrics.face_normal(d, f));
  }

  [[no_unique_address]] Sch m_scheme;
  G m_gas;
  Transport<Law> m_transport;
  [[no_unique_address]] Diffusion m_diffusion;
  field::BlockField<D> m_work;
};

/// Adds the viscous right-hand side of `u` to `k` (k = dQ/dt) for every interior cell; see
/// ViscousResidual (a one-off work array; keep a ViscousResidual to reuse it).
/// \param mu_t eddy viscosity per cell in units of mu_inf, or nullptr (laminar)
template <int D, ViscousScheme Sch, class G, ViscosityLaw Law, class Diffusion = NoScalarDiffusion>
  requires ScalarDiffusion<Diffusion, G::n_scalars>
void add_viscous_residual(const field::BlockField<D>& u, field::BlockField<D>& k,
                          const ViscousMetrics<D, Sch>& metrics, const Sch& scheme, const G& gas,
                          const Transport<Law>& transport,
                          const std::type_identity_t<field::BlockField<D>>* mu_t = nullptr,
                          const Diffusion& diffusion = {}) {
  ViscousResidual<D, Sch, G, Law, Diffusion> op(scheme, gas, transport, diffusion);
  op.add(u, k, metrics, mu_t);
}

}  // namespace hilde::viscous
