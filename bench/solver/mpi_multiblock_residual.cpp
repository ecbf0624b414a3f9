// The whole inviscid residual of bench_multiblock.cpp (ellipse O-grid, 193 x 97 nodes, 8 x 2
// blocks) distributed over the ranks mpirun starts, timed with MPI_Wtime: every repeat runs
// `evaluations` residuals between barriers and takes the slowest rank's wall time. Reports
// ns per cell (wall time / all cells), the same times the ranks (comparable with one rank's
// ns/cell: efficiency = ns(1 rank) / that), the share of the residual spent in the halo
// exchange (MultiBlockSolver::timings(): packing, messages, waiting) and, separately, the time of
// the exchange alone. A plain driver, not Google Benchmark: its adaptive iteration counts would
// differ between ranks and leave collectives unmatched.
//   mpirun --allow-run-as-root -n 2 build/bench/bench_multiblock_mpi [repeats [evaluations]]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/parallel/mpi_communicator.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/halo_exchange.hpp"
#include "hilde/solver/multiblock_solver.hpp"
#include "support/ellipse_ogrid.hpp"

#if defined(HILDE_USE_OPENMP) && defined(_OPENMP)
#include <omp.h>
#endif

namespace {
using hilde::Index;
using hilde::Real;
using Mpi = hilde::parallel::MpiCommunicator;
using Solver = hilde::solver::MultiBlockSolver<2, hilde::reconstruction::Weno5, hilde::flux::LowDiffusionECusp,
                                               hilde::time::SspRk3, 0, Mpi>;
constexpr Index ni = 192, nj = 96;

Real median(std::vector<Real> x) {
  std::sort(x.begin(), x.end());
  return x[x.size() / 2];
}
}  // namespace

int main(int argc, char* argv[]) {
  const hilde::parallel::MpiSession session(argc, argv);
  Mpi comm;
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 7;
  const int evaluations = argc > 2 ? std::atoi(argv[2]) : 100;
  if (repeats < 1 || evaluations < 1) {
    if (comm.rank() == 0) std::fprintf(stderr, "usage: bench_multiblock_mpi [repeats >= 1 [evaluations >= 1]]\n");
    return 2;
  }
  int threads = 1;
#if defined(HILDE_USE_OPENMP) && defined(_OPENMP)
  threads = omp_get_max_threads();
#endif

  Solver solver(hilde::testing::ellipse_blocks(ni, nj, {8, 2}), hilde::testing::ellipse_free_stream(0.02), {}, {}, {},
                {}, {}, comm);
  for (int it = 0; it < 20; ++it) (void)solver.pseudo_step();
  Solver::State u = solver.state(), k;
  solver.residual(u, k);
  hilde::solver::HaloExchange<2, Mpi> halo(solver.grid(), solver.partition());

  const Real cells = Real(ni * nj);
  std::vector<Real> wall, share_max, share_mean, exchange;
  for (int r = 0; r < repeats; ++r) {
    comm.barrier();
    solver.reset_timings();
    const double t0 = MPI_Wtime();
    for (int e = 0; e < evaluations; ++e) solver.residual(u, k);
    const double t = MPI_Wtime() - t0;
    const Real share = solver.timings().halo_seconds / t;
    wall.push_back(comm.allreduce_max(t) / evaluations);
    share_max.push_back(comm.allreduce_max(share));
    share_mean.push_back(comm.allreduce_sum(share) / comm.size());
    comm.barrier();
    const double t1 = MPI_Wtime();
    for (int e = 0; e < evaluations; ++e) halo(u, comm);
    exchange.push_back(comm.allreduce_max(MPI_Wtime() - t1) / evaluations);
  }
  if (comm.rank() == 0) {
    const Real best = *std::min_element(wall.begin(), wall.end()), med = median(wall);
    std::printf("ranks %d, threads/rank %d, %lld cells in %d blocks, %d repeats x %d residuals\n", comm.size(), threads,
                static_cast<long long>(ni * nj), solver.blocks(), repeats, evaluations);
    std::printf("residual wall time: best %.4f ms, median %.4f ms\n", 1e3 * best, 1e3 * med);
    std::printf("ns/cell (wall / all cells): best %.2f, median %.2f\n", 1e9 * best / cells, 1e9 * med / cells);
    std::printf("ns/cell x ranks:            best %.2f, median %.2f\n", 1e9 * best * comm.size() / cells,
                1e9 * med * comm.size() / cells);
    std::printf("halo share of the residual (median): largest over ranks %.1f %%, mean %.1f %%\n", 100 * median(share_max),
                100 * median(share_mean));
    std::printf("halo exchange alone: median %.2f us per exchange\n", 1e6 * median(exchange));
  }
  return 0;
}
