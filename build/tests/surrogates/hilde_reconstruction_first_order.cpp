#include <hilde/reconstruction/first_order.hpp>
