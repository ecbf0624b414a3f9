#include <hilde/solver/block_field.hpp>
