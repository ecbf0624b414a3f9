#include <hilde/flux/roe.hpp>
