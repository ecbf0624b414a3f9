#include <hilde/flux/rusanov.hpp>
