// Parameter checks that throw at construction time (never silent clamping).
#pragma once

#include <stdexcept>
#include <string>

namespace hilde {

/// Throws std::invalid_argument with `what` when `ok` is false. Used by constructors of
/// policies so that an invalid parameter is rejected where it is given.
inline void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

/// The same for a literal message: no std::string is made unless it throws (a check in a loop
/// costs a comparison). A message built by concatenation is built before the call whatever `ok`
/// is: in a loop, test the condition first.
inline void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace hilde
