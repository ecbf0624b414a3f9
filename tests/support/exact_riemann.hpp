// Exact Riemann solver of the 1D Euler equations for the tests. The implementation lives with the
// examples (examples/common/exact_riemann.hpp), which the shock-tube driver uses too; this header
// makes it visible to test executables that do not link hilde_examples_lib (hilde_unit) under the
// hilde::testing names.
#pragma once

#include "../../examples/common/exact_riemann.hpp"

namespace hilde::testing {

using examples::ExactRiemann;
using examples::RiemannAverage;
using examples::RiemannStar;
using examples::RiemannState;
using examples::RiemannVacuumError;

}  // namespace hilde::testing
