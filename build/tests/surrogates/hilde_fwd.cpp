#include <hilde/fwd.hpp>
