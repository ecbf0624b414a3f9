// Third-order strong-stability-preserving Runge-Kutta scheme of Shu & Osher (1988),
// doi:10.1016/0021-9991(88)90177-5:  u1 = u + dt L(u);  u2 = 3/4 u + 1/4 (u1 + dt L(u1));
// u^{n+1} = 1/3 u + 2/3 (u2 + dt L(u2)).
#pragma once

#include <array>
#include <cstddef>

#include "hilde/core/types.hpp"
#include "hilde/time/concepts.hpp"
#include "hilde/time/state_algebra.hpp"

namespace hilde::time {

/// SSP-RK3 on a flat or partitioned state (time/state_algebra.hpp).
struct SspRk3 {
  static constexpr bool is_implicit = false;
  static constexpr int formal_order = 3;
  static constexpr int stages = 3;
  /// Number of scratch states `step` needs.
  static constexpr int work_states = 3;

  /// Advances u by dt. rhs(const S& u, S& dudt) must overwrite dudt.
  template <class S, class Rhs>
  void step(S& u, Real dt, Rhs&& rhs, std::array<S, 3>& work) const {
    S& u0 = work[0];
    S& k = work[1];
    S& u1 = work[2];
    u0 = u;
    detail::ensure_layout(k, u);
    detail::ensure_layout(u1, u);
    rhs(u0, k);
    for_each_part([dt](std::size_t n, Real* a, const Real* b, const Real* c) {
      for (std::size_t m = 0; m < n; ++m) a[m] = b[m] + dt * c[m];
    }, u1, u0, k);
    rhs(u1, k);
    for_each_part([dt](std::size_t n, Real* a, const Real* b, const Real* c) {
      for (std::size_t m = 0; m < n; ++m) a[m] = 0.75 * b[m] + 0.25 * (a[m] + dt * c[m]);
    }, u1, u0, k);
    rhs(u1, k);
    for_each_part([dt](std::size_t n, Real* a, const Real* b, const Real* c, const Real* e) {
      for (std::size_t m = 0; m < n; ++m) a[m] = (1.0 / 3.0) * b[m] + (2.0 / 3.0) * (e[m] + dt * c[m]);
    }, u, u0, k, u1);
  }
};

/// Forward Euler, first order; for tests of the time-order machinery.
struct ForwardEuler {
  static constexpr bool is_implicit = false;
  static constexpr int formal_order = 1;
  static constexpr int stages = 1;
  template <class S, class Rhs>
  void step(S& u, Real dt, Rhs&& rhs, std::array<S, 3>& work) const {
    S& k = work[1];
    detail::ensure_layout(k, u);
    rhs(u, k);
    for_each_part([dt](std::size_t n, Real* a, const Real* c) {
      for (std::size_t m = 0; m < n; ++m) a[m] += dt * c[m];
    }, u, k);
  }
};

static_assert(TimeScheme<SspRk3> && TimeScheme<ForwardEuler>);

}  // namespace hilde::time
