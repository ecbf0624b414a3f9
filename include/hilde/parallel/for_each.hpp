// Loop back-ends: serial, or OpenMP threads when HILDE_USE_OPENMP is defined (target hilde::openmp).
// Kernels never loop; the residual and update loops call these.
#pragma once

#include "hilde/core/types.hpp"

namespace hilde::parallel {

/// Calls f(k) for k in [0, n); iterations must be independent.
template <class F>
void for_each_index(Index n, F&& f) {
#if defined(HILDE_USE_OPENMP) && defined(_OPENMP)
#pragma omp parallel for schedule(static)
  for (Index k = 0; k < n; ++k) f(k);
#else
  for (Index k = 0; k < n; ++k) f(k);
#endif
}

}  // namespace hilde::parallel
