#include <hilde/mesh/cartesian_grid.hpp>
