// Concepts of time schemes. Explicit schemes advance a state with a right-hand-side callback;
// the implicit dual-time schemes of a later module refine TimeScheme with their own operations.
#pragma once

#include <concepts>

#include "hilde/core/types.hpp"

namespace hilde::time {

/// Any time scheme: says whether it is implicit and its formal order.
template <class T>
concept TimeScheme = requires {
  { T::is_implicit } -> std::convertible_to<bool>;
  { T::formal_order } -> std::convertible_to<int>;
};

/// An explicit scheme: `t.step(u, dt, rhs, work)` advances u by dt, where rhs(const S&, S&)
/// overwrites its second argument with du/dt and `work` is scratch storage of the same shape.
template <class T, class State>
concept ExplicitTimeScheme = TimeScheme<T> && !T::is_implicit && requires {
  { T::stages } -> std::convertible_to<int>;
};

}  // namespace hilde::time
