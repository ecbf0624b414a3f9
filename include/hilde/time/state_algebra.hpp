// Element-wise loops over time-integration states (odeint's "algebra"): a state is either flat
// (raw() and size(): one BlockField, a vector of Reals) or a sequence of flat parts (a std::vector
// of BlockFields, one per block). The schemes call for_each_part and never see the layout.
#pragma once

#include <concepts>
#include <cstddef>

#include "hilde/core/types.hpp"

namespace hilde::time {

/// A state with one contiguous array of Reals.
template <class S>
concept FlatState = requires(S& s, const S& cs) {
  { s.raw() } -> std::convertible_to<Real*>;
  { cs.raw() } -> std::convertible_to<const Real*>;
  { cs.size() } -> std::convertible_to<std::size_t>;
};

/// A sequence of flat parts (e.g. std::vector<BlockField<D>>).
template <class S>
concept PartitionedState = !FlatState<S> && requires(S& s, const S& cs) {
  { cs.size() } -> std::convertible_to<std::size_t>;
  requires FlatState<std::remove_cvref_t<decltype(s[0])>>;
};

namespace detail {
template <class S>
decltype(auto) part(S& s, std::size_t k) {
  if constexpr (FlatState<std::remove_const_t<S>>) {
    (void)k;
    return (s);
  } else {
    return (s[k]);
  }
}
template <class S>
std::size_t n_parts(const S& s) {
  if constexpr (FlatState<S>) {
    (void)s;
    return 1;
  } else {
    return s.size();
  }
}
/// Gives w the layout of u (by copying u) unless it has it already; for scratch states.
template <class S>
void ensure_layout(S& w, const S& u) {
  bool same = n_parts(w) == n_parts(u);
  for (std::size_t k = 0; same && k < n_parts(u); ++k) same = part(w, k).size() == part(u, k).size();
  if (!same) w = u;
}
}  // namespace detail

/// Calls f(n, p0, p1, ...) once per part with the part's size and pointers to the parts of the
/// states (which must have the same layout).
template <class F, class S0, class... S>
void for_each_part(F&& f, S0& s0, S&... s) {
  const std::size_t n = detail::n_parts(s0);
  for (std::size_t k = 0; k < n; ++k) {
    auto& p0 = detail::part(s0, k);
    f(p0.size(), p0.raw(), detail::part(s, k).raw()...);
  }
}

}  // namespace hilde::time
