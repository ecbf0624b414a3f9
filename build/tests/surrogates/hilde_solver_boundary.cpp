#include <hilde/solver/boundary.hpp>
