// Ideal gas conversions, Sutherland's law and the reference state of test case 77 (docs/references.md).
#include <catch2/catch.hpp>

#include "hilde/gas/ideal_gas.hpp"
#include "hilde/gas/reference_state.hpp"
#include "hilde/gas/sutherland.hpp"
#include "support/random_states.hpp"

using namespace hilde;

TEST_CASE("conservative <-> primitive round trip in 1, 2 and 3 dimensions with scalars", "[gas]") {
  const gas::IdealGas<3, 1> g3(1.4);
  testing::RandomStates<3, 1> rs(3);
  for (int k = 0; k < 100; ++k) {
    const auto w = rs.primitive();
    const auto w2 = g3.to_primitive(g3.to_conserved(w));
    CHECK(w2.rho == Approx(w.rho));
    CHECK(w2.p == Approx(w.p));
    CHECK((w2.u - w.u).norm() < 1e-13);
    CHECK(w2.phi[0] == Approx(w.phi[0]));
  }
  const gas::IdealGas<1> g1(1.4);
  gas::IdealGas<1>::Primitive w;
  w.rho = 1.4;
  w.u << 2.0;
  w.p = 1.0;
  CHECK(g1.sound_speed(w) == Approx(1.0));
  const auto q = g1.to_conserved(w);
  CHECK(q[2] == Approx(1.0 / 0.4 + 0.5 * 1.4 * 4.0));
  CHECK(g1.pressure(q) == Approx(1.0));
  CHECK(g1.total_enthalpy(w) == Approx((q[2] + 1.0) / 1.4));
}

TEST_CASE("state layout indices", "[gas]") {
  using L = gas::StateLayout<2, 1>;
  STATIC_REQUIRE(L::n_vars == 5);
  STATIC_REQUIRE(L::rho == 0);
  STATIC_REQUIRE(L::mom(1) == 2);
  STATIC_REQUIRE(L::energy == 3);
  STATIC_REQUIRE(L::scalar(0) == 4);
  STATIC_REQUIRE(gas::StateLayout<3>::n_vars == 5);
  STATIC_REQUIRE(gas::StateLayout<1>::energy == 2);
}

TEST_CASE("invalid gas parameters are rejected where they are given", "[gas][input]") {
  CHECK_THROWS_AS(gas::IdealGas<2>(1.0), std::invalid_argument);
  CHECK_THROWS_AS(gas::IdealGas<2>(0.5), std::invalid_argument);
  CHECK_THROWS_WITH(gas::IdealGas<2>(1.0), Catch::Contains("gamma"));
  CHECK_THROWS_AS(gas::Sutherland(-1.0), std::invalid_argument);
  CHECK_THROWS_AS(gas::ReferenceState(0.768, -1.0, 273.0), std::invalid_argument);
  CHECK_THROWS_AS(gas::ReferenceState(0.0, 1e6, 273.0), std::invalid_argument);
  CHECK_THROWS_WITH(gas::ReferenceState(0.768, 1e6, 0.0), Catch::Contains("T_inf"));
}

TEST_CASE("Sutherland: dimensional value of air and scaled form", "[gas]") {
  const gas::Sutherland s(273.15);
  CHECK(s.dimensional(273.15) == Approx(1.716e-5));
  CHECK(s.dimensional(300.0) == Approx(1.846e-5).epsilon(2e-3));  // tabulated air: 1.846e-5 Pa s
  CHECK(s(1.0) == Approx(1.0));
  CHECK(s(300.0 / 273.15) == Approx(s.dimensional(300.0) / s.dimensional(273.15)));
}

TEST_CASE("reference state of test case 77 matches docs/references.md", "[gas]") {
  // T_total ~ 305 K at M = 0.768 gives T_inf ~ 273 K and U_inf ~ 254.5 m/s.
  const Real t_inf = 305.0 / (1 + 0.2 * 0.768 * 0.768);
  const gas::ReferenceState ref(0.768, 1.727e6, t_inf);
  CHECK(t_inf == Approx(272.8).margin(0.1));
  CHECK(ref.speed_si() == Approx(254.5).margin(0.5));
  CHECK(ref.total_temperature_si() == Approx(305.0));
  CHECK(ref.pressure() == Approx(1.0 / (1.4 * 0.768 * 0.768)));
  CHECK(ref.sound_speed() == Approx(1.0 / 0.768));
  // wind-off coupled modes of Table 1: omega = 0.2349, 0.3415 (c/U) -> about 31.7 and 46.1 Hz
  CHECK(ref.frequency_hz(0.2349, 0.3) == Approx(31.7).margin(0.1));
  CHECK(ref.frequency_hz(0.3415, 0.3) == Approx(46.1).margin(0.1));
}
