// The whole inviscid residual of MultiBlockSolver on the ellipse O-grid of 193 x 97 nodes
// (192 x 96 cells, tests/support/ellipse_ogrid.hpp), per cell: interface halo exchange, the
// physical boundary ghosts (slip wall, characteristic far field), zeroing du/dt and the WENO5 +
// LDE residual on every block's curvilinear metrics. The state is the deterministic flow after
// 20 pseudo steps from the free stream. BM_MultiBlockResidual<parts_i, parts_j> takes the thread
// count as its argument: built as bench_multiblock it is serial (1 only); as bench_multiblock_omp
// (hilde::openmp) the 8 x 2 split runs its 16 blocks on the threads, the single block its grid
// lines. The same residual distributed over MPI ranks is timed by bench_multiblock_mpi
// (mpi_multiblock_residual.cpp). Figures: docs/performance.md, "Multi-block residual (issue 3)".
#include <benchmark/benchmark.h>

#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/multiblock_solver.hpp"
#include "support/ellipse_ogrid.hpp"
#include "support/bench_support.hpp"


namespace {

using hilde::Index;
constexpr Index ni = 192, nj = 96;
using Solver = hilde::solver::MultiBlockSolver<2, hilde::reconstruction::Weno5, hilde::flux::LowDiffusionECusp>;

using hilde::bench::per_item;

template <int PI, int PJ>
void BM_MultiBlockResidual(benchmark::State& state) {
  if (!hilde::bench::set_threads(state)) return;
  Solver solver(hilde::testing::ellipse_blocks(ni, nj, {PI, PJ}), hilde::testing::ellipse_free_stream(0.02));
  for (int it = 0; it < 20; ++it) (void)solver.pseudo_step();
  Solver::State u = solver.state(), k;
  solver.residual(u, k);
  solver.reset_timings();
  for (auto _ : state) {
    solver.residual(u, k);
    benchmark::DoNotOptimize(k.data());
    benchmark::ClobberMemory();
  }
  const auto& t = solver.timings();
  state.SetItemsProcessed(state.iterations() * ni * nj);
  state.counters["ns_per_cell"] = per_item(ni * nj);
  state.counters["halo_share"] = t.total_seconds > 0 ? t.halo_seconds / t.total_seconds : 0.0;
}

#if defined(HILDE_USE_OPENMP) && defined(_OPENMP)
#define HILDE_BENCH_THREADS ->Arg(1)->Arg(2)
#else
#define HILDE_BENCH_THREADS ->Arg(1)
#endif
BENCHMARK_TEMPLATE(BM_MultiBlockResidual, 8, 2) HILDE_BENCH_THREADS->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_TEMPLATE(BM_MultiBlockResidual, 1, 1) HILDE_BENCH_THREADS->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
