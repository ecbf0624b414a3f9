#include <hilde/gas/state_layout.hpp>
