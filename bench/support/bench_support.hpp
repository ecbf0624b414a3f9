// Pieces every benchmark of bench/ uses: the per-item time counter, the thread-count argument, and
// a deterministic smooth subsonic line of 2D states (so kernel benchmarks read the same data).
#pragma once

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "hilde/core/types.hpp"
#include "hilde/gas/ideal_gas.hpp"

#if defined(HILDE_USE_OPENMP) && defined(_OPENMP)
#include <omp.h>
#endif

namespace hilde::bench {

/// Time per item as a user counter, shown in seconds ("25.1n" = 25.1 ns per item); from the
/// benchmark's iteration time (CPU time, or real time where a benchmark uses UseRealTime).
inline benchmark::Counter per_item(Index n) {
  return benchmark::Counter(static_cast<double>(n),
                            benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

/// Sets the OpenMP thread count from the benchmark's first argument; without OpenMP only 1 is
/// allowed (the benchmark is marked skipped and false is returned).
inline bool set_threads(benchmark::State& state) {
#if defined(HILDE_USE_OPENMP) && defined(_OPENMP)
  omp_set_num_threads(static_cast<int>(state.range(0)));
  return true;
#else
  if (state.range(0) != 1) {
    state.SkipWithError("built without OpenMP: only 1 thread");
    return false;
  }
  return true;
#endif
}

/// n_cells interleaved conserved states (rho, rho u, rho v, rho E) along a line: a smooth subsonic
/// profile with deterministic noise.
inline std::vector<Real> line_states(Index n_cells, const gas::IdealGas<2>& gas = gas::IdealGas<2>{}) {
  using G = gas::IdealGas<2>;
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<Real> noise(-0.05, 0.05);
  std::vector<Real> s;
  for (Index i = 0; i < n_cells; ++i) {
    const Real x = 2 * M_PI * static_cast<Real>(i) / 64.0;
    G::Primitive w;
    w.rho = 1 + 0.3 * std::sin(x) + noise(rng);
    w.u << 0.4 * std::cos(x) + noise(rng), 0.2 + noise(rng);
    w.p = 1 + 0.2 * std::sin(x + 1) + noise(rng);
    const G::Conserved q = gas.to_conserved(w);
    for (int v = 0; v < G::n_vars; ++v) s.push_back(q[v]);
  }
  return s;
}

}  // namespace hilde::bench
