#include <hilde/core/assert.hpp>
