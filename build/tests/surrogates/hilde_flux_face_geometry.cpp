#include <hilde/flux/face_geometry.hpp>
