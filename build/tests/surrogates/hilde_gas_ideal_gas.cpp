#include <hilde/gas/ideal_gas.hpp>
