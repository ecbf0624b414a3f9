// The inner iteration of the 2D RANS LCO case over the MPI ranks mpirun starts (the performance
// issue's "2 MPI ranks against 1: efficiency >= 90 %"): lco2d's solver (WENO5 + LDE + Central4 + SA)
// with an MpiCommunicator on Case E's 193 x 97 NLR 7301 O-grid in 16 blocks (the blocks spread over
// the ranks), M = 0.768, Re = 1.727e6, a rigid airfoil at 0.05 deg. 100 steady implicit iterations
// (CFL ramp to 50), one dual-time step dt = 0.04, then in a second step past its CFL ramp
// `iterations` inner iterations between barriers per repeat, with the main case's inner settings
// (CFL 1000 after a 6-iteration ramp, kept line systems, the left-hand side kept over the step,
// refactored in the ramp, in single precision). Every repeat takes the slowest rank's wall time
// (MPI_Wtime); reports the median per inner iteration and per cell; the efficiency of n ranks is
// time(1 rank) / (n time(n ranks)). A plain driver, not Google Benchmark: its adaptive iteration
// counts would differ between ranks and leave collectives unmatched.
//   OMP_NUM_THREADS=1 mpirun --allow-run-as-root -n 2 build/bench/bench_rans_inner_mpi [repeats [iterations]]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <vector>

#include <mpi.h>

#include "hilde/parallel/mpi_communicator.hpp"
#include "lco2d/lco2d.hpp"
#include "lco2d/lib/lco2d_output.hpp"
#include "steady_airfoil/lib/run_airfoil_impl.hpp"

namespace {
using namespace hilde;
using Mpi = parallel::MpiCommunicator;
using Solver = solver::MultiBlockSolver<2, reconstruction::Weno5, flux::LowDiffusionECusp, time::SspRk3, 1, Mpi,
                                        examples::detail::AirfoilRans>;

double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  return x[x.size() / 2];
}
}  // namespace

int main(int argc, char* argv[]) {
  const parallel::MpiSession session(argc, argv);
  Mpi comm;
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 5;
  const int iterations = argc > 2 ? std::atoi(argv[2]) : 20;
  if (repeats < 1 || iterations < 1) {
    if (comm.rank() == 0) std::fprintf(stderr, "usage: bench_rans_inner_mpi [repeats >= 1 [iterations >= 1]]\n");
    return 2;
  }
  const examples::SteadyAirfoilConfig cfg = examples::default_lco2d_config().airfoil;  // Case E, 193 x 97
  const auto pb = examples::detail::make_airfoil_problem(cfg, {});
  const auto physics = examples::detail::airfoil_rans(cfg);
  Solver::Primitive fs;
  fs.rho = pb.free_stream.rho;
  fs.u = pb.free_stream.u;
  fs.p = pb.free_stream.p;
  fs.phi = physics.model.far_field_values();
  Solver s(pb.grid, fs, Solver::gas_type(cfg.gamma), reconstruction::Weno5(cfg.weno_epsilon), flux::LowDiffusionECusp{},
           solver::MultiBlockOptions{1.0, true}, time::SspRk3{}, comm, physics);
  s.set_motion(mesh::pitch_plunge(0.05 * std::numbers::pi / 180, 0, 0, 0, Eigen::Vector2d(pb.x_ref, pb.y_ref)));
  time::ImplicitOptions so;
  so.cfl = 50;
  so.cfl_ramp = 100;
  so.cache_lines = true;
  so.lhs_single = true;
  for (int it = 0; it < 100; ++it) (void)s.implicit_pseudo_step(so);
  // the README main case's inner settings
  const time::ImplicitOptions io = examples::lco2d_detail::implicit_options(examples::main_lco2d_config());
  time::DualTimeOptions dto;
  dto.dt = 0.04;
  dto.max_inner = 10;
  s.start_physical_time();
  (void)s.dual_time_step(dto, io);
  s.begin_physical_step(dto);
  Index m = 0;
  for (; m < io.cfl_ramp + 1; ++m) (void)s.inner_iteration(io, m);  // past the ramp
  std::vector<double> per_iteration;
  Real last_l2 = 0;
  for (int r = 0; r < repeats; ++r) {
    MPI_Barrier(MPI_COMM_WORLD);
    const double t0 = MPI_Wtime();
    for (int k = 0; k < iterations; ++k) last_l2 = s.inner_iteration(io, m++).l2;
    double local = MPI_Wtime() - t0, slowest = 0;
    MPI_Allreduce(&local, &slowest, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    per_iteration.push_back(slowest / iterations);
  }
  if (comm.rank() == 0) {
    const double t = median(per_iteration);
    const auto cells = static_cast<double>(s.total_cells());
    std::printf("ranks %d, %.0f cells: %.3f ms per inner iteration (median of %d x %d), %.1f ns per cell, "
                "%.1f ns x ranks per cell; last L2 residual %.15e (the same on any number of ranks)\n",
                comm.size(), cells, 1e3 * t, repeats, iterations, 1e9 * t / cells, 1e9 * t * comm.size() / cells,
                last_l2);
  }
  return 0;
}
