// SSP-RK3 and forward Euler reach their formal order on the linear ODE u' = lambda u (complex
// rotation written as a real 2-vector), through the same step() interface the solver uses.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "hilde/time/ssp_rk3.hpp"

using namespace hilde;

namespace {
struct VecState {
  std::vector<Real> v = std::vector<Real>(2, 0.0);
  Real* raw() { return v.data(); }
  const Real* raw() const { return v.data(); }
  std::size_t size() const { return v.size(); }
};

template <class Scheme>
Real error_at_t1(int n_steps) {
  // u' = A u, A = [[-0.5, -2], [2, -0.5]]; exact: exp(-0.5 t) rotation by 2t
  VecState u;
  u.v = {1.0, 0.0};
  std::array<VecState, 3> work;
  auto rhs = [](VecState& s, VecState& k) {
    k.v[0] = -0.5 * s.v[0] - 2.0 * s.v[1];
    k.v[1] = 2.0 * s.v[0] - 0.5 * s.v[1];
  };
  const Real dt = 1.0 / n_steps;
  for (int k = 0; k < n_steps; ++k) Scheme{}.step(u, dt, rhs, work);
  const Real a = std::exp(-0.5);
  return std::hypot(u.v[0] - a * std::cos(2.0), u.v[1] - a * std::sin(2.0));
}
}  // namespace

TEST_CASE("SSP-RK3 is third order, forward Euler first", "[time]") {
  const Real e1 = error_at_t1<time::SspRk3>(40), e2 = error_at_t1<time::SspRk3>(80);
  const Real order = std::log2(e1 / e2);
  INFO("SSP-RK3 errors " << e1 << ", " << e2 << ", observed order " << order);
  CHECK(order == Approx(3.0).margin(0.1));
  const Real f1 = error_at_t1<time::ForwardEuler>(400), f2 = error_at_t1<time::ForwardEuler>(800);
  CHECK(std::log2(f1 / f2) == Approx(1.0).margin(0.05));
}
