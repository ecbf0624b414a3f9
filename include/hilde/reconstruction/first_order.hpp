// First-order (piecewise constant) reconstruction: Godunov's scheme.
#pragma once

#include <span>

#include "hilde/core/types.hpp"
#include "hilde/reconstruction/concepts.hpp"

namespace hilde::reconstruction {

/// Piecewise-constant face values: left = s[0], right = s[1].
struct FirstOrder {
  static constexpr int stencil_size = 2;
  static constexpr int formal_order = 1;
  [[nodiscard]] FacePair<Real> face_values(std::span<const Real, 2> s) const { return {s[0], s[1]}; }
};

static_assert(Reconstruction<FirstOrder>);

}  // namespace hilde::reconstruction
