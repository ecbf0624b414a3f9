#include <hilde/reconstruction/weno5.hpp>
