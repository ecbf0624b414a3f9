#include <hilde/gas/reference_state.hpp>
