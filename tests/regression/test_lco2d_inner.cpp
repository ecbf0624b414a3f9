// The lco2d driver's inner-iteration options through its facade, on the tiny coupled case: keeping
// the line systems for the backward half sweep changes nothing (bit for bit); a left-hand side kept
// over inner iterations, the loads criterion and the extrapolated start of a step reach the same
// steps (to the criterion's level) in fewer iterations, and the extrapolated start restarts exactly.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "lco2d/lco2d.hpp"
#include "support/driver_files.hpp"
#include "support/lco2d_runs.hpp"

using namespace hilde;
namespace ex = hilde::examples;
using namespace hilde::test_support::lco2d_runs;
using hilde::test_support::slurp;

TEST_CASE("lco2d: keeping the line systems (time.cache_lines) changes nothing", "[regression][lco2d]") {
  auto kept = tiny_case("lines_kept", 0.2);
  auto plain = tiny_case("lines_plain", 0.2);
  REQUIRE(kept.cache_lines);  // the default
  kept.lhs_every = 1;         // the line systems kept within an iteration only
  plain.cache_lines = false;
  plain.lhs_every = 1;
  REQUIRE(ex::run_lco2d(kept).steps == 4);
  REQUIRE(ex::run_lco2d(plain).steps == 4);
  CHECK(slurp(scratch() / "lines_kept" / "history.csv") == slurp(scratch() / "lines_plain" / "history.csv"));
  CHECK(slurp(scratch() / "lines_kept" / "checkpoint.bin") == slurp(scratch() / "lines_plain" / "checkpoint.bin"));
}

TEST_CASE("lco2d: a left-hand side kept over inner iterations (time.lhs_every) reaches the same steps",
          "[regression][lco2d]") {
  // the LHS only steers the inner iteration: converged to the same tight criterion, the motion is
  // the same to the criterion's level, and the kept LHS may take more inner iterations, not fail
  auto tight = [](const std::string& out, Index every) {
    auto c = tiny_case(out, 0.2);
    c.max_inner = 200;
    c.drop_orders = 6;
    c.lhs_every = every;
    return c;
  };
  const auto a = ex::run_lco2d(tight("lhs_every1", 1));
  const auto b = ex::run_lco2d(tight("lhs_every5", 5));
  REQUIRE(a.steps == 4);
  REQUIRE(b.steps == 4);
  const auto ha = history_rows(scratch() / "lhs_every1" / "history.csv");
  const auto hb = history_rows(scratch() / "lhs_every5" / "history.csv");
  REQUIRE(ha.size() == 4);
  REQUIRE(hb.size() == 4);
  for (std::size_t k = 0; k < ha.size(); ++k) {
    INFO("step " << k + 1);
    CHECK(std::abs(ha[k][2] - hb[k][2]) < 1e-9);  // h [chord]
    CHECK(std::abs(ha[k][4] - hb[k][4]) < 1e-7);  // alpha [deg]
    CHECK(std::abs(ha[k][5] - hb[k][5]) < 1e-6);  // c_l
  }
  // the iterates differ (the LHS was kept: not the same computation)
  CHECK(slurp(scratch() / "lhs_every1" / "history.csv") != slurp(scratch() / "lhs_every5" / "history.csv"));

  // the loads criterion ends the steps once c_l and c_m settled, before the 6 orders: fewer inner
  // iterations, the same motion to the level of the tolerance
  auto loads = tight("lhs_loads", 5);
  loads.loads_tolerance = 1e-9;
  const auto c = ex::run_lco2d(loads);
  REQUIRE(c.steps == 4);
  const auto hc = history_rows(scratch() / "lhs_loads" / "history.csv");
  REQUIRE(hc.size() == 4);
  INFO("inner iterations: " << b.inner_total << " (6 orders), " << c.inner_total << " (loads settled to 1e-9)");
  CHECK(c.inner_total < b.inner_total);
  for (std::size_t k = 0; k < hc.size(); ++k) {
    INFO("step " << k + 1);
    CHECK(std::abs(hb[k][2] - hc[k][2]) < 1e-9);  // h [chord]
    CHECK(std::abs(hb[k][4] - hc[k][4]) < 1e-7);  // alpha [deg]
    CHECK(std::abs(hb[k][5] - hc[k][5]) < 1e-7);  // c_l
  }
}

TEST_CASE("lco2d: an extrapolated start (time.extrapolate) reaches the same steps and restarts exactly",
          "[regression][lco2d]") {
  // only the first iterate of a BDF2 step changes (2 Q^n - Q^{n-1} for flow and structure): from
  // the steady start (a flow smooth in time) with every step converged to a max-norm of 1e-9 the
  // motion is the same to that level, in fewer inner iterations; the levels it uses are those a
  // checkpoint holds, so a restart continues bit for bit
  auto tight = [](const std::string& out, bool extrapolate, Real t_end) {
    auto c = tiny_case(out, t_end, "[startup]\nfield = \"steady\"\n");
    c.max_inner = 300;
    c.cfl = 1000;
    c.cfl_ramp = 6;
    c.criterion = "max";
    c.max_norm = 1e-9;
    c.extrapolate = extrapolate;
    return c;
  };
  const auto a = ex::run_lco2d(tight("x_off", false, 0.4));
  const auto b = ex::run_lco2d(tight("x_on", true, 0.4));
  REQUIRE(a.steps == 8);
  REQUIRE(b.steps == 8);
  const auto ha = history_rows(scratch() / "x_off" / "history.csv");
  const auto hb = history_rows(scratch() / "x_on" / "history.csv");
  REQUIRE(ha.size() == 8);
  REQUIRE(hb.size() == 8);
  for (std::size_t k = 0; k < ha.size(); ++k) {
    INFO("step " << k + 1);
    CHECK(ha[k][13] == 1);  // converged, both
    CHECK(hb[k][13] == 1);
    CHECK(std::abs(ha[k][2] - hb[k][2]) < 1e-12);  // h [chord]
    CHECK(std::abs(ha[k][4] - hb[k][4]) < 1e-10);  // alpha [deg]
    CHECK(std::abs(ha[k][5] - hb[k][5]) < 1e-9);   // c_l
  }
  // the first (BDF1) step is the same computation; the later ones start closer (measured: 85 and 68
  // inner iterations in step 8)
  CHECK(ha[0][8] == hb[0][8]);
  INFO("inner iterations: " << a.inner_total << " from Q^n, " << b.inner_total << " extrapolated");
  CHECK(b.inner_total < a.inner_total);
  CHECK(slurp(scratch() / "x_off" / "history.csv") != slurp(scratch() / "x_on" / "history.csv"));

  const auto first = ex::run_lco2d(tight("x_split", true, 0.2));
  REQUIRE(first.steps == 4);
  const auto ck = (scratch() / "x_split" / "checkpoint.bin").string();
  const auto second = ex::run_lco2d(tight("x_split", true, 0.4), {}, ck);
  REQUIRE(second.steps == 8);
  CHECK(slurp(scratch() / "x_on" / "history.csv") == slurp(scratch() / "x_split" / "history.csv"));
  CHECK(slurp(scratch() / "x_on" / "checkpoint.bin") == slurp(ck));
}
