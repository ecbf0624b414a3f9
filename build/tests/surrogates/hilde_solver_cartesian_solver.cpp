#include <hilde/solver/cartesian_solver.hpp>
