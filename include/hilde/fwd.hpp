// Forward declarations and the public solver aliases that examples and tests spell.
#pragma once

namespace hilde {
namespace gas {
template <int D, int S = 0>
class IdealGas;
}
namespace reconstruction {
struct FirstOrder;
template <class Limiter>
struct Muscl;
struct Minmod;
struct VanLeer;
struct MonotonizedCentral;
class Weno5;
class Weno5Z;
}  // namespace reconstruction
namespace flux {
struct LowDiffusionECusp;
struct HartenEntropyFix;
template <class Fix>
struct RoeFlux;
using Roe = RoeFlux<HartenEntropyFix>;
struct Rusanov;
}  // namespace flux
namespace time {
struct SspRk3;
}
}  // namespace hilde
