// Self-checks of the exact Riemann solver that the shock-tube regression tests measure against:
// star states of Toro's tests 1-5 (Toro, Riemann Solvers..., 3rd ed., table 4.3 and section 4.3.3),
// the vacuum check, Rankine-Hugoniot conditions at the shocks, Riemann invariants through the
// fans, mirror symmetry and the conservation of the cell averages.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "support/exact_riemann.hpp"

using hilde::testing::ExactRiemann;
using hilde::testing::RiemannState;
using hilde::testing::RiemannVacuumError;

namespace {
struct ToroCase {
  const char* name;
  RiemannState left, right;
  double p_star, u_star, rho_l, rho_r;  // as printed by Toro, 5-6 significant digits
};

// Relative agreement with a value printed to 6 significant digits.
bool agrees(double computed, double printed, double abs_floor = 0) {
  return std::abs(computed - printed) <= 1e-5 * std::abs(printed) + 5e-6 + abs_floor;
}

// Euler flux of a primitive state (gamma = 1.4).
struct Flux {
  double mass, mom, energy;
};
Flux euler_flux(const RiemannState& w, double g) {
  const double e = w.p / (g - 1) + 0.5 * w.rho * w.u * w.u;
  return {w.rho * w.u, w.rho * w.u * w.u + w.p, w.u * (e + w.p)};
}
double total_energy(const RiemannState& w, double g) { return w.p / (g - 1) + 0.5 * w.rho * w.u * w.u; }
}  // namespace

TEST_CASE("exact Riemann: star states of the five test problems of Toro", "[exact_riemann]") {
  const ToroCase cases[] = {
      {"1 (Sod)", {1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 0.30313, 0.92745, 0.42632, 0.26557},
      {"2 (123 problem)", {1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, 0.00189, 0.0, 0.02185, 0.02185},
      {"3 (strong left blast)", {1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, 460.894, 19.5975, 0.57506, 5.99924},
      {"4 (strong right blast)", {1.0, 0.0, 0.01}, {1.0, 0.0, 100.0}, 46.0950, -6.19633, 5.99242, 0.57511},
      {"5 (colliding shocks)", {5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}, 1691.64, 8.68975, 14.2823,
       31.0426},
  };
  for (const auto& c : cases) {
    INFO("Toro test " << c.name);
    const ExactRiemann r(c.left, c.right, 1.4);
    const auto& s = r.star();
    CHECK(agrees(s.p, c.p_star, 5e-6));  // test 2 prints p* = 0.00189 (3 digits)
    CHECK(agrees(s.u, c.u_star));
    CHECK(agrees(s.rho_l, c.rho_l));
    CHECK(agrees(s.rho_r, c.rho_r));
    CHECK(std::abs(r.pressure_function(s.p)) < 1e-12 * (1 + std::abs(c.left.u) + std::abs(c.right.u)));
    CHECK(s.iterations <= 10);
  }
}

TEST_CASE("exact Riemann: wave pattern and plateau values of Sod at t = 0.2", "[exact_riemann]") {
  const ExactRiemann r({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1});
  CHECK_FALSE(r.left_is_shock());
  CHECK(r.right_is_shock());
  const auto s = r.wave_speeds();  // fan head, fan tail, contact, shock
  REQUIRE(s.size() == 4);
  CHECK(s[0] == Approx(-std::sqrt(1.4)).epsilon(1e-14));  // head moves into the left state at -c_L
  CHECK(s[1] == Approx(-0.0702728).epsilon(1e-5));
  CHECK(s[2] == Approx(0.927453).epsilon(1e-5));
  CHECK(s[3] == Approx(1.75216).epsilon(1e-5));
  // Positions at t = 0.2 of the diaphragm at 0.5: about 0.263, 0.486, 0.685, 0.850.
  CHECK(r.at(0.20, 0.2, 0.5).rho == 1.0);
  CHECK(r.at(0.60, 0.2, 0.5).rho == Approx(0.42632).epsilon(2e-5));
  CHECK(r.at(0.75, 0.2, 0.5).rho == Approx(0.26557).epsilon(2e-5));
  CHECK(r.at(0.90, 0.2, 0.5).rho == 0.125);
  CHECK(r.at(0.60, 0.2, 0.5).p == r.at(0.75, 0.2, 0.5).p);  // pressure and velocity continuous at the contact
  CHECK(r.at(0.60, 0.2, 0.5).u == r.at(0.75, 0.2, 0.5).u);
  CHECK(r.at(0.3, 0.0, 0.5).rho == 1.0);  // t = 0: the initial data
  CHECK(r.at(0.7, 0.0, 0.5).rho == 0.125);
}

TEST_CASE("exact Riemann: shocks satisfy the Rankine-Hugoniot conditions", "[exact_riemann]") {
  const double g = 1.4;
  const RiemannState lefts[] = {{1.0, 0.0, 1.0}, {1.0, 0.0, 1000.0}, {5.99924, 19.5975, 460.894}, {1.0, 0.0, 0.01}};
  const RiemannState rights[] = {{0.125, 0.0, 0.1}, {1.0, 0.0, 0.01}, {5.99242, -6.19633, 46.0950}, {1.0, 0.0, 100.0}};
  for (int k = 0; k < 4; ++k) {
    INFO("case " << k);
    const ExactRiemann r(lefts[k], rights[k], g);
    const auto speeds = r.wave_speeds();
    auto check_shock = [&](double s) {
      const RiemannState a = r.sample(s - 1e-9), b = r.sample(s + 1e-9);
      const Flux fa = euler_flux(a, g), fb = euler_flux(b, g);
      const double scale = 1 + std::abs(fa.energy) + std::abs(fb.energy);
      CHECK(std::abs((fb.mass - fa.mass) - s * (b.rho - a.rho)) < 1e-9 * scale);
      CHECK(std::abs((fb.mom - fa.mom) - s * (b.rho * b.u - a.rho * a.u)) < 1e-9 * scale);
      CHECK(std::abs((fb.energy - fa.energy) - s * (total_energy(b, g) - total_energy(a, g))) < 1e-9 * scale);
      CHECK(b.rho != Approx(a.rho));  // it is a jump
    };
    if (r.left_is_shock()) check_shock(speeds.front());
    if (r.right_is_shock()) check_shock(speeds.back());
  }
}

TEST_CASE("exact Riemann: fans keep the Riemann invariant and the entropy and join their edges continuously",
          "[exact_riemann]") {
  const double g = 1.4;
  {  // left fan of Sod: u + 2c/(g-1) and p / rho^g are those of the left state
    const ExactRiemann r({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, g);
    const auto sp = r.wave_speeds();
    const double j_left = 2 * std::sqrt(g) / (g - 1);
    for (int k = 0; k <= 20; ++k) {
      const double s = sp[0] + (sp[1] - sp[0]) * k / 20.0;
      const auto w = r.sample(s);
      const double c = std::sqrt(g * w.p / w.rho);
      CHECK(w.u + 2 * c / (g - 1) == Approx(j_left).epsilon(1e-13));
      CHECK(w.p / std::pow(w.rho, g) == Approx(1.0).epsilon(1e-13));
      CHECK(w.u - c == Approx(s).epsilon(1e-12).margin(1e-12));  // the C- characteristic through the origin
    }
    const auto tail_in = r.sample(sp[1] - 1e-12), tail_out = r.sample(sp[1] + 1e-12);
    CHECK(tail_in.rho == Approx(tail_out.rho).epsilon(1e-9));
    CHECK(tail_out.rho == Approx(r.star().rho_l).epsilon(1e-14));
  }
  {  // 123 problem: two fans, symmetric, near-vacuum star state
    const ExactRiemann r({1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, g);
    const auto sp = r.wave_speeds();
    REQUIRE(sp.size() == 5);
    const double c0 = std::sqrt(g * 0.4);
    const double j_right = 2.0 - 2 * c0 / (g - 1);  // u - 2c/(g-1) of the right state
    for (int k = 0; k <= 20; ++k) {
      const double s = sp[3] + (sp[4] - sp[3]) * k / 20.0;
      const auto w = r.sample(s);
      const double c = std::sqrt(g * w.p / w.rho);
      CHECK(w.u - 2 * c / (g - 1) == Approx(j_right).epsilon(1e-12));
      CHECK(w.p / std::pow(w.rho, g) == Approx(0.4).epsilon(1e-12));
    }
    CHECK(r.star().u == Approx(0.0).margin(1e-14));
  }
}

TEST_CASE("exact Riemann: mirrored data give the mirrored solution", "[exact_riemann]") {
  const RiemannState l{1.0, 0.3, 2.0}, rr{0.4, -0.5, 0.3};
  const ExactRiemann a(l, rr), b({rr.rho, -rr.u, rr.p}, {l.rho, -l.u, l.p});
  CHECK(b.star().p == Approx(a.star().p).epsilon(1e-13));
  CHECK(b.star().u == Approx(-a.star().u).epsilon(1e-13));
  for (double s : {-2.0, -1.1, -0.7, -0.2, 0.1, 0.5, 0.9, 1.7}) {
    INFO("s = " << s);
    const auto wa = a.sample(s), wb = b.sample(-s);
    CHECK(wb.rho == Approx(wa.rho).epsilon(1e-12));
    CHECK(wb.u == Approx(-wa.u).epsilon(1e-12).margin(1e-13));
    CHECK(wb.p == Approx(wa.p).epsilon(1e-12));
  }
}

TEST_CASE("exact Riemann: cell averages conserve mass and energy and gain the momentum of the end pressures",
          "[exact_riemann]") {
  // Waves stay inside [0, 1] until t = 0.2 for Sod, so the integrals keep their initial values.
  const double g = 1.4;
  const ExactRiemann r({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, g);
  const int n = 37;  // cells whose faces do not line up with the waves
  double mass = 0, mom = 0, energy = 0;
  for (int i = 0; i < n; ++i) {
    const auto a = r.average(static_cast<double>(i) / n, static_cast<double>(i + 1) / n, 0.2, 0.5);
    mass += a.rho / n;
    mom += a.mom / n;
    energy += a.energy / n;
  }
  CHECK(mass == Approx(0.5 * 1.0 + 0.5 * 0.125).epsilon(1e-11));
  CHECK(energy == Approx(0.5 * 1.0 / (g - 1) + 0.5 * 0.1 / (g - 1)).epsilon(1e-11));
  // Momentum grows by the pressure difference at the ends: (p_L - p_R) t.
  CHECK(mom == Approx((1.0 - 0.1) * 0.2).epsilon(1e-10));
  const auto inside = r.average(0.55, 0.6, 0.2, 0.5);  // a constant plateau
  CHECK(inside.rho == Approx(r.star().rho_l).epsilon(1e-14));
  CHECK_THROWS_AS(r.average(0.6, 0.6, 0.2, 0.5), std::invalid_argument);
}

TEST_CASE("exact Riemann: vacuum-generating data and bad input are rejected with a clear error", "[exact_riemann]") {
  // 2/(g-1) (c_L + c_R) = 7.48 < u_R - u_L = 8
  try {
    const ExactRiemann r({1.0, -4.0, 0.4}, {1.0, 4.0, 0.4});
    FAIL("no exception for vacuum-generating data");
  } catch (const RiemannVacuumError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("vacuum") && Catch::Contains("u_R - u_L = 8"));
  }
  CHECK_THROWS_AS(ExactRiemann({0.0, 0.0, 1.0}, {1.0, 0.0, 1.0}), std::invalid_argument);
  CHECK_THROWS_AS(ExactRiemann({1.0, 0.0, -1.0}, {1.0, 0.0, 1.0}), std::invalid_argument);
  CHECK_THROWS_AS(ExactRiemann({1.0, 0.0, 1.0}, {1.0, NAN, 1.0}), std::invalid_argument);
  CHECK_THROWS_AS(ExactRiemann({1.0, 0.0, 1.0}, {1.0, 0.0, 1.0}, 1.0), std::invalid_argument);
  CHECK_THROWS_WITH(ExactRiemann({-1.0, 0.0, 1.0}, {1.0, 0.0, 1.0}), Catch::Contains("left state"));
  // Below the vacuum limit (7.48) it still works, with a tiny p* (two-rarefaction formula: 1.9e-9).
  const ExactRiemann near({1.0, -3.5, 0.4}, {1.0, 3.5, 0.4});
  CHECK(near.star().p > 0);
  CHECK(near.star().p < 1e-5);
}
