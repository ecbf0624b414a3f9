// Concept of a gas model: state layout, conversions and speed of sound on plain values.
#pragma once

#include <concepts>

#include "hilde/core/types.hpp"

namespace hilde::gas {

/// A gas model G maps conserved states to primitive ones and back and knows its sound speed.
template <class G>
concept GasModel = requires(const G g, const typename G::Conserved& q, const typename G::Primitive& w) {
  { G::dim } -> std::convertible_to<int>;
  { G::n_vars } -> std::convertible_to<int>;
  { g.to_primitive(q) } -> std::same_as<typename G::Primitive>;
  { g.to_conserved(w) } -> std::same_as<typename G::Conserved>;
  { g.sound_speed(w) } -> std::convertible_to<Real>;
  { g.gamma() } -> std::convertible_to<Real>;
};

}  // namespace hilde::gas
