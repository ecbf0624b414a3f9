// Spatial dimension as a type (never a build macro), see docs/conventions.md.
#pragma once

#include <concepts>
#include <type_traits>

namespace hilde {

/// Spatial dimension tag; `Dim<2>::value == 2`.
template <int N>
struct Dim : std::integral_constant<int, N> {
  static_assert(N >= 1 && N <= 3, "hilde supports 1, 2 and 3 space dimensions");
};
using Dim1 = Dim<1>;
using Dim2 = Dim<2>;
using Dim3 = Dim<3>;

/// Any of the dimension tags above.
template <class D>
concept Dimension = std::same_as<D, Dim1> || std::same_as<D, Dim2> || std::same_as<D, Dim3>;

}  // namespace hilde
