// time::BdfLevels and the dual-time loop (time/dual_time.hpp) on plain values: u' = lambda u, each
// physical step's BDF equation solved by a damped pseudo-time iteration. The orders of BDF1 and
// BDF2 (BDF1 first), the level bookkeeping (abandon, checkpoint and restore bit for bit) and the
// inner-iteration criterion with a caller's verdict (ready, settled, min_inner, the cap).
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "hilde/time/bdf_levels.hpp"
#include "hilde/time/dual_time.hpp"

using namespace hilde;

namespace {

/// u' = lambda u; an inner iteration moves u by omega times the Newton update of the BDF equation
/// lambda u - (a0 u - a1 u^n + a2 u^{n-1}) / dt = 0, so its residual falls by (1 - omega) per iteration.
struct Decay {
  Real lambda = -1, omega = 0.5, u = 1;
  time::BdfLevels<Real> levels;
  Index iterations = 0;

  void begin_physical_step(const time::DualTimeOptions& d) { levels.begin_step(u, d.dt, d.bdf2); }
  time::ResidualNorms inner_iteration(const time::ImplicitOptions&, Index) {
    const auto& a = levels.coefficients();
    const Real* qnm1 = levels.level_nm1();
    const Real r = lambda * u - time::bdf_derivative(a, levels.dt(), u, levels.level_n(), qnm1 ? *qnm1 : 0.0);
    u += omega * r / (a[0] / levels.dt() - lambda);
    ++iterations;
    return {std::abs(r), std::abs(r)};
  }
  void end_physical_step() { levels.end_step(u); }
};
static_assert(time::DualTimeOperator<Decay>);

time::DualTimeOptions options(Real dt, bool bdf2) {
  time::DualTimeOptions d;
  d.dt = dt;
  d.bdf2 = bdf2;
  d.max_inner = 200;
  d.l2_drop_orders = 11;
  return d;
}

Real error_at_t1(int n, bool bdf2) {
  Decay op;
  const auto d = options(1.0 / n, bdf2);
  for (int k = 0; k < n; ++k) REQUIRE(time::dual_time_step(op, d, time::ImplicitOptions{}).converged);
  REQUIRE(op.levels.steps() == n);
  REQUIRE(op.levels.time() == Approx(1.0).epsilon(1e-14));
  return std::abs(op.u - std::exp(-1.0));
}

}  // namespace

TEST_CASE("dual time on plain values: BDF1 is first order, BDF2 (started by BDF1) second", "[time][dual]") {
  const Real r1 = error_at_t1(40, false) / error_at_t1(80, false);
  const Real r2 = error_at_t1(40, true) / error_at_t1(80, true);
  INFO("error ratios on halving dt: BDF1 " << r1 << ", BDF2 " << r2);
  CHECK(r1 == Approx(2.0).epsilon(0.05));
  CHECK(r2 == Approx(4.0).epsilon(0.05));
}

TEST_CASE("BdfLevels: BDF1 first, BDF2 once level n-1 exists; abandon goes back to level n", "[time][dual]") {
  time::BdfLevels<std::vector<Real>> lv;
  std::vector<Real> u{1.0, 2.0};
  CHECK_FALSE(lv.started());
  CHECK(lv.begin_step(u, 0.1, true) == time::bdf1_coefficients);  // starts the history at u
  CHECK(lv.started());
  CHECK(lv.level_nm1() == nullptr);
  u = {1.5, 2.5};
  lv.end_step(u);
  CHECK(lv.steps() == 1);
  CHECK(lv.time() == 0.1);
  CHECK(lv.level_n() == u);
  REQUIRE(lv.level_nm1() != nullptr);
  CHECK(*lv.level_nm1() == std::vector<Real>{1.0, 2.0});
  CHECK(lv.begin_step(u, 0.1, true) == time::bdf2_coefficients);
  CHECK(lv.second_order());
  u = {9.0, 9.0};
  lv.abandon(u);
  CHECK(u == std::vector<Real>{1.5, 2.5});
  CHECK_FALSE(lv.in_step());
  CHECK(lv.steps() == 1);
  CHECK(lv.begin_step(u, 0.1, false) == time::bdf1_coefficients);  // BDF1 asked for
  CHECK_THROWS_WITH(lv.checkpoint(), Catch::Contains("inside a step"));
  lv.end_step(u);
  CHECK_THROWS_WITH(lv.end_step(u), Catch::Contains("no step begun"));
  CHECK_THROWS_WITH(lv.abandon(u), Catch::Contains("no step begun"));
  CHECK_THROWS_WITH(time::BdfLevels<Real>{}.level_n(), Catch::Contains("not been started"));
  CHECK_THROWS_WITH(lv.begin_step(u, 0.0, true), Catch::Contains("dt must be > 0"));
}

TEST_CASE("BdfLevels: a run restored from a checkpoint continues bit for bit", "[time][dual]") {
  const auto d = options(0.05, true);
  Decay a;
  for (int k = 0; k < 5; ++k) time::dual_time_step(a, d, time::ImplicitOptions{});
  const auto saved = a.levels.checkpoint();
  const Real saved_u = a.u;
  for (int k = 0; k < 5; ++k) time::dual_time_step(a, d, time::ImplicitOptions{});

  Decay b;
  b.u = saved_u;
  b.levels.restore(saved);
  for (int k = 0; k < 5; ++k) time::dual_time_step(b, d, time::ImplicitOptions{});
  CHECK(b.u == a.u);
  CHECK(b.levels.time() == a.levels.time());
  CHECK(b.levels.steps() == 10);
  CHECK(*b.levels.level_nm1() == *a.levels.level_nm1());

  // a restored checkpoint without level n starts a new history at the next step (BDF1, time 0)
  Decay c;
  c.levels.restore({});
  c.levels.begin_step(c.u, 0.05, true);
  CHECK(c.levels.coefficients() == time::bdf1_coefficients);
  CHECK(c.levels.time() == 0);
}

TEST_CASE("inner_iterations: the caller's verdict, min_inner and the cap", "[time][dual]") {
  auto d = options(0.05, true);
  d.max_inner = 30;
  const time::ImplicitOptions io;
  SECTION("not ready: runs to the cap and says not converged") {
    Decay op;
    op.begin_physical_step(d);
    const auto rep = time::inner_iterations(op, d, io, [](Index, const time::ResidualNorms&) {
      return time::InnerVerdict{false, false};
    });
    op.end_physical_step();
    CHECK(rep.inner == 30);
    CHECK_FALSE(rep.converged);
  }
  SECTION("settled from the third iteration on ends the step there") {
    Decay op;
    op.begin_physical_step(d);
    const auto rep = time::inner_iterations(op, d, io, [](Index m, const time::ResidualNorms&) {
      return time::InnerVerdict{true, m >= 2};
    });
    CHECK(rep.inner == 3);
    CHECK(rep.converged);
    CHECK(rep.first_l2 > rep.last_l2);
  }
  SECTION("min_inner holds back an early verdict") {
    d.min_inner = 7;
    Decay op;
    op.begin_physical_step(d);
    const auto rep = time::inner_iterations(op, d, io, [](Index, const time::ResidualNorms&) {
      return time::InnerVerdict{true, true};
    });
    CHECK(rep.inner == 7);
    CHECK(op.iterations == 7);
  }
  SECTION("the flow criterion alone: the residual falls 13 orders at 0.5 per iteration") {
    Decay op;
    d.max_inner = 100;
    d.l2_drop_orders = 13;
    const auto rep = time::dual_time_step(op, d, io);
    CHECK(rep.converged);
    CHECK(rep.inner == 45);  // 0.5^44 = 5.7e-14 < 1e-13 <= 0.5^43
  }
}
