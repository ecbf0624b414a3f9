#include <hilde/flux/physical_flux.hpp>
