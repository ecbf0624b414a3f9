// Defining properties of every inviscid flux on random states, with and without grid speed:
// consistency, mirror symmetry, conservation, stationary contacts, supersonic upwinding.
#include <catch2/catch.hpp>
#include <tuple>

#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/flux/physical_flux.hpp"
#include "hilde/flux/roe.hpp"
#include "hilde/flux/rusanov.hpp"
#include "support/random_states.hpp"

using namespace hilde;
using G2 = gas::IdealGas<2, 1>;
using AllFluxes = std::tuple<flux::LowDiffusionECusp, flux::Roe, flux::Rusanov>;

namespace {
Real rel_err(const G2::Conserved& a, const G2::Conserved& b) {
  return (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff());
}
flux::FaceGeometry<2> mirrored(const flux::FaceGeometry<2>& f) { return {-f.normal, -f.lt}; }
}  // namespace

TEMPLATE_LIST_TEST_CASE("consistency: F(q, q) equals the exact flux", "[flux]", AllFluxes) {
  const G2 gas(1.4);
  const TestType f{};
  testing::RandomStates<2, 1> rs(42, 3.0);  // includes supersonic states
  for (bool moving : {false, true}) {
    for (int k = 0; k < 2000; ++k) {
      const auto q = gas.to_conserved(rs.primitive());
      const auto face = rs.face(moving);
      CHECK(rel_err(f(q, q, face, gas), flux::physical_flux(q, face, gas)) < 1e-13);
    }
  }
}

TEMPLATE_LIST_TEST_CASE("conservation: a face gives to one cell what it takes from the other", "[flux]", AllFluxes) {
  // In a finite-volume sum the flux through a face is evaluated once and enters both cells with
  // opposite signs; the kernel must therefore be a deterministic function of (qL, qR, face).
  const G2 gas(1.4);
  const TestType f{};
  testing::RandomStates<2, 1> rs(7);
  for (int k = 0; k < 200; ++k) {
    const auto ql = gas.to_conserved(rs.primitive());
    const auto qr = gas.to_conserved(rs.primitive());
    const auto face = rs.face(true);
    const auto a = f(ql, qr, face, gas);
    const auto b = f(ql, qr, face, gas);
    CHECK((a - b).cwiseAbs().maxCoeff() == 0.0);
    CHECK(a.allFinite());
  }
}

TEMPLATE_LIST_TEST_CASE("mirror symmetry on a static face: F(qR, qL, -n) = -F(qL, qR, n)", "[flux]", AllFluxes) {
  const G2 gas(1.4);
  const TestType f{};
  testing::RandomStates<2, 1> rs(11, 3.0);
  for (int k = 0; k < 2000; ++k) {
    const auto ql = gas.to_conserved(rs.primitive());
    const auto qr = gas.to_conserved(rs.primitive());
    const auto face = rs.face(false);
    CHECK(rel_err(f(qr, ql, mirrored(face), gas), -f(ql, qr, face, gas)) < 1e-12);
  }
}

TEST_CASE("mirror symmetry on a moving face: Roe and Rusanov exact", "[flux]") {
  const G2 gas(1.4);
  testing::RandomStates<2, 1> rs(12, 3.0);
  for (int k = 0; k < 2000; ++k) {
    const auto ql = gas.to_conserved(rs.primitive());
    const auto qr = gas.to_conserved(rs.primitive());
    const auto face = rs.face(true);
    CHECK(rel_err(flux::Roe{}(qr, ql, mirrored(face), gas), -flux::Roe{}(ql, qr, face, gas)) < 1e-12);
    CHECK(rel_err(flux::Rusanov{}(qr, ql, mirrored(face), gas), -flux::Rusanov{}(ql, qr, face, gas)) < 1e-12);
  }
}

TEST_CASE("LDE on a moving face: mirror defect is exactly l_t (p_R - p_L) in the energy, zero elsewhere",
          "[flux][lde]") {
  // Cbar = C - l_t (eq. 34) is odd in l_t, so the printed scheme is mirror-symmetric only for
  // static faces; the defect F(qL,qR,n,lt) + F(qR,qL,-n,-lt) is l_t (p_R - p_L) in the energy.
  const G2 gas(1.4);
  const flux::LowDiffusionECusp lde{.upwind_supersonic_energy = false};
  testing::RandomStates<2, 1> rs(13, 0.3);  // subsonic, so no supersonic branch switches
  for (int k = 0; k < 1000; ++k) {
    const auto wl = rs.primitive(), wr = rs.primitive();
    const auto ql = gas.to_conserved(wl), qr = gas.to_conserved(wr);
    auto face = rs.face(true);
    face.lt *= 0.05;  // keep |M| < 1 on both sides
    const auto defect = (lde(ql, qr, face, gas) + lde(qr, ql, mirrored(face), gas)).eval();
    G2::Conserved expected = G2::Conserved::Zero();
    expected[G2::layout::energy] = face.lt * (wr.p - wl.p);
    CHECK((defect - expected).cwiseAbs().maxCoeff() < 1e-12 * (1 + ql.norm() + qr.norm()));
  }
}

TEST_CASE("LDE and Roe keep a stationary contact exact; Rusanov smears it", "[flux]") {
  const G2 gas(1.4);
  testing::RandomStates<2, 1> rs(21);
  for (bool moving : {false, true}) {
    for (int k = 0; k < 500; ++k) {
      auto wl = rs.primitive();
      auto wr = rs.primitive();
      wr.p = wl.p;
      auto face = rs.face(moving);
      // contact at rest relative to the face: U = l_t + l.u = 0, tangential velocity arbitrary
      const Eigen::Vector2d n = face.normal / face.area();
      const Eigen::Vector2d t(-n[1], n[0]);
      const Real un = -face.lt / face.area();
      wl.u = un * n + rs.uniform(-1, 1) * t;
      wr.u = un * n + rs.uniform(-1, 1) * t;
      const auto ql = gas.to_conserved(wl), qr = gas.to_conserved(wr);
      // exact flux of a contact: no mass, pressure force l p, energy p Ubar = -p l_t
      G2::Conserved exact = G2::Conserved::Zero();
      exact[1] = face.normal[0] * wl.p;
      exact[2] = face.normal[1] * wl.p;
      exact[G2::layout::energy] = wl.p * face.normal.dot(wl.u);
      CHECK(rel_err(flux::LowDiffusionECusp{}(ql, qr, face, gas), exact) < 1e-13);
      CHECK(rel_err(flux::Roe{}(ql, qr, face, gas), exact) < 1e-13);
      if (std::abs(wl.rho - wr.rho) > 0.5) CHECK(rel_err(flux::Rusanov{}(ql, qr, face, gas), exact) > 1e-3);
    }
  }
}

TEST_CASE("supersonic faces: Roe and LDE (default) are fully upwind; the printed LDE energy term is not",
          "[flux][lde]") {
  const G2 gas(1.4);
  testing::RandomStates<2, 1> rs(31);
  const flux::LowDiffusionECusp printed{.upwind_supersonic_energy = false};
  int downwind_dependent = 0, total = 0;
  for (bool moving : {false, true}) {
    for (int k = 0; k < 500; ++k) {
      auto wl = rs.primitive(), wr = rs.primitive();
      auto face = rs.face(moving);
      const Eigen::Vector2d n = face.normal / face.area();
      // both sides moving with normal Mach >= 1.3 relative to the face, left to right
      const Real cmax = std::max(gas.sound_speed(wl), gas.sound_speed(wr));
      const Real vn = -face.lt / face.area() + 1.3 * 1.5 * cmax + rs.uniform(0, 1);
      wl.u = vn * n;
      wr.u = (vn + rs.uniform(0, 0.5)) * n;
      const auto ql = gas.to_conserved(wl), qr = gas.to_conserved(wr);
      const auto exact = flux::physical_flux(ql, face, gas);
      CHECK(rel_err(flux::LowDiffusionECusp{}(ql, qr, face, gas), exact) < 1e-13);
      CHECK(rel_err(flux::Roe{}(ql, qr, face, gas), exact) < 1e-13);
      // printed eq. 33: mass and momentum upwind, energy off by p_R (Ubar_R - Cbar)/2 + (p_L (Ubar_L + Cbar) - 2 p_L Ubar_L)/2
      const auto fp = printed(ql, qr, face, gas);
      for (int v : {0, 1, 2, 4}) CHECK(std::abs(fp[v] - exact[v]) < 1e-12 * (1 + std::abs(exact[v])));
      const Real area = face.area();
      const Real ch = 0.5 * area * (gas.sound_speed(wl) + gas.sound_speed(wr));
      const Real cbar = ch - face.lt;
      const Real ubl = face.normal.dot(wl.u), ubr = face.normal.dot(wr.u);
      const Real expected_defect = 0.5 * wl.p * (ubl + cbar) + 0.5 * wr.p * (ubr - cbar) - wl.p * ubl;
      CHECK(fp[3] - exact[3] == Approx(expected_defect).epsilon(1e-10).margin(1e-12));
      ++total;
      if (std::abs(expected_defect) > 1e-6 * (1 + std::abs(exact[3]))) ++downwind_dependent;
    }
  }
  CHECK(downwind_dependent > total * 9 / 10);  // generically not upwind
}

TEST_CASE("LDE pressure split: eq. 35 subsonic branch, each side with its own M, upwind beyond |M| = 1", "[flux][lde]") {
  using flux::detail::pressure_split;
  for (Real m = -2.0; m <= 2.0; m += 0.01) {
    CHECK(pressure_split(m, true) + pressure_split(m, false) == Approx(1.0).margin(1e-14));
    CHECK(pressure_split(m, true) >= 0);
    CHECK(pressure_split(m, false) >= 0);
  }
  CHECK(pressure_split(0.0, true) == Approx(0.5));
  CHECK(pressure_split(1.0 - 1e-12, true) == Approx(1.0).margin(1e-10));  // continuous at M = 1
  CHECK(pressure_split(-1.0 + 1e-12, false) == Approx(1.0).margin(1e-10));
  CHECK(pressure_split(1.5, true) == 1.0);
  CHECK(pressure_split(1.5, false) == 0.0);
  CHECK(pressure_split(-1.5, true) == 0.0);
}

TEST_CASE("LDE carries extra scalars with the mass flux", "[flux][lde]") {
  const G2 gas(1.4);
  testing::RandomStates<2, 1> rs(41);
  for (int k = 0; k < 200; ++k) {
    auto wl = rs.primitive(), wr = rs.primitive();
    wr.phi[0] = wl.phi[0];
    const auto f = flux::LowDiffusionECusp{}(gas.to_conserved(wl), gas.to_conserved(wr), rs.face(true), gas);
    CHECK(f[4] == Approx(f[0] * wl.phi[0]).epsilon(1e-12).margin(1e-13));
  }
}

TEST_CASE("flux kernels in 1D and 3D agree with the 2D kernel on aligned faces", "[flux]") {
  const gas::IdealGas<1> g1(1.4);
  const gas::IdealGas<3> g3(1.4);
  gas::IdealGas<1>::Primitive a1, b1;
  a1.rho = 1.0; a1.u << 0.3; a1.p = 1.0;
  b1.rho = 0.125; b1.u << -0.2; b1.p = 0.1;
  gas::IdealGas<3>::Primitive a3, b3;
  a3.rho = 1.0; a3.u << 0.3, 0, 0; a3.p = 1.0;
  b3.rho = 0.125; b3.u << -0.2, 0, 0; b3.p = 0.1;
  flux::FaceGeometry<1> f1; f1.normal << 1.0;
  flux::FaceGeometry<3> f3; f3.normal << 1.0, 0, 0;
  const auto r1 = flux::LowDiffusionECusp{}(g1.to_conserved(a1), g1.to_conserved(b1), f1, g1);
  const auto r3 = flux::LowDiffusionECusp{}(g3.to_conserved(a3), g3.to_conserved(b3), f3, g3);
  CHECK(r1[0] == Approx(r3[0]));
  CHECK(r1[1] == Approx(r3[1]));
  CHECK(r1[2] == Approx(r3[4]));
  CHECK(r3[2] == 0.0);
  CHECK(r3[3] == 0.0);
}
