// Loop back-ends: serial, or OpenMP threads when HILDE_USE_OPENMP is defined (target hilde::openmp).
// Kernels never loop; the residual and update loops call these. A for_each_index called inside
// another one's iteration (the line loops of a block inside a threaded block loop) runs serially
// in its thread, whatever OMP_MAX_ACTIVE_LEVELS says, so threads never multiply.
#pragma once

#include "hilde/core/types.hpp"

#if defined(HILDE_USE_OPENMP) && defined(_OPENMP)
#include <omp.h>
#endif

namespace hilde::parallel {

/// Calls f(k) for k in [0, n); iterations must be independent.
template <class F>
void for_each_index(Index n, F&& f) {
#if defined(HILDE_USE_OPENMP) && defined(_OPENMP)
#pragma omp parallel for schedule(static) if (!omp_in_parallel())
  for (Index k = 0; k < n; ++k) f(k);
#else
  for (Index k = 0; k < n; ++k) f(k);
#endif
}

/// Threads a for_each_index would use here: omp_get_max_threads() outside parallel regions with
/// the OpenMP back-end, else 1.
[[nodiscard]] inline int max_threads() {
#if defined(HILDE_USE_OPENMP) && defined(_OPENMP)
  return omp_in_parallel() ? 1 : omp_get_max_threads();
#else
  return 1;
#endif
}

}  // namespace hilde::parallel
