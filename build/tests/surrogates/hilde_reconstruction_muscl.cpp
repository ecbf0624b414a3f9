#include <hilde/reconstruction/muscl.hpp>
