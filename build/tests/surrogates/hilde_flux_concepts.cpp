#include <hilde/flux/concepts.hpp>
