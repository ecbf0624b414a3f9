// One implicit pseudo iteration of MultiBlockSolver (Euler: WENO5 + LDE residual, first-order
// upwind Jacobians, one symmetric line Gauss–Seidel sweep along j with block-Thomas solves,
// linearised boundary conditions, dQ halo exchanges, update) on the ellipse O-grid of 193 x 97
// nodes (192 x 96 cells), split 8 x 2 as the NLR 7301 case; per cell. The residual alone is
// timed alongside (BM_Residual), so the implicit overhead is the ratio of the two in one run.
// Built serial (bench_implicit) and with OpenMP (bench_implicit_omp: the argument is the thread
// count). Figures: docs/performance.md, "Implicit pseudo iteration".
#include <benchmark/benchmark.h>

#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/multiblock_solver.hpp"
#include "support/bench_support.hpp"
#include "support/ellipse_ogrid.hpp"

namespace {

using hilde::Index;
constexpr Index ni = 192, nj = 96;
using Solver = hilde::solver::MultiBlockSolver<2, hilde::reconstruction::Weno5, hilde::flux::LowDiffusionECusp>;
using hilde::bench::per_item;

Solver prepared(hilde::time::ImplicitOptions& io) {
  Solver s(hilde::testing::ellipse_blocks(ni, nj, {8, 2}), hilde::testing::ellipse_free_stream(0.0));
  io.cfl = 50;
  io.cfl_ramp = 10;
  for (int it = 0; it < 20; ++it) (void)s.implicit_pseudo_step(io);
  return s;
}

void BM_ImplicitIteration(benchmark::State& state) {
  if (!hilde::bench::set_threads(state)) return;
  hilde::time::ImplicitOptions io;
  Solver s = prepared(io);
  for (auto _ : state) {
    const auto r = s.implicit_pseudo_step(io);
    benchmark::DoNotOptimize(r.l2);
  }
  state.SetItemsProcessed(state.iterations() * ni * nj);
  state.counters["ns_per_cell"] = per_item(ni * nj);
}

void BM_Residual(benchmark::State& state) {
  if (!hilde::bench::set_threads(state)) return;
  hilde::time::ImplicitOptions io;
  Solver s = prepared(io);
  Solver::State u = s.state(), k;
  for (auto _ : state) {
    s.residual(u, k);
    benchmark::DoNotOptimize(k.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * ni * nj);
  state.counters["ns_per_cell"] = per_item(ni * nj);
}

#if defined(HILDE_USE_OPENMP) && defined(_OPENMP)
#define HILDE_BENCH_THREADS ->Arg(1)->Arg(2)
#else
#define HILDE_BENCH_THREADS ->Arg(1)
#endif
BENCHMARK(BM_ImplicitIteration) HILDE_BENCH_THREADS->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Residual) HILDE_BENCH_THREADS->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
