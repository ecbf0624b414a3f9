// WENO5 reconstruction alone: the left and right face values of all 4 conserved variables of a
// 2D state at every interface of one grid line (6-cell stencil, 8 edge values per interface),
// read from an interleaved (cell-major) array as the residual loop reads it. Reported as time
// per interface. The states are deterministic random perturbations of a smooth profile, so the
// nonlinear weights are neither all optimal nor all degenerate. BM_Weno5_PerVariable calls the
// public scalar API (Weno5::face_values) variable by variable; BM_Weno5_AllVariables calls
// solver::reconstruct_states face by face (both reconstruct two cells per face, one edge each);
// BM_Weno5_Line walks the line as the residual loop does (solver::detail::LineStates): every
// cell once, both edges, four cells per call. All three give the same numbers.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "hilde/gas/ideal_gas.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/residual.hpp"
#include "support/bench_support.hpp"

namespace {

using hilde::Index;
using hilde::Real;
using G = hilde::gas::IdealGas<2>;
constexpr int nv = G::n_vars;
constexpr Index n_faces = 1024;  // faces of one line; 1030 states = 32 KiB, stays in L1/L2

using hilde::bench::per_item;


void BM_Weno5_PerVariable(benchmark::State& state) {
  const auto s = hilde::bench::line_states(n_faces + 5);
  const hilde::reconstruction::Weno5 weno;
  std::vector<Real> out(static_cast<std::size_t>(2 * nv * n_faces));
  for (auto _ : state) {
    for (Index f = 0; f < n_faces; ++f) {
      const Real* first = s.data() + f * nv;
      for (int v = 0; v < nv; ++v) {
        std::array<Real, 6> st;
        for (int m = 0; m < 6; ++m) st[static_cast<std::size_t>(m)] = first[m * nv + v];
        const auto fp = weno.face_values(std::span<const Real, 6>(st));
        out[static_cast<std::size_t>(2 * (nv * f + v))] = fp.left;
        out[static_cast<std::size_t>(2 * (nv * f + v) + 1)] = fp.right;
      }
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n_faces);
  state.counters["ns_per_interface"] = per_item(n_faces);
}
BENCHMARK(BM_Weno5_PerVariable);

void BM_Weno5_AllVariables(benchmark::State& state) {
  const auto s = hilde::bench::line_states(n_faces + 5);
  const hilde::reconstruction::Weno5 weno;
  std::vector<G::Conserved> left(static_cast<std::size_t>(n_faces)), right(static_cast<std::size_t>(n_faces));
  for (auto _ : state) {
    for (Index f = 0; f < n_faces; ++f)
      hilde::solver::reconstruct_states(weno, s.data() + f * nv, nv, left[static_cast<std::size_t>(f)],
                                        right[static_cast<std::size_t>(f)]);
    benchmark::DoNotOptimize(left.data());
    benchmark::DoNotOptimize(right.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n_faces);
  state.counters["ns_per_interface"] = per_item(n_faces);
}
BENCHMARK(BM_Weno5_AllVariables);

void BM_Weno5_Line(benchmark::State& state) {
  const auto s = hilde::bench::line_states(n_faces + 5);
  const hilde::reconstruction::Weno5 weno;
  constexpr int B = hilde::solver::detail::face_block;
  std::vector<G::Conserved> left(static_cast<std::size_t>(n_faces)), right(static_cast<std::size_t>(n_faces));
  for (auto _ : state) {
    // face f between cells f-1 and f; cell 0 of the line is stored at s[3 * nv]
    hilde::solver::detail::LineStates<hilde::reconstruction::Weno5, G::Conserved> line{weno, s.data() + 3 * nv, nv};
    for (Index f = 0; f + B <= n_faces; f += B)
      line.next<B>(f, left.data() + f, right.data() + f);
    benchmark::DoNotOptimize(left.data());
    benchmark::DoNotOptimize(right.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n_faces);
  state.counters["ns_per_interface"] = per_item(n_faces);
}
BENCHMARK(BM_Weno5_Line);

}  // namespace

BENCHMARK_MAIN();
