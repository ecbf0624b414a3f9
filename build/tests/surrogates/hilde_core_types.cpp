#include <hilde/core/types.hpp>
