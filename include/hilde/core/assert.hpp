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

}  // namespace hilde
