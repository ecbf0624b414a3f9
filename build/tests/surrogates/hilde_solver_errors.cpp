#include <hilde/solver/errors.hpp>
