// DES97 and DDES on plain values (turbulence/des.hpp): the length scales as defined; where
// C_DES Delta >= d both are SA bit for bit; where it is not, DES97 is SA with d replaced by
// C_DES Delta; DDES's shielding f_d is ~0 in a log layer (RANS kept) and ~1 outside the boundary
// layer (DES97's scale), so on a wall-parallel grid finer than the boundary layer DES97 switches
// inside it and DDES does not (the grid-induced-separation case of Spalart et al. 2006).
#include <catch2/catch.hpp>
#include <cmath>

#include "hilde/turbulence/des.hpp"
#include "hilde/turbulence/spalart_allmaras.hpp"

using namespace hilde;
using turbulence::CellState;

namespace {
/// A cell of a turbulent log layer at Re = 5e6 per chord: u_tau = 0.04 U, nu_t = kappa u_tau y,
/// |du/dy| = u_tau / (kappa y), nu_tilde from nu_t = nu_tilde f_v1 (fully turbulent: nu_tilde ~ nu_t).
CellState<2, 1> log_layer_cell(Real y, Real delta_cell, Real re = 5e6) {
  const Real kappa = 0.41, u_tau = 0.04;
  CellState<2, 1> c;
  c.rho = 1;
  c.nu = 1;  // nu_inf units: nu_dim = U c / Re
  c.wall_distance = y;
  const Real dudy = u_tau / (kappa * y);  // U/c per chord
  c.vorticity = dudy;
  c.velocity_gradient = dudy;
  c.phi[0] = kappa * u_tau * y * re;  // nu_t / nu_inf, large: f_v1 ~ 1
  c.grad_phi(1, 0) = kappa * u_tau * re;
  c.cell_size = delta_cell;
  return c;
}
}  // namespace

TEST_CASE("DES length scales: DES97 = min(d, C_DES Delta); both equal SA where C_DES Delta >= d",
          "[turbulence][des]") {
  const turbulence::SpalartAllmaras sa;
  const turbulence::Des97 des;
  const turbulence::Ddes ddes;
  STATIC_REQUIRE(turbulence::TurbulenceModel<turbulence::Des97>);
  STATIC_REQUIRE(turbulence::needs_cell_size<turbulence::Des97>);
  STATIC_REQUIRE_FALSE(turbulence::needs_velocity_gradient<turbulence::Des97>);
  STATIC_REQUIRE(turbulence::needs_velocity_gradient<turbulence::Ddes>);
  STATIC_REQUIRE_FALSE(turbulence::needs_cell_size<turbulence::SpalartAllmaras>);
  CHECK(des.length_scale(0.1, 1.0) == 0.1);
  CHECK(des.length_scale(1.0, 1.0) == Approx(0.65));
  const Real re = 5e6;
  // a coarse cell (Delta = 1): C_DES Delta = 0.65 > d = 0.01 -> RANS, SA's source bit for bit
  auto c = log_layer_cell(0.01, 1.0, re);
  CHECK(des.source(c, re)[0] == sa.source(c, re)[0]);
  CHECK(des.source_jacobian(c, re)[0] == sa.source_jacobian(c, re)[0]);
  CHECK(ddes.source(c, re)[0] == sa.source(c, re)[0]);
  CHECK(des.eddy_viscosity(1.0, c.phi, 1.0) == sa.eddy_viscosity(1.0, c.phi, 1.0));
  CHECK(des.far_field_values()[0] == sa.far_field_values()[0]);
  // a fine cell (Delta = 0.004): C_DES Delta = 0.0026 < d -> DES97 is SA with d = 0.0026
  c = log_layer_cell(0.01, 0.004, re);
  auto as_sa = c;
  as_sa.wall_distance = 0.65 * 0.004;
  CHECK(des.source(c, re)[0] == sa.source(as_sa, re)[0]);
  CHECK(des.source_terms(c, re).destruction > sa.source_terms(c, re).destruction);  // shorter length
  const auto L = des.length(c, re);
  CHECK(L.les_mode());
  CHECK(L.d_tilde == Approx(0.0026));
  CHECK(L.f_d == 1);
}

TEST_CASE("DDES: shielded in the log layer, DES97 outside the boundary layer", "[turbulence][des]") {
  const turbulence::Ddes ddes;
  const turbulence::Des97 des;
  const turbulence::SpalartAllmaras sa;
  const Real re = 5e6;
  // log layer: r_d = (nu_t + nu) / (Re |du/dy| kappa^2 d^2) ~ 1, f_d = 1 - tanh(8^3) = 0 -> d kept
  for (Real y : {1e-3, 3e-3, 1e-2}) {
    const auto c = log_layer_cell(y, 0.004, re);  // C_DES Delta = 0.0026: DES97 LES for y > 0.0026
    const auto L = ddes.length(c, re);
    INFO("y = " << y << ": r_d " << L.r_d << ", f_d " << L.f_d);
    CHECK(L.r_d == Approx(1.0).epsilon(0.02));  // f_v1 + 1 / (Re u_tau kappa y)
    CHECK(L.f_d < 1e-12);
    CHECK(L.d_tilde == Approx(y).epsilon(1e-12));
    CHECK(ddes.source(c, re)[0] == Approx(sa.source(c, re)[0]).epsilon(1e-12));
    CHECK(des.length(c, re).les_mode() == (y > 0.0026));
  }
  // outside the boundary layer: little eddy viscosity, a velocity gradient (a free shear layer):
  // r_d << 1, f_d -> 1, the DES97 scale
  CellState<2, 1> o;
  o.rho = 1;
  o.nu = 1;
  o.wall_distance = 0.5;
  o.vorticity = 2.0;
  o.velocity_gradient = 2.0;
  o.phi[0] = 50;  // nu_t / nu_inf = 50 at Re 5e6
  o.cell_size = 0.01;
  const auto L = ddes.length(o, re);
  CHECK(L.r_d < 1e-3);  // (nu_t + nu) / (Re |grad u| kappa^2 d^2) = 1.2e-4
  CHECK(L.f_d == Approx(1.0).margin(1e-8));
  CHECK(L.d_tilde == Approx(0.0065));
  CHECK(ddes.source(o, re)[0] == Approx(des.source(o, re)[0]).epsilon(1e-5));  // 1 - f_d = 9e-10, measured 1.0e-6 apart
  // no velocity gradient given (a solver that does not fill it): r_d infinite, RANS
  o.velocity_gradient = 0;
  CHECK(ddes.length(o, re).f_d == 0);
  CHECK(ddes.length(o, re).d_tilde == 0.5);
  // bad constants are refused
  CHECK_THROWS(turbulence::Des97(turbulence::DesConstants{.c_des = 0}));
}

TEST_CASE("SpalartAllmarasHybrid: SA, DES97 and DDES chosen at run time, each bit for bit", "[turbulence][des]") {
  using turbulence::HybridMode;
  const turbulence::SpalartAllmaras sa;
  const turbulence::Des97 des;
  const turbulence::Ddes ddes;
  const turbulence::SpalartAllmarasHybrid h_rans, h_des(HybridMode::des97), h_ddes(HybridMode::ddes);
  STATIC_REQUIRE(turbulence::TurbulenceModel<turbulence::SpalartAllmarasHybrid>);
  STATIC_REQUIRE(turbulence::HasDesLength<turbulence::SpalartAllmarasHybrid>);
  STATIC_REQUIRE(turbulence::HasDesLength<turbulence::Ddes>);
  STATIC_REQUIRE_FALSE(turbulence::HasDesLength<turbulence::SpalartAllmaras>);
  const Real re = 5e6;
  int cells = 0;
  for (Real y : {1e-4, 1e-3, 3e-3, 1e-2, 0.1})
    for (Real delta : {1e-3, 4e-3, 0.05}) {
      auto c = log_layer_cell(y, delta, re);
      for (Real scale : {1.0, 0.01}) {  // a log layer, and one with little eddy viscosity (DDES f_d -> 1)
        c.phi[0] *= scale;
        ++cells;
        CHECK(h_rans.source(c, re)[0] == sa.source(c, re)[0]);
        CHECK(h_rans.source_jacobian(c, re)[0] == sa.source_jacobian(c, re)[0]);
        CHECK(h_des.source(c, re)[0] == des.source(c, re)[0]);
        CHECK(h_des.source_jacobian(c, re)[0] == des.source_jacobian(c, re)[0]);
        CHECK(h_ddes.source(c, re)[0] == ddes.source(c, re)[0]);
        CHECK(h_ddes.source_jacobian(c, re)[0] == ddes.source_jacobian(c, re)[0]);
        CHECK(h_ddes.length(c, re).d_tilde == ddes.length(c, re).d_tilde);
        CHECK(h_des.length(c, re).d_tilde == des.length(c, re).d_tilde);
        // the RANS mode never switches, and reports its C_DES Delta
        CHECK(h_rans.length(c, re).d_tilde == y);
        CHECK_FALSE(h_rans.length(c, re).les_mode());
        CHECK(h_rans.length(c, re).les == 0.65 * delta);
        CHECK(h_rans.length_scale(y, delta) == y);
        CHECK(h_des.length_scale(y, delta) == std::min(y, 0.65 * delta));
      }
    }
  CHECK(cells == 30);
  CHECK(h_rans.eddy_viscosity(1.0, turbulence::SpalartAllmaras::Scalars(40.0), 1.0) ==
        sa.eddy_viscosity(1.0, turbulence::SpalartAllmaras::Scalars(40.0), 1.0));
  CHECK(h_ddes.mode() == HybridMode::ddes);
}
