// Forwarding header: the block field lives in the data room, field/block_field.hpp (since v0.3).
// solver::BlockField and solver::for_each_cell stay valid names for it.
#pragma once

#include "hilde/field/block_field.hpp"

namespace hilde::solver {
using field::BlockField;
using field::for_each_cell;
}  // namespace hilde::solver
