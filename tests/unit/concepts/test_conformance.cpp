// Every model satisfies its concept, and things that are not models are rejected.
#include <catch2/catch.hpp>

#include "hilde/flux/concepts.hpp"
#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/flux/roe.hpp"
#include "hilde/flux/rusanov.hpp"
#include "hilde/gas/concepts.hpp"
#include "hilde/gas/ideal_gas.hpp"
#include "hilde/reconstruction/concepts.hpp"
#include "hilde/reconstruction/first_order.hpp"
#include "hilde/reconstruction/muscl.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/reconstruction/weno5z.hpp"
#include "hilde/time/concepts.hpp"
#include "hilde/time/ssp_rk3.hpp"

using namespace hilde;

namespace {
struct OddStencil {  // odd stencil: no face in the middle
  static constexpr int stencil_size = 5;
  static constexpr int formal_order = 5;
  [[nodiscard]] FacePair<Real> face_values(std::span<const Real, 5> s) const { return {s[2], s[2]}; }
};
struct NoOrder {  // lacks formal_order
  static constexpr int stencil_size = 2;
  [[nodiscard]] FacePair<Real> face_values(std::span<const Real, 2> s) const { return {s[0], s[1]}; }
};
struct WrongReturn {  // flux returning a scalar
  template <class Q, class F, class G>
  Real operator()(const Q&, const Q&, const F&, const G&) const { return 0; }
};
struct NotAGas {};
}  // namespace

TEST_CASE("models satisfy their concepts", "[concepts]") {
  STATIC_REQUIRE(gas::GasModel<gas::IdealGas<2, 1>>);
  STATIC_REQUIRE(reconstruction::Reconstruction<reconstruction::FirstOrder>);
  STATIC_REQUIRE(reconstruction::Reconstruction<reconstruction::Muscl<reconstruction::Minmod>>);
  STATIC_REQUIRE(reconstruction::Reconstruction<reconstruction::Weno5>);
  STATIC_REQUIRE(reconstruction::Reconstruction<reconstruction::Weno5Z>);
  STATIC_REQUIRE(reconstruction::ghost_layers<reconstruction::Weno5> == 3);
  STATIC_REQUIRE(reconstruction::ghost_layers<reconstruction::Muscl<>> == 2);
  STATIC_REQUIRE(flux::InviscidFlux<flux::LowDiffusionECusp, gas::IdealGas<3, 1>>);
  STATIC_REQUIRE(flux::InviscidFlux<flux::Roe, gas::IdealGas<2>>);
  STATIC_REQUIRE(flux::InviscidFlux<flux::Rusanov, gas::IdealGas<1>>);
  STATIC_REQUIRE(time::TimeScheme<time::SspRk3>);
  STATIC_REQUIRE(!time::SspRk3::is_implicit);
}

TEST_CASE("non-models are rejected", "[concepts]") {
  STATIC_REQUIRE(!reconstruction::Reconstruction<OddStencil>);
  STATIC_REQUIRE(!reconstruction::Reconstruction<NoOrder>);
  STATIC_REQUIRE(!flux::InviscidFlux<WrongReturn, gas::IdealGas<2>>);
  STATIC_REQUIRE(!gas::GasModel<NotAGas>);
  STATIC_REQUIRE(!time::TimeScheme<NotAGas>);
}
