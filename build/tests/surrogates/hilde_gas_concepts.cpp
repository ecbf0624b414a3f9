#include <hilde/gas/concepts.hpp>
