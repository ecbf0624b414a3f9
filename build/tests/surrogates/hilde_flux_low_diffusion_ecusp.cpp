#include <hilde/flux/low_diffusion_ecusp.hpp>
