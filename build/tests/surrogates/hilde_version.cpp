#include <hilde/version.hpp>
