// Retry of a physical step that met a non-physical inner iterate (solver::NonPhysicalState,
// typically in an impulsive start): the step is taken again from its start with the pseudo CFL
// divided by a factor, a bounded number of times, and the error is rethrown after the last try.
// A policy of the library, so every driver retries the same way; the caller says how to go back to
// the start of the step (the flow's abandon_physical_step and the structure's own rollback).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"
#include "hilde/solver/errors.hpp"
#include "hilde/time/implicit_options.hpp"

namespace hilde::solver {

/// How often and how a failed step is retried.
struct StepRetryOptions {
  int max_retries = 3;        ///< tries after the first one; then the error goes to the caller
  Real cfl_divisor = 10;      ///< each retry divides the pseudo CFL (and caps cfl_start at it) by this
  Real min_cfl = 1e-3;        ///< the CFL never drops below this
  void validate() const {
    require(max_retries >= 0, "StepRetryOptions: max_retries must be >= 0");
    require(std::isfinite(cfl_divisor) && cfl_divisor > 1, "StepRetryOptions: cfl_divisor must be > 1");
    require(std::isfinite(min_cfl) && min_cfl > 0, "StepRetryOptions: min_cfl must be > 0");
  }
};

/// Calls `step(io)` (a physical step with the implicit options io) until it does not throw
/// NonPhysicalState. After a failure: `rollback()` (back to the start of the step), the CFL lowered
/// (cfl = max(cfl / divisor, min_cfl), cfl_start = min(cfl_start, cfl)), then
/// `on_retry(error, options, retry_number)` (a warning), and the step again. Returns what the
/// successful step returned; rethrows the error of the last allowed try.
template <class Step, class Rollback, class OnRetry>
auto step_with_retry(const time::ImplicitOptions& io, Step&& step, Rollback&& rollback, OnRetry&& on_retry,
                     const StepRetryOptions& ro = {}) {
  time::ImplicitOptions step_io = io;
  for (int attempt = 0;; ++attempt) {
    try {
      return step(step_io);
    } catch (const NonPhysicalState& e) {
      if (attempt == ro.max_retries) throw;
      rollback();
      step_io.cfl = std::max(step_io.cfl / ro.cfl_divisor, ro.min_cfl);
      step_io.cfl_start = std::min(step_io.cfl_start, step_io.cfl);
      on_retry(e, step_io, attempt + 1);
    }
  }
}

}  // namespace hilde::solver
