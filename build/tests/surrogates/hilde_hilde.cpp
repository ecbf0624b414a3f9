#include <hilde/hilde.hpp>
