#include <hilde/core/dimension.hpp>
