// Inviscid interface fluxes alone, then WENO5 reconstruction and flux together, on 2D ideal-gas
// states (4 conserved variables) through a static Cartesian face (normal e_x * h, l_t = 0, as in
// the 512 x 512 residual benchmark). BM_InviscidFlux<F> evaluates F on 4096 precomputed pairs of
// deterministic random subsonic states (rho, p in [0.5, 2], |u_d| <= 0.3, so |M| < 0.75 with
// both signs of the normal velocity), i.e. the flux kernel including its two conversions to
// primitive variables. BM_Weno5Flux<F> reconstructs the left and right states of every
// interface of a grid line from the cell averages (solver::reconstruct_states, all 4 variables)
// and applies F: the per-interface work of the residual without its loop and update overhead.
// The *Block variants do what the residual loop does on a uniform grid (solver::detail): faces in
// blocks of four (LDE: four faces per kernel call, in SIMD lanes) and, for WENO5, every cell
// reconstructed once along the line. All variants give the same numbers. Time per interface.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/flux/roe.hpp"
#include "hilde/flux/rusanov.hpp"
#include "hilde/gas/ideal_gas.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/residual.hpp"
#include "support/bench_support.hpp"

namespace {

using hilde::Index;
using hilde::Real;
using G = hilde::gas::IdealGas<2>;
using Conserved = G::Conserved;
constexpr int nv = G::n_vars;
constexpr Index n_faces = 4096;

using hilde::bench::per_item;

hilde::flux::FaceGeometry<2> cartesian_face() {
  hilde::flux::FaceGeometry<2> f;
  f.normal << 1.0 / 512.0, 0.0;
  f.lt = 0;
  return f;
}

Conserved random_subsonic(std::mt19937_64& rng, const G& gas) {
  std::uniform_real_distribution<Real> thermo(0.5, 2.0), vel(-0.3, 0.3);
  G::Primitive w;
  w.rho = thermo(rng);
  w.p = thermo(rng);
  w.u << vel(rng), vel(rng);
  return gas.to_conserved(w);
}

template <class F>
void BM_InviscidFlux(benchmark::State& state) {
  const G gas(1.4);
  const F flux{};
  const auto face = cartesian_face();
  std::mt19937_64 rng(12345);
  std::vector<Conserved> ql(n_faces), qr(n_faces), out(n_faces);
  for (Index f = 0; f < n_faces; ++f) {
    ql[static_cast<std::size_t>(f)] = random_subsonic(rng, gas);
    qr[static_cast<std::size_t>(f)] = random_subsonic(rng, gas);
  }
  for (auto _ : state) {
    for (std::size_t f = 0; f < static_cast<std::size_t>(n_faces); ++f) out[f] = flux(ql[f], qr[f], face, gas);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n_faces);
  state.counters["ns_per_interface"] = per_item(n_faces);
}
BENCHMARK_TEMPLATE(BM_InviscidFlux, hilde::flux::LowDiffusionECusp);
BENCHMARK_TEMPLATE(BM_InviscidFlux, hilde::flux::Roe);
BENCHMARK_TEMPLATE(BM_InviscidFlux, hilde::flux::Rusanov);

template <class F>
void BM_InviscidFluxBlock(benchmark::State& state) {
  const G gas(1.4);
  const F flux{};
  const auto face = cartesian_face();
  constexpr int B = hilde::solver::detail::face_block;
  std::mt19937_64 rng(12345);
  std::vector<Conserved> ql(n_faces), qr(n_faces), out(n_faces);
  for (Index f = 0; f < n_faces; ++f) {
    ql[static_cast<std::size_t>(f)] = random_subsonic(rng, gas);
    qr[static_cast<std::size_t>(f)] = random_subsonic(rng, gas);
  }
  for (auto _ : state) {
    for (Index f = 0; f + B <= n_faces; f += B)
      hilde::solver::detail::face_fluxes<B>(flux, ql.data() + f, qr.data() + f, face, gas, out.data() + f);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n_faces);
  state.counters["ns_per_interface"] = per_item(n_faces);
}
BENCHMARK_TEMPLATE(BM_InviscidFluxBlock, hilde::flux::LowDiffusionECusp);
BENCHMARK_TEMPLATE(BM_InviscidFluxBlock, hilde::flux::Roe);


template <class F>
void BM_Weno5Flux(benchmark::State& state) {
  const G gas(1.4);
  const F flux{};
  const hilde::reconstruction::Weno5 weno;
  const auto face = cartesian_face();
  const auto s = hilde::bench::line_states(n_faces + 5, gas);
  std::vector<Conserved> out(n_faces);
  for (auto _ : state) {
    Conserved ql, qr;
    for (Index f = 0; f < n_faces; ++f) {
      hilde::solver::reconstruct_states(weno, s.data() + f * nv, nv, ql, qr);
      out[static_cast<std::size_t>(f)] = flux(ql, qr, face, gas);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n_faces);
  state.counters["ns_per_interface"] = per_item(n_faces);
}
BENCHMARK_TEMPLATE(BM_Weno5Flux, hilde::flux::LowDiffusionECusp);
BENCHMARK_TEMPLATE(BM_Weno5Flux, hilde::flux::Roe);

template <class F>
void BM_Weno5FluxBlock(benchmark::State& state) {
  const G gas(1.4);
  const F flux{};
  const hilde::reconstruction::Weno5 weno;
  const auto face = cartesian_face();
  const auto s = hilde::bench::line_states(n_faces + 5, gas);
  constexpr int B = hilde::solver::detail::face_block;
  std::vector<Conserved> out(n_faces);
  for (auto _ : state) {
    // face f between cells f-1 and f; cell 0 of the line is stored at s[3 * nv]
    hilde::solver::detail::LineStates<hilde::reconstruction::Weno5, Conserved> line{weno, s.data() + 3 * nv, nv};
    std::array<Conserved, B> ql, qr;
    for (Index f = 0; f + B <= n_faces; f += B) {
      line.next<B>(f, ql.data(), qr.data());
      hilde::solver::detail::face_fluxes<B>(flux, ql.data(), qr.data(), face, gas, out.data() + f);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n_faces);
  state.counters["ns_per_interface"] = per_item(n_faces);
}
BENCHMARK_TEMPLATE(BM_Weno5FluxBlock, hilde::flux::LowDiffusionECusp);
BENCHMARK_TEMPLATE(BM_Weno5FluxBlock, hilde::flux::Roe);

}  // namespace

BENCHMARK_MAIN();
