// hilde version macros and constants.
#pragma once

#define HILDE_VERSION_MAJOR 0
#define HILDE_VERSION_MINOR 1
#define HILDE_VERSION_PATCH 0

namespace hilde {
inline constexpr int version_major = HILDE_VERSION_MAJOR;
inline constexpr int version_minor = HILDE_VERSION_MINOR;
inline constexpr int version_patch = HILDE_VERSION_PATCH;
}  // namespace hilde
