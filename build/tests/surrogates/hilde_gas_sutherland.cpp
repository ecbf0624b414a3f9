#include <hilde/gas/sutherland.hpp>
