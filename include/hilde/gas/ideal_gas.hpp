// Calorically perfect (ideal) gas: p = (gamma - 1) (rho E - rho |u|^2 / 2).
// Non-dimensional: any consistent scaling; hilde's flow scaling is in docs/conventions.md.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"
#include "hilde/fwd.hpp"
#include "hilde/gas/concepts.hpp"
#include "hilde/gas/state_layout.hpp"

namespace hilde::gas {

/// Primitive state: density, velocity vector, pressure and the specific scalars phi_k.
template <int D, int S = 0>
struct Primitive {
  Real rho{};
  Eigen::Matrix<Real, D, 1> u = Eigen::Matrix<Real, D, 1>::Zero();
  Real p{};
  Eigen::Matrix<Real, S, 1> phi = Eigen::Matrix<Real, S, 1>::Zero();
};

/// Ideal gas with ratio of specific heats gamma (> 1).
/// \tparam D space dimension
/// \tparam S number of transported scalars carried in the state
template <int D, int S>
class IdealGas {
 public:
  using layout = StateLayout<D, S>;
  static constexpr int dim = D;
  static constexpr int n_scalars = S;
  static constexpr int n_vars = layout::n_vars;
  using Conserved = Eigen::Matrix<Real, n_vars, 1>;
  using Primitive = gas::Primitive<D, S>;
  using Vector = Eigen::Matrix<Real, D, 1>;

  IdealGas() : IdealGas(1.4) {}
  explicit IdealGas(Real gamma) : m_gamma(gamma) {
    require(std::isfinite(gamma) && gamma > 1.0,
            "IdealGas: gamma must be a finite number > 1, got " + std::to_string(gamma));
  }

  [[nodiscard]] Real gamma() const { return m_gamma; }

  [[nodiscard]] Real pressure(const Conserved& q) const {
    Real ke = 0;
    for (int d = 0; d < D; ++d) ke += q[layout::mom(d)] * q[layout::mom(d)];
    return (m_gamma - 1.0) * (q[layout::energy] - 0.5 * ke / q[layout::rho]);
  }

  [[nodiscard]] Primitive to_primitive(const Conserved& q) const {
    Primitive w;
    w.rho = q[layout::rho];
    const Real inv = 1.0 / w.rho;
    for (int d = 0; d < D; ++d) w.u[d] = q[layout::mom(d)] * inv;
    w.p = (m_gamma - 1.0) * (q[layout::energy] - 0.5 * w.rho * w.u.squaredNorm());
    for (int k = 0; k < S; ++k) w.phi[k] = q[layout::scalar(k)] * inv;
    return w;
  }

  [[nodiscard]] Conserved to_conserved(const Primitive& w) const {
    Conserved q;
    q[layout::rho] = w.rho;
    for (int d = 0; d < D; ++d) q[layout::mom(d)] = w.rho * w.u[d];
    q[layout::energy] = w.p / (m_gamma - 1.0) + 0.5 * w.rho * w.u.squaredNorm();
    for (int k = 0; k < S; ++k) q[layout::scalar(k)] = w.rho * w.phi[k];
    return q;
  }

  [[nodiscard]] Real sound_speed(const Primitive& w) const { return std::sqrt(m_gamma * w.p / w.rho); }
  [[nodiscard]] Real sound_speed(Real rho, Real p) const { return std::sqrt(m_gamma * p / rho); }

  /// Specific total enthalpy H = (rho E + p) / rho.
  [[nodiscard]] Real total_enthalpy(const Primitive& w) const {
    return m_gamma / (m_gamma - 1.0) * w.p / w.rho + 0.5 * w.u.squaredNorm();
  }

  /// True when density and pressure are positive and finite.
  [[nodiscard]] bool is_physical(const Primitive& w) const {
    return std::isfinite(w.rho) && std::isfinite(w.p) && w.rho > 0 && w.p > 0;
  }

 private:
  Real m_gamma;
};

static_assert(GasModel<IdealGas<1>>);
static_assert(GasModel<IdealGas<2>>);
static_assert(GasModel<IdealGas<3, 1>>);

}  // namespace hilde::gas
