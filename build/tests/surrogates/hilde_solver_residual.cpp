#include <hilde/solver/residual.hpp>
