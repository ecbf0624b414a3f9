#include <hilde/flux/entropy_fix.hpp>
