// Concept of a reconstruction: from 2k cell averages around a face to the two face values.
// Stencil convention: s[0..2k-1] are cells i-k .. i+k-1, the face lies between s[k-1] and s[k].
#pragma once

#include <array>
#include <concepts>
#include <span>

#include "hilde/core/types.hpp"

namespace hilde::reconstruction {

/// A reconstruction R maps `R::stencil_size` cell values (an even number, face in the middle)
/// to the left and right face values.
template <class R>
concept Reconstruction = requires(const R r, std::span<const Real, R::stencil_size> s) {
  { R::stencil_size } -> std::convertible_to<int>;  // cells read per face
  { R::formal_order } -> std::convertible_to<int>;  // order of accuracy on smooth 1D data
  { r.face_values(s) } -> std::same_as<FacePair<Real>>;
} && (R::stencil_size % 2 == 0);

/// Number of ghost layers a reconstruction needs on each side of a block.
template <Reconstruction R>
inline constexpr int ghost_layers = R::stencil_size / 2;

}  // namespace hilde::reconstruction
