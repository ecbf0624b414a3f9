#include <hilde/time/ssp_rk3.hpp>
