// Sod's shock tube through the shock_tube example's facade: L1 density error against the exact
// Riemann solution for WENO5 + LDE, WENO5 + Roe and MUSCL(van Leer) + Roe on 100..800 cells,
// CFL 0.5, t = 0.2. Pins each error (bound = 1.3 x the value measured with g++ 12 -O3, Release),
// the observed order (first order: the error is dominated by the discontinuities and by the O(h)
// start-up offset of the rarefaction), conservation, and the ranking of the schemes.
// The whole file runs in about 1 s in Release.
#include <catch2/catch.hpp>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <utility>

#include "shock_tube/shock_tube.hpp"

namespace st = hilde::examples::shock_tube;

namespace {
constexpr std::array<long, 4> grids{100, 200, 400, 800};

/// Every (scheme, N) result, computed once per test run.
const std::map<std::pair<st::Scheme, long>, st::SodResult>& sod_results() {
  static const auto table = [] {
    std::map<std::pair<st::Scheme, long>, st::SodResult> t;
    for (const auto s : st::all_schemes)
      for (const long n : grids) t.emplace(std::make_pair(s, n), st::run_sod(s, n, 0.5));
    return t;
  }();
  return table;
}
const st::SodResult& sod(st::Scheme s, long n) { return sod_results().at({s, n}); }

/// L1(rho) measured when the test was written (g++ 12.2, Release, CFL 0.5), index as `grids`.
double measured(st::Scheme s, std::size_t k) {
  static const std::map<st::Scheme, std::array<double, 4>> values{
      {st::Scheme::weno5_lde, {6.25078e-03, 3.19686e-03, 1.56312e-03, 7.75690e-04}},
      {st::Scheme::weno5_roe, {4.58784e-03, 2.46151e-03, 1.22164e-03, 5.82816e-04}},
      {st::Scheme::muscl_roe, {5.42119e-03, 3.11774e-03, 1.65153e-03, 8.66509e-04}},
  };
  return values.at(s)[k];
}
}  // namespace

// One test case with sections, so that ctest (one process per test case) runs the 12 solutions once.
TEST_CASE("Sod: three schemes on 100 to 800 cells against the exact solution", "[regression][sod]") {
  SECTION("L1 density error of every scheme and grid stays at its measured value") {
    for (const auto s : st::all_schemes) {
      for (std::size_t k = 0; k < grids.size(); ++k) {
        const auto& r = sod(s, grids[k]);
        INFO(st::label(s) << ", N = " << grids[k] << ": L1(rho) = " << r.l1_rho << ", measured " << measured(s, k));
        CHECK(r.l1_rho < 1.3 * measured(s, k));
        // A large drop means the scheme or the error measure changed: re-measure and update the table.
        CHECK(r.l1_rho > 0.5 * measured(s, k));
        CHECK(r.profile.rho.size() == static_cast<std::size_t>(grids[k]));
      }
    }
  }
  SECTION("observed L1 order is first order, as at any discontinuity") {
    // Measured orders 100->200->400->800: WENO5+LDE 0.967 1.032 1.011; WENO5+Roe 0.898 1.011 1.068;
    // MUSCL+Roe 0.798 0.917 0.931.
    for (const auto s : st::all_schemes) {
      for (std::size_t k = 0; k + 1 < grids.size(); ++k) {
        const double q =
            st::observed_order(sod(s, grids[k]).l1_rho, sod(s, grids[k + 1]).l1_rho, grids[k], grids[k + 1]);
        INFO(st::label(s) << ", N = " << grids[k] << " -> " << grids[k + 1] << ": order " << q);
        CHECK(q > 0.6);
        CHECK(q < 1.2);
      }
    }
  }
  SECTION("ranking of the schemes at equal grid") {
    using S = st::Scheme;
    for (const long n : grids) {
      INFO("N = " << n);
      // WENO5 + Roe beats MUSCL + Roe everywhere (measured ratio 0.85, 0.79, 0.74, 0.67).
      CHECK(sod(S::weno5_roe, n).l1_rho < sod(S::muscl_roe, n).l1_rho);
      // (Not asserted: with WENO5, LDE's error is 1.36, 1.30, 1.28, 1.33 x Roe's, mostly in the
      // rarefaction and at the contact; see docs/validation.md, section 2.)
    }
    // WENO5 + LDE against MUSCL + Roe: the fifth-order reconstruction only pays once the grid resolves
    // the fan. Measured ratios 1.153 (N = 100), 1.025 (200), 0.946 (400), 0.895 (800). On 100 and 200
    // cells the ranking is reversed; pin that the gap stays small, and the ranking from 400 cells on.
    CHECK(sod(S::weno5_lde, 100).l1_rho < 1.25 * sod(S::muscl_roe, 100).l1_rho);
    CHECK(sod(S::weno5_lde, 200).l1_rho < 1.10 * sod(S::muscl_roe, 200).l1_rho);
    CHECK(sod(S::weno5_lde, 400).l1_rho < sod(S::muscl_roe, 400).l1_rho);
    CHECK(sod(S::weno5_lde, 800).l1_rho < sod(S::muscl_roe, 800).l1_rho);
  }
  SECTION("mass and energy are conserved and the run ends at t = 0.2 with physical states") {
    // No wave reaches the ends by t = 0.2, so the transmissive boundaries pass zero net flux of mass
    // and energy: the means stay 0.5625 and 1.375.
    const double g = 1.4;
    for (const auto s : st::all_schemes) {
      const auto& r = sod(s, 400);
      INFO(st::label(s));
      const auto n = static_cast<double>(r.profile.rho.size());
      const double mass = std::accumulate(r.profile.rho.begin(), r.profile.rho.end(), 0.0) / n;
      double energy = 0;
      for (std::size_t i = 0; i < r.profile.rho.size(); ++i) {
        const double d = r.profile.rho[i], u = r.profile.u[i], p = r.profile.p[i];
        energy += (p / (g - 1) + 0.5 * d * u * u) / n;
        CHECK(d > 0);
        CHECK(p > 0);
      }
      CHECK(mass == Approx(0.5625).epsilon(1e-12));
      CHECK(energy == Approx(1.375).epsilon(1e-12));
      CHECK(r.steps > 300);
      CHECK(r.steps < 400);
    }
  }
}

TEST_CASE("Sod: bad input is rejected", "[regression][sod]") {
  CHECK_THROWS_AS(st::run_sod(st::Scheme::weno5_lde, 2, 0.5), std::invalid_argument);
  CHECK_THROWS_AS(st::run_sod(st::Scheme::weno5_lde, 100, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(st::run_sod(st::Scheme::weno5_lde, 100, 1.5), std::invalid_argument);
}
