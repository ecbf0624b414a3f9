#include <hilde/time/concepts.hpp>
