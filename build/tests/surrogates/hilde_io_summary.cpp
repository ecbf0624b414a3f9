#include <hilde/io/summary.hpp>
