// Shu-Osher shock/entropy-wave interaction through the shock_tube example's facade: WENO5 + LDE on
// 200 cells against a WENO5 + LDE solution on 3200 cells (averaged onto the 200 cells), t = 1.8,
// CFL 0.5. The reference run dominates the cost: about 6-7 s in Release (g++ 12 -O3); the whole file,
// run by ctest as two processes, about 8 s.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>

#include "shock_tube/shock_tube.hpp"

namespace st = hilde::examples::shock_tube;

namespace {
constexpr long n_coarse = 200;
constexpr long n_reference = 3200;

const st::Run& reference() {
  static const st::Run r = st::shu_osher_reference(st::Scheme::weno5_lde, n_reference, 0.5);
  return r;
}

/// Position of the steepest density drop (the main shock).
double shock_position(const st::Profile& p) {
  std::size_t at = 0;
  double steepest = 0;
  for (std::size_t i = 0; i + 1 < p.rho.size(); ++i) {
    const double drop = p.rho[i] - p.rho[i + 1];
    if (drop > steepest) {
      steepest = drop;
      at = i;
    }
  }
  return 0.5 * (p.x[at] + p.x[at + 1]);
}
}  // namespace

// One test case with sections, so that ctest (one process per test case) computes the reference once.
TEST_CASE("Shu-Osher: coarse solutions against the 3200-cell WENO5 + LDE solution", "[regression][shu_osher]") {
  const auto& ref = reference();
  SECTION("WENO5 + LDE on 200 cells") {
    REQUIRE(ref.t_end == Approx(1.8).epsilon(1e-14));
    const auto r = st::run_shu_osher(st::Scheme::weno5_lde, n_coarse, ref, st::Scheme::weno5_lde, 0.5);
    // Measured: L1(rho) = (1/N) sum |rho_i - reference| = 6.99769e-02 (most of it in the
    // under-resolved entropy waves behind the shock, 0.5 < x < 2.5, about 6 cells per wavelength).
    INFO("L1(rho) = " << r.l1_rho);
    CHECK(r.l1_rho < 1.3 * 6.99769e-02);
    CHECK(r.l1_rho > 0.5 * 6.99769e-02);
    // The shock sits at x ~ 2.4 in both solutions, within one coarse cell (h = 0.05).
    const double xs_ref = shock_position(ref.profile), xs = shock_position(r.profile);
    INFO("shock at " << xs << " (reference " << xs_ref << ")");
    CHECK(xs_ref == Approx(2.4).margin(0.1));
    CHECK(std::abs(xs - xs_ref) < 0.05);
    // Ahead of the shock the flow is the undisturbed sine wave at rest: 1 + 0.2 sin(5 x).
    for (std::size_t i = 0; i < r.profile.x.size(); ++i) {
      const double x = r.profile.x[i];
      if (x > 2.6 && x < 4.9) {
        const double h = 0.05;  // exact cell average of 1 + 0.2 sin(5x)
        const double avg = 1 + 0.2 * (std::cos(5 * (x - h / 2)) - std::cos(5 * (x + h / 2))) / (5 * h);
        CHECK(r.profile.rho[i] == Approx(avg).margin(2e-3));
      }
    }
  }
  SECTION("the coarse solutions converge towards the reference") {
    const auto e200 = st::run_shu_osher(st::Scheme::weno5_lde, 200, ref, st::Scheme::weno5_lde, 0.5).l1_rho;
    const auto e400 = st::run_shu_osher(st::Scheme::weno5_lde, 400, ref, st::Scheme::weno5_lde, 0.5).l1_rho;
    // Measured: 6.99769e-02 (200 cells), 2.37402e-02 (400 cells): order 1.56 (1600 cells: 2.83e-03).
    INFO("L1(rho): 200 cells " << e200 << ", 400 cells " << e400);
    CHECK(e400 < 0.5 * e200);
  }
  SECTION("WENO5 + LDE stays closer to the reference than MUSCL + Roe") {
    const auto l1 = [&](st::Scheme s, long n) {
      return st::run_shu_osher(s, n, ref, st::Scheme::weno5_lde, 0.5).l1_rho;
    };
    const double weno200 = l1(st::Scheme::weno5_lde, 200), muscl200 = l1(st::Scheme::muscl_roe, 200);
    const double weno400 = l1(st::Scheme::weno5_lde, 400), muscl400 = l1(st::Scheme::muscl_roe, 400);
    // Measured: 200 cells 6.99769e-02 (WENO5 + LDE) vs 7.82896e-02 (MUSCL + Roe), only 12 % apart: neither
    // resolves the short entropy waves (about 6 cells per wavelength). 400 cells: 2.37402e-02 vs
    // 6.03745e-02, MUSCL is 2.5 x further away.
    INFO("200 cells: WENO5 + LDE " << weno200 << ", MUSCL + Roe " << muscl200);
    INFO("400 cells: WENO5 + LDE " << weno400 << ", MUSCL + Roe " << muscl400);
    CHECK(weno200 < muscl200);
    CHECK(muscl200 < 1.3 * 7.82896e-02);
    CHECK(weno400 < 1.3 * 2.37402e-02);
    CHECK(muscl400 < 1.3 * 6.03745e-02);
    CHECK(2 * weno400 < muscl400);
  }
}

TEST_CASE("Shu-Osher: a reference that is not a multiple of the coarse grid is rejected", "[regression][shu_osher]") {
  st::Run ref;  // only its size matters here
  ref.profile.rho.assign(3200, 1.0);
  CHECK_THROWS_AS(st::run_shu_osher(st::Scheme::weno5_lde, 300, ref, st::Scheme::weno5_lde, 0.5),
                  std::invalid_argument);
  CHECK_THROWS_AS(st::run_shu_osher(st::Scheme::weno5_lde, 6400, ref, st::Scheme::weno5_lde, 0.5),
                  std::invalid_argument);
}
