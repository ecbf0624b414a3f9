// Deterministic random physical states and faces for the kernel property tests.
#pragma once

#include <random>

#include "hilde/flux/face_geometry.hpp"
#include "hilde/gas/ideal_gas.hpp"

namespace hilde::testing {

/// Seeded generator of states with rho in [0.1, 5], p in [0.1, 5], |u_d| <= umax.
template <int D, int S>
class RandomStates {
 public:
  using G = gas::IdealGas<D, S>;
  explicit RandomStates(unsigned seed, Real umax = 1.5) : m_rng(seed), m_umax(umax) {}

  typename G::Primitive primitive() {
    typename G::Primitive w;
    w.rho = uniform(0.1, 5.0);
    w.p = uniform(0.1, 5.0);
    for (int d = 0; d < D; ++d) w.u[d] = uniform(-m_umax, m_umax);
    for (int k = 0; k < S; ++k) w.phi[k] = uniform(0.0, 3.0);
    return w;
  }
  flux::FaceGeometry<D> face(bool moving) {
    flux::FaceGeometry<D> f;
    for (int d = 0; d < D; ++d) f.normal[d] = uniform(-2.0, 2.0);
    if (f.normal.norm() < 0.2) f.normal[0] += 1.0;
    f.lt = moving ? uniform(-1.0, 1.0) * f.normal.norm() : 0.0;
    return f;
  }
  Real uniform(Real a, Real b) { return std::uniform_real_distribution<Real>(a, b)(m_rng); }

 private:
  std::mt19937_64 m_rng;
  Real m_umax;
};

}  // namespace hilde::testing
