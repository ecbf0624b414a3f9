// Rigid structure: the airfoil is held at a fixed pose (plunge h, pitch alpha) and never moves,
// whatever the loads (steady computations, or an unsteady flow about a fixed airfoil).
#pragma once

#include <cmath>
#include <string>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"
#include "hilde/structure/concepts.hpp"

namespace hilde::structure {

/// Fixed pose: pose() is always (h, alpha) with zero rates; every step is a no-op and
/// pseudo_iteration returns 0.
class Rigid {
 public:
  static constexpr bool dynamic = false;

  Rigid() = default;
  /// \param h     plunge / chord, positive up
  /// \param alpha pitch angle (radians), nose-up positive
  Rigid(Real h, Real alpha) : m_pose{.h = h, .alpha = alpha} {
    require(std::isfinite(h), "Rigid: h must be finite, got " + std::to_string(h));
    require(std::isfinite(alpha), "Rigid: alpha must be finite, got " + std::to_string(alpha));
  }

  void start(Real /*t0*/) {}
  void begin_step(Real /*dt*/, bool /*bdf2*/) {}
  /// No dynamics: nothing to update, residual 0.
  Real pseudo_iteration(const Loads& /*loads*/) { return 0; }
  void end_step() {}
  [[nodiscard]] Pose pose() const { return m_pose; }

 private:
  Pose m_pose{};
};

}  // namespace hilde::structure
