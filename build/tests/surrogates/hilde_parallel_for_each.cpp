#include <hilde/parallel/for_each.hpp>
