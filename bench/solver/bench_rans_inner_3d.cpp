// The inner iteration of the LCO case in 3D against 2D, per cell (the 3D DES issue's target: the
// 3D inner iteration within 1.5x of the 2D per cell, memory <= 3 kB per cell; docs/performance.md,
// "3D against 2D"): lco2d's 2D solver and lco3d's 3D solver (WENO5 + LDE + Central4 + SA) with the
// same number of cells, 18 432: the 2D one on Case E's 193 x 97 NLR 7301 O-grid (8 x 2 blocks), the
// 3D one on the 97 x 49 section extruded over 4 span cells of 3.33 c (periodic; 8 x 2 x 1 blocks);
// M = 0.768, Re = 1.727e6, a rigid airfoil at 0.05 deg; 100 steady
// implicit iterations first, then inner iterations of a dual-time step dt = 0.04 with lco2d's inner
// settings (CFL 1000 after a 6-iteration ramp, one symmetric sweep, kept line systems, the
// left-hand side kept over the step: time.lhs_every = 100).
//   BM_Inner2d/threads, BM_Inner3d/threads: one inner iteration after the ramp; ns_per_cell, and
//     bytes_per_cell: the resident memory the solver added when it was built and iterated, per cell;
//   BM_Inner2dRefactor, BM_Inner2dSingle: the 2D one with lco2d's main case's time.lhs_refactor
//     (the raw blocks kept too), and with time.lhs_single on top (the kept systems in float).
// Run one benchmark per process (--benchmark_filter) for bytes_per_cell: a process reuses freed pages.
#include <benchmark/benchmark.h>

#include <fstream>
#include <memory>
#include <numbers>
#include <unistd.h>

#include "hilde/mesh/extrude.hpp"
#include "lco2d/lco2d.hpp"
#include "lco2d/lib/lco2d_output.hpp"
#include "lco3d/lib/solver3d.hpp"
#include "steady_airfoil/lib/run_airfoil_impl.hpp"
#include "support/bench_support.hpp"

namespace {

using namespace hilde;
using Solver2 = examples::detail::RansSolverLDE;
using Solver3 = examples::lco3d::RansSolver3dLDE;

/// Resident set size of the process [bytes] (/proc/self/statm).
double resident_bytes() {
  std::ifstream f("/proc/self/statm");
  long pages = 0, resident = 0;
  f >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

/// Case E's section: 193 x 97 nodes in 2D, 97 x 49 for the 3D grid (the same cell count).
examples::SteadyAirfoilConfig section(int dim) {
  examples::SteadyAirfoilConfig cfg = examples::default_lco2d_config().airfoil;  // Case E, 193 x 97
  if (dim == 3) {
    cfg.ni = 97;
    cfg.nj = 49;
  }
  return cfg;
}

/// Variants of the kept left-hand side: lco2d's defaults, + lhs_refactor, + lhs_single.
enum class Lhs { kept, refactor, single };

time::ImplicitOptions inner_options(Lhs v) {
  // lco2d's defaults: CFL 1000 after a 6-iteration ramp from 1, kept line systems, lhs_every 100
  time::ImplicitOptions io = examples::lco2d_detail::implicit_options(examples::default_lco2d_config());
  io.lhs_refactor = v != Lhs::kept;
  io.lhs_single = v == Lhs::single;
  return io;
}

template <class Solver>
struct Started {
  std::unique_ptr<Solver> s;
  double bytes_per_cell = 0;
};

/// The solver of dimension D after its steady start (built once per process).
template <class Solver, Lhs V>
const Started<Solver>& started() {
  static const Started<Solver> st = [] {
    constexpr int D = Solver::dim;
    const auto cfg = section(D);
    const auto pb = examples::detail::make_airfoil_problem(cfg, {});
    const auto physics = [&] {
      if constexpr (D == 2)
        return examples::detail::airfoil_rans(cfg);
      else  // SA as the hybrid model's RANS mode
        return examples::lco3d::Rans3d{examples::detail::airfoil_rans(cfg).transport, turbulence::SpalartAllmarasHybrid()};
    }();
    typename Solver::Primitive fs;
    fs.rho = pb.free_stream.rho;
    fs.u.setZero();
    fs.u.template head<2>() = pb.free_stream.u;
    fs.p = pb.free_stream.p;
    fs.phi = physics.model.far_field_values();
    Eigen::Matrix<Real, D, 1> ea = Eigen::Matrix<Real, D, 1>::Zero();
    ea[0] = pb.x_ref;
    ea[1] = pb.y_ref;
    Started<Solver> out;
    const double before = resident_bytes();
    if constexpr (D == 2) {
      out.s = std::make_unique<Solver>(pb.grid, fs, typename Solver::gas_type(cfg.gamma), reconstruction::Weno5(cfg.weno_epsilon),
                                       flux::LowDiffusionECusp{}, solver::MultiBlockOptions{1.0, true}, time::SspRk3{},
                                       parallel::SerialCommunicator{}, physics);
    } else {
      mesh::Extrusion e;
      e.span = 10.0 / 3.0;
      e.nodes = 5;
      e.blocks = 1;
      out.s = std::make_unique<Solver>(mesh::extrude(pb.grid, e), fs, typename Solver::gas_type(cfg.gamma),
                                       reconstruction::Weno5(cfg.weno_epsilon), flux::LowDiffusionECusp{},
                                       solver::MultiBlockOptions{1.0, true}, time::SspRk3{}, parallel::SerialCommunicator{},
                                       physics);
    }
    out.s->set_motion(mesh::pitch_plunge(0.05 * std::numbers::pi / 180, 0, 0, 0, ea));
    time::ImplicitOptions so;
    so.cfl = 50;
    so.cfl_ramp = 100;
    so.cache_lines = true;
    so.lhs_single = V == Lhs::single;  // (a double cache freed later would stay in the resident set)
    for (int it = 0; it < 100; ++it) (void)out.s->implicit_pseudo_step(so);
    // one dual-time step so that the time levels and the kept line systems exist
    time::DualTimeOptions dto;
    dto.dt = 0.04;
    dto.max_inner = 10;
    out.s->start_physical_time();
    (void)out.s->dual_time_step(dto, inner_options(V));
    out.bytes_per_cell = (resident_bytes() - before) / static_cast<double>(out.s->total_cells());
    return out;
  }();
  return st;
}

template <class Solver, Lhs V = Lhs::kept>
void BM_Inner(benchmark::State& state) {
  if (!bench::set_threads(state)) return;
  const auto& st = started<Solver, V>();
  Solver s = *st.s;
  const time::ImplicitOptions io = inner_options(V);
  time::DualTimeOptions dto;
  dto.dt = 0.04;
  s.begin_physical_step(dto);
  Index m = 0;
  for (; m < io.cfl_ramp + 1; ++m) (void)s.inner_iteration(io, m);  // past the ramp
  for (auto _ : state) {
    const auto r = s.inner_iteration(io, m++);
    benchmark::DoNotOptimize(r.l2);
  }
  state.SetItemsProcessed(state.iterations() * s.total_cells());
  state.counters["ns_per_cell"] = bench::per_item(s.total_cells());
  state.counters["cells"] = static_cast<double>(s.total_cells());
  state.counters["bytes_per_cell"] = st.bytes_per_cell;
}

#if defined(HILDE_USE_OPENMP) && defined(_OPENMP)
#define HILDE_BENCH_THREADS ->Arg(1)->Arg(2)
#else
#define HILDE_BENCH_THREADS ->Arg(1)
#endif
BENCHMARK(BM_Inner<Solver2>)->Name("BM_Inner2d") HILDE_BENCH_THREADS->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Inner<Solver3>)->Name("BM_Inner3d") HILDE_BENCH_THREADS->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Inner<Solver2, Lhs::refactor>)->Name("BM_Inner2dRefactor") HILDE_BENCH_THREADS->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Inner<Solver2, Lhs::single>)->Name("BM_Inner2dSingle") HILDE_BENCH_THREADS->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
