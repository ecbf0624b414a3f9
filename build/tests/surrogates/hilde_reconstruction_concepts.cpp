#include <hilde/reconstruction/concepts.hpp>
