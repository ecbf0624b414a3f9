// Reduced isentropic-vortex study (the full one is `isentropic_vortex`, docs/validation.md, section 3):
// three coarse grids, all three schemes, one period on [-10, 10]^2, dt = min(CFL, C h^(5/3)).
// Dimension-by-dimension WENO5 with one flux point per face is formally 2nd order in 2D for this
// nonlinear problem (Zhang, Zhang & Shu 2011); what it buys is a much smaller error than MUSCL's.
// The bounds below sit below the measured values (in the comments) with some margin, so that they
// catch a regression without pinning round-off.
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "isentropic_vortex/isentropic_vortex.hpp"

using namespace hilde;
using examples::VortexScheme;

TEST_CASE("isentropic vortex, reduced grid study: WENO5 converges and beats MUSCL", "[convergence][vortex]") {
  const auto start = std::chrono::steady_clock::now();
  examples::VortexConfig cfg;  // beta 5, free stream (1, 1, 1, 1), L = 10, one period, CFL 0.5, eps 1e-2
  const auto study = examples::run_vortex_study(
      {VortexScheme::weno5_lde, VortexScheme::weno5_roe, VortexScheme::muscl_roe}, {20, 40, 80}, cfg);
  std::printf("%s", examples::format_vortex_study(study, VortexScheme::muscl_roe).c_str());
  std::printf("reduced vortex study: %.1f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());

  const auto& lde = study.of(VortexScheme::weno5_lde);
  const auto& roe = study.of(VortexScheme::weno5_roe);
  const auto& muscl = study.of(VortexScheme::muscl_roe);
  for (const auto* runs : {&lde, &roe}) {
    for (std::size_t k = 1; k < runs->size(); ++k) {
      CHECK((*runs)[k].l1_rho < (*runs)[k - 1].l1_rho);
      CHECK((*runs)[k].linf_rho < (*runs)[k - 1].linf_rho);
    }
  }
  // MUSCL on 20 and 40 cells (h = 1, 0.5 for a vortex core of radius ~1) is not resolved: its L1
  // error falls, its max error does not yet.
  CHECK(muscl[1].l1_rho < muscl[0].l1_rho);
  CHECK(muscl[2].l1_rho < muscl[1].l1_rho);
  CHECK(muscl[2].linf_rho < muscl[1].linf_rho);

  // observed orders 40 -> 80
  const Real o_lde = examples::observed_orders(lde).back(), o_lde_inf = examples::observed_orders(lde, true).back();
  const Real o_muscl = examples::observed_orders(muscl).back();
  CHECK(o_lde > 2.2);
  CHECK(o_lde_inf > 2.8);
  CHECK(o_muscl > 0.9);
  CHECK(o_lde > o_muscl + 1.0);

  // WENO5 against MUSCL at equal grid (80 cells)
  CHECK(muscl[2].l1_rho / lde[2].l1_rho > 5.0);
  CHECK(muscl[2].linf_rho / lde[2].linf_rho > 8.0);
  // LDE and Roe behind the same WENO5 reconstruction agree within 15%
  CHECK(lde[2].l1_rho / roe[2].l1_rho == Approx(1.0).margin(0.15));
}
