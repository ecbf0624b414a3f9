// Basic scalar and index types shared by every hilde module.
#pragma once

#include <cstddef>

namespace hilde {

/// Floating-point type of all fields and kernels.
using Real = double;
/// Signed index type for cells, faces and strides.
using Index = std::ptrdiff_t;

/// The two reconstructed values at one face: `left` from the cell on the low-index side,
/// `right` from the cell on the high-index side.
template <class T>
struct FacePair {
  T left;
  T right;
};

}  // namespace hilde
