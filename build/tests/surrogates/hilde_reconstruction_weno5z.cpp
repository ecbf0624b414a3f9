#include <hilde/reconstruction/weno5z.hpp>
