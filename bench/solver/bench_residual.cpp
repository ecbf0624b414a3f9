// The number that matters: one evaluation of the whole 2D inviscid residual du/dt of
// CartesianSolver on a fixed 512 x 512 periodic grid (ghost filling, zeroing du/dt, WENO5 on all
// variables, the flux at every x- and y-face, and the divergence update), reported per cell.
// A cell owns one x-face and one y-face, so ns/cell is about twice the per-interface cost of
// bench_flux's BM_Weno5Flux plus the loop, gather and update overhead. The state is a smooth
// deterministic subsonic field. BM_Residual2D takes the thread count as its argument: built
// as bench_residual it is always serial (argument 1 only); built as bench_residual_omp (target
// hilde::openmp, HILDE_USE_OPENMP) parallel::for_each_index runs the grid lines on OpenMP threads.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>

#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/flux/roe.hpp"
#include "hilde/reconstruction/muscl.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/cartesian_solver.hpp"
#include "support/bench_support.hpp"


namespace {

using hilde::Index;
using hilde::Real;
constexpr Index n = 512;

using hilde::bench::per_item;

template <class R, class F>
void BM_Residual2D(benchmark::State& state) {
  if (!hilde::bench::set_threads(state)) return;
  using Solver = hilde::solver::CartesianSolver<2, R, F>;
  const hilde::mesh::CartesianGrid<2> grid({0.0, 0.0}, {1.0, 1.0}, {n, n});
  const std::array<hilde::solver::BoundaryPair, 2> periodic{};
  Solver solver(grid, periodic);
  const auto& gas = solver.gas();
  solver.set_cell_averages(
      [&](const Eigen::Vector2d& x) {
        constexpr Real tau = 2 * M_PI;
        typename Solver::Primitive w;
        w.rho = 1 + 0.2 * std::sin(tau * x[0]) * std::cos(tau * x[1]);
        w.u << 0.3 * std::sin(tau * x[1]), -0.2 * std::cos(tau * x[0]);
        w.p = 1 + 0.1 * std::cos(tau * (x[0] + x[1]));
        return gas.to_conserved(w);
      },
      1);
  auto& u = solver.fields();
  typename Solver::Field k(grid.cells(), Solver::ghosts, Solver::n_vars);
  for (auto _ : state) {
    solver.residual(u, k);
    benchmark::DoNotOptimize(k.raw());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n * n);
  state.counters["ns_per_cell"] = per_item(n * n);
}

using hilde::flux::LowDiffusionECusp;
using hilde::flux::Roe;
using hilde::reconstruction::Muscl;
using hilde::reconstruction::VanLeer;
using hilde::reconstruction::Weno5;

#if defined(HILDE_USE_OPENMP) && defined(_OPENMP)
#define HILDE_BENCH_THREADS ->Arg(1)->Arg(2)
#else
#define HILDE_BENCH_THREADS ->Arg(1)
#endif
BENCHMARK_TEMPLATE(BM_Residual2D, Weno5, LowDiffusionECusp) HILDE_BENCH_THREADS->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_TEMPLATE(BM_Residual2D, Weno5, Roe) HILDE_BENCH_THREADS->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_TEMPLATE(BM_Residual2D, Muscl<VanLeer>, LowDiffusionECusp) HILDE_BENCH_THREADS->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
