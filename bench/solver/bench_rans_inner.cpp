// The inner iteration of the 2D RANS LCO case (docs/performance.md, "Frozen left-hand side"):
// lco2d's solver (WENO5 + LDE + Central4 + SA, steady_airfoil/lib) on Case E's 193 x 97 NLR 7301
// O-grid in 16 blocks at M = 0.768, Re = 1.727e6, a rigid airfoil at 0.05 deg. The flow is first
// iterated 300 steady implicit iterations (CFL ramp to 50), then dual time steps of dt = 0.04 are
// taken with lco2d's inner settings (CFL 1000 after a 6-iteration ramp from 1, one symmetric
// sweep, kept line systems):
//   BM_RansInnerIteration/threads/lhs_every: one inner iteration at the ramp's end CFL (the
//     steady state of the inner loop), lhs_every as ImplicitOptions::lhs_every;
//   BM_RansPhysicalStep/threads/lhs_every: one whole physical step to 4 orders (the paper's
//     criterion), its inner iterations as the counter "inner".
// Per cell and per step; compare the variants as ratios of one run (docs/performance.md).
#include <benchmark/benchmark.h>

#include <memory>
#include <numbers>

#include "lco2d/lco2d.hpp"
#include "steady_airfoil/lib/run_airfoil_impl.hpp"
#include "support/bench_support.hpp"

namespace {

using namespace hilde;
using Solver = examples::detail::RansSolverLDE;

struct Setup {
  examples::detail::AirfoilProblem pb;
  std::unique_ptr<Solver> s;
};

/// The solver after its steady start (built once, copied into every benchmark).
const Solver& started() {
  static const Setup setup = [] {
    const examples::SteadyAirfoilConfig cfg = examples::default_lco2d_config().airfoil;  // Case E, 193 x 97
    Setup st{examples::detail::make_airfoil_problem(cfg, {}), nullptr};
    const auto physics = examples::detail::airfoil_rans(cfg);
    Solver::Primitive fs;
    fs.rho = st.pb.free_stream.rho;
    fs.u = st.pb.free_stream.u;
    fs.p = st.pb.free_stream.p;
    fs.phi = physics.model.far_field_values();
    st.s = std::make_unique<Solver>(st.pb.grid, fs, Solver::gas_type(cfg.gamma), reconstruction::Weno5(cfg.weno_epsilon),
                                    flux::LowDiffusionECusp{}, solver::MultiBlockOptions{1.0, true},
                                    time::SspRk3{}, parallel::SerialCommunicator{}, physics);
    st.s->set_motion(mesh::pitch_plunge(0.05 * std::numbers::pi / 180, 0, 0, 0, Eigen::Vector2d(st.pb.x_ref, st.pb.y_ref)));
    time::ImplicitOptions so;
    so.cfl = 50;
    so.cfl_ramp = 100;
    so.cache_lines = true;
    for (int it = 0; it < 300; ++it) (void)st.s->implicit_pseudo_step(so);
    return st;
  }();
  return *setup.s;
}

time::ImplicitOptions inner_options(Index lhs_every) {
  time::ImplicitOptions io;
  io.cfl = 1000;
  io.cfl_start = 1;
  io.cfl_ramp = 6;
  io.cache_lines = true;
  io.lhs_every = lhs_every;
  return io;
}

void BM_RansInnerIteration(benchmark::State& state) {
  if (!bench::set_threads(state)) return;
  Solver s = started();
  const time::ImplicitOptions io = inner_options(state.range(1));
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
}

void BM_RansPhysicalStep(benchmark::State& state) {
  if (!bench::set_threads(state)) return;
  Solver s = started();
  const time::ImplicitOptions io = inner_options(state.range(1));
  time::DualTimeOptions dto;
  dto.dt = 0.04;
  dto.max_inner = 200;
  s.start_physical_time();
  (void)s.dual_time_step(dto, io);  // the BDF1 step: then every timed step is BDF2
  Index inner = 0;
  for (auto _ : state) {
    const auto rep = s.dual_time_step(dto, io);
    inner += rep.inner;
    if (!rep.converged) state.SkipWithError("an inner loop hit max_inner");
  }
  state.counters["inner"] = benchmark::Counter(static_cast<double>(inner), benchmark::Counter::kAvgIterations);
}

#if defined(HILDE_USE_OPENMP) && defined(_OPENMP)
#define HILDE_BENCH_ARGS ->ArgsProduct({{1, 2}, {1, 3, 10, 1000}})
#else
#define HILDE_BENCH_ARGS ->ArgsProduct({{1}, {1, 3, 10, 1000}})
#endif
BENCHMARK(BM_RansInnerIteration) HILDE_BENCH_ARGS->ArgNames({"threads", "lhs_every"})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RansPhysicalStep) HILDE_BENCH_ARGS->ArgNames({"threads", "lhs_every"})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(6);

}  // namespace

BENCHMARK_MAIN();
