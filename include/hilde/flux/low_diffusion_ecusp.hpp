// Low-diffusion E-CUSP flux (LDE) of Zha et al., section 4.1 of the source paper (eq. 27-35);
// Zha, Shen & Wang, Computers & Fluids 48 (2011) 214-220, doi:10.1016/j.compfluid.2011.03.012.
// Convective part C_1/2 [rho_L C+ f_L + rho_R C- f_R] with f = (1, u, E, phi); pressure part with
// the split P+-(M) and the energy term p (Ubar +- Cbar)/2 that carries the grid speed.
// Corrections and choices (docs/numerics.md): eq. 35 uses each side's own M and is only the
// subsonic branch (|M| >= 1: fully upwind); see `upwind_supersonic_energy` for the energy term.
//
// Performance (docs/performance.md): the formula is written once, in lde_kernel, for a value type
// T: Real (one face: operator(), whose two sides' primitive variables share one SIMD register),
// Real2 (two faces in the two lanes of a SIMD register) or Twice<Real2> (four faces; what
// detail::lde_faces, and so the residual loop, uses for faces of a common geometry). One face is
// latency bound (a chain of about 8 divisions and square roots); several faces per instruction
// share the divisions and overlap the chains. Every lane does exactly the operations of the
// scalar formula in the same order, so all give bitwise the same fluxes (no FMA contraction
// assumed: with -march=native GCC may fuse a*b+c differently in the SIMD and scalar code).

#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#if defined(__GNUC__) && defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "hilde/core/types.hpp"
#include "hilde/flux/concepts.hpp"
#include "hilde/flux/face_geometry.hpp"
#include "hilde/gas/ideal_gas.hpp"

namespace hilde::flux {

namespace detail {
inline Real sign0(Real x) { return static_cast<Real>((x > 0) - (x < 0)); }

/// Split pressure weight P+(M) (upper = true) or P-(M): subsonic polynomial of eq. 35,
/// fully upwind for |M| >= 1.
inline Real pressure_split(Real m, bool upper) {
  if (upper) {
    if (m >= 1) return 1;
    if (m <= -1) return 0;
    return 0.25 * (m + 1) * (m + 1) * (2 - m);
  }
  if (m <= -1) return 1;
  if (m >= 1) return 0;
  return 0.25 * (m - 1) * (m - 1) * (2 + m);
}

// --- value types of the kernel --------------------------------------------------------------------
// lde_kernel<T> runs on T = Real (one face), Real2 (two faces, one per lane of a SIMD register)
// or Twice<T> (twice as many: two independent halves). A lane always performs exactly the
// operations of the Real version, so every T gives bitwise the same fluxes.

inline Real select(bool c, Real a, Real b) { return c ? a : b; }
inline Real abs_of(Real x) { return std::abs(x); }
inline Real sqrt_of(Real x) { return std::sqrt(x); }
inline Real split_plus(Real m) { return pressure_split(m, true); }
inline Real split_minus(Real m) { return pressure_split(m, false); }
inline Real get_lane(Real x, int) { return x; }
inline void set_lane(Real& x, int, Real v) { x = v; }

#if defined(__GNUC__)  // GCC and Clang vector extensions: SSE2 on x86-64, NEON on AArch64
#define HILDE_LDE_SIMD 1
/// Two Reals in one SIMD register. The arithmetic operators work lane by lane with IEEE rounding;
/// comparisons give a Mask2 (all bits set where true). Branches become bit-mask selects, so a
/// lane has no control flow.
using Real2 = Real __attribute__((vector_size(2 * sizeof(Real))));
using Mask2 = std::int64_t __attribute__((vector_size(2 * sizeof(Real))));
inline Real2 select(Mask2 c, Real2 a, Real2 b) { return (Real2)((c & (Mask2)a) | (~c & (Mask2)b)); }
inline Real2 select(Mask2 c, Real a, Real2 b) { return select(c, Real2{a, a}, b); }
inline Real2 select(Mask2 c, Real a, Real b) { return select(c, Real2{a, a}, Real2{b, b}); }
inline Real2 abs_of(Real2 x) { return (Real2)((Mask2)x & std::numeric_limits<std::int64_t>::max()); }
inline Real2 sqrt_of(Real2 x) {
#if defined(__SSE2__)
  return (Real2)_mm_sqrt_pd((__m128d)x);  // correctly rounded, as std::sqrt
#else
  return Real2{std::sqrt(x[0]), std::sqrt(x[1])};
#endif
}
inline Real2 sign0(Real2 x) { return select(x > 0.0, 1.0, select(x < 0.0, -1.0, 0.0)); }
inline Real2 split_plus(Real2 m) {  // pressure_split(m, true) lane by lane
  return select(m >= 1.0, 1.0, select(m <= -1.0, 0.0, 0.25 * (m + 1.0) * (m + 1.0) * (2.0 - m)));
}
inline Real2 split_minus(Real2 m) {  // pressure_split(m, false) lane by lane
  return select(m <= -1.0, 1.0, select(m >= 1.0, 0.0, 0.25 * (m - 1.0) * (m - 1.0) * (2.0 + m)));
}
inline Real get_lane(Real2 x, int i) { return x[i]; }
inline void set_lane(Real2& x, int i, Real v) { x[i] = v; }
#endif

/// Two independent values of T side by side. The compiler interleaves the instructions of the two
/// halves, i.e. of two dependency chains, which hides the latency of the divisions and square roots
/// that a single evaluation waits for.
template <class T>
struct Twice {
  T lo, hi;
};
template <class T>
Twice<T> operator+(const Twice<T>& a, const Twice<T>& b) { return {a.lo + b.lo, a.hi + b.hi}; }
template <class T>
Twice<T> operator-(const Twice<T>& a, const Twice<T>& b) { return {a.lo - b.lo, a.hi - b.hi}; }
template <class T>
Twice<T> operator*(const Twice<T>& a, const Twice<T>& b) { return {a.lo * b.lo, a.hi * b.hi}; }
template <class T>
Twice<T> operator/(const Twice<T>& a, const Twice<T>& b) { return {a.lo / b.lo, a.hi / b.hi}; }
template <class T>
Twice<T> operator+(Real a, const Twice<T>& b) { return {a + b.lo, a + b.hi}; }
template <class T>
Twice<T> operator-(Real a, const Twice<T>& b) { return {a - b.lo, a - b.hi}; }
template <class T>
Twice<T> operator*(Real a, const Twice<T>& b) { return {a * b.lo, a * b.hi}; }
template <class T>
Twice<T> operator/(Real a, const Twice<T>& b) { return {a / b.lo, a / b.hi}; }
template <class T>
Twice<T> operator+(const Twice<T>& a, Real b) { return {a.lo + b, a.hi + b}; }
template <class T>
Twice<T> operator-(const Twice<T>& a, Real b) { return {a.lo - b, a.hi - b}; }
template <class T>
Twice<T> operator*(const Twice<T>& a, Real b) { return {a.lo * b, a.hi * b}; }
template <class T>
Twice<T> operator/(const Twice<T>& a, Real b) { return {a.lo / b, a.hi / b}; }
template <class T>
auto operator<(const Twice<T>& a, Real b) { return Twice<decltype(a.lo < b)>{a.lo < b, a.hi < b}; }
template <class T>
auto operator<=(const Twice<T>& a, Real b) { return Twice<decltype(a.lo <= b)>{a.lo <= b, a.hi <= b}; }
template <class T>
auto operator>(const Twice<T>& a, Real b) { return Twice<decltype(a.lo > b)>{a.lo > b, a.hi > b}; }
template <class T>
auto operator>=(const Twice<T>& a, Real b) { return Twice<decltype(a.lo >= b)>{a.lo >= b, a.hi >= b}; }
template <class M, class T>
Twice<T> select(const Twice<M>& c, const Twice<T>& a, const Twice<T>& b) {
  return {select(c.lo, a.lo, b.lo), select(c.hi, a.hi, b.hi)};
}
template <class M, class T>
Twice<T> select(const Twice<M>& c, Real a, const Twice<T>& b) { return {select(c.lo, a, b.lo), select(c.hi, a, b.hi)}; }
template <class M>
auto select(const Twice<M>& c, Real a, Real b) {
  using T = decltype(select(c.lo, a, b));
  return Twice<T>{select(c.lo, a, b), select(c.hi, a, b)};
}
template <class T>
Twice<T> abs_of(const Twice<T>& x) { return {abs_of(x.lo), abs_of(x.hi)}; }
template <class T>
Twice<T> sqrt_of(const Twice<T>& x) { return {sqrt_of(x.lo), sqrt_of(x.hi)}; }
template <class T>
Twice<T> sign0(const Twice<T>& x) { return {sign0(x.lo), sign0(x.hi)}; }
template <class T>
Twice<T> split_plus(const Twice<T>& x) { return {split_plus(x.lo), split_plus(x.hi)}; }
template <class T>
Twice<T> split_minus(const Twice<T>& x) { return {split_minus(x.lo), split_minus(x.hi)}; }

/// Number of faces in a value of type T.
template <class T>
constexpr int lanes_of(const T*) { return static_cast<int>(sizeof(T) / sizeof(Real)); }
template <class T>
Real get_lane(const Twice<T>& x, int i) {
  constexpr int h = lanes_of<T>(nullptr);
  return i < h ? get_lane(x.lo, i) : get_lane(x.hi, i - h);
}
template <class T>
void set_lane(Twice<T>& x, int i, Real v) {
  constexpr int h = lanes_of<T>(nullptr);
  if (i < h)
    set_lane(x.lo, i, v);
  else
    set_lane(x.hi, i - h, v);
}

/// Primitive variables of one side as the flux needs them: IdealGas::to_primitive and
/// sound_speed written out with the same operations in the same order, for any lane type T.
template <class T, int D, int S>
struct LdeSide {
  T rho, inv, p, c, e;  // c: sound speed times face area (C, eq. 31); e: specific total energy
  std::array<T, D> u;
  std::array<T, S> phi;
};
template <class T, int D, int S>
LdeSide<T, D, S> lde_side(const std::array<T, D + 2 + S>& q, Real gamma, Real area) {
  using L = gas::StateLayout<D, S>;
  LdeSide<T, D, S> w;
  w.rho = q[L::rho];
  w.inv = 1.0 / w.rho;
  T uu = T{};  // |u|^2, summed in the order of Eigen's squaredNorm
  for (int d = 0; d < D; ++d) {
    w.u[d] = q[L::mom(d)] * w.inv;
    uu = d == 0 ? w.u[d] * w.u[d] : uu + w.u[d] * w.u[d];
  }
  w.p = (gamma - 1.0) * (q[L::energy] - 0.5 * w.rho * uu);
  for (int k = 0; k < S; ++k) w.phi[k] = q[L::scalar(k)] * w.inv;
  w.c = sqrt_of(gamma * w.p / w.rho) * area;
  w.e = q[L::energy] / w.rho;
  return w;
}

/// LDE flux (eq. 27-35) of the conserved states ql, qr (component v in ql[v]) through `face`;
/// T = Real for one face, Real2 / Twice<Real2> for two / four faces with the same geometry.
template <class T, int D, int S>
std::array<T, D + 2 + S> lde_kernel(bool upwind_supersonic_energy, const std::array<T, D + 2 + S>& ql,
                                    const std::array<T, D + 2 + S>& qr, const FaceGeometry<D>& face, Real gamma) {
  using L = gas::StateLayout<D, S>;
  const Real area = face.area();
  LdeSide<T, D, S> wl, wr;
#if defined(HILDE_LDE_SIMD)
  if constexpr (std::is_same_v<T, Real>) {
    // One face: the left and right primitive variables in the two lanes of a Real2 (half the
    // divisions and square roots of two scalar evaluations, same operations per side).
    std::array<Real2, D + 2 + S> q2;
    for (int v = 0; v < D + 2 + S; ++v) q2[v] = Real2{ql[v], qr[v]};
    const auto w2 = lde_side<Real2, D, S>(q2, gamma, area);
    auto lane = [&](LdeSide<Real, D, S>& w, int j) {
      w.rho = w2.rho[j];
      w.inv = w2.inv[j];
      w.p = w2.p[j];
      w.c = w2.c[j];
      w.e = w2.e[j];
      for (int d = 0; d < D; ++d) w.u[d] = w2.u[d][j];
      for (int k = 0; k < S; ++k) w.phi[k] = w2.phi[k][j];
    };
    lane(wl, 0);
    lane(wr, 1);
  } else
#endif
  {
    wl = lde_side<T, D, S>(ql, gamma, area);
    wr = lde_side<T, D, S>(qr, gamma, area);
  }
  const T cl = wl.c, cr = wr.c;
  const T ch = 0.5 * (cl + cr);  // C_1/2
  T ubar_l = face.normal[0] * wl.u[0], ubar_r = face.normal[0] * wr.u[0];  // eq. 29
  for (int d = 1; d < D; ++d) {
    ubar_l = ubar_l + face.normal[d] * wl.u[d];
    ubar_r = ubar_r + face.normal[d] * wr.u[d];
  }
  const T ul = face.lt + ubar_l, ur = face.lt + ubar_r;  // eq. 28
  const T ml = ul / ch, mr = ur / ch;

  const T alpha_l = 0.5 * (1.0 + sign0(ml));
  const T alpha_r = 0.5 * (1.0 - sign0(mr));
  const T beta_l = select(abs_of(ml) < 1.0, -1.0, 0.0);  // -max(0, 1 - int|M|)
  const T beta_r = select(abs_of(mr) < 1.0, -1.0, 0.0);
  const T ml_p = 0.25 * (ml + 1.0) * (ml + 1.0), ml_m = -0.25 * (ml - 1.0) * (ml - 1.0);
  const T mr_p = 0.25 * (mr + 1.0) * (mr + 1.0), mr_m = -0.25 * (mr - 1.0) * (mr - 1.0);
  const T sgn_avg = sign0(0.5 * (ml + mr));
  const T delta_p = 0.5 * (1.0 + sgn_avg), delta_m = 0.5 * (1.0 - sgn_avg);
  const T m_half = beta_l * delta_p * ml_m - beta_r * delta_m * mr_p;
  // Phi = (rho C^2)_R / (rho C^2)_L = p_R / p_L for an ideal gas: keeps contacts exact.
  const T phi = (wr.rho * cr * cr) / (wl.rho * cl * cl);
  const T m_half_p = m_half * (cr + cl * phi) / (cr + cl);
  const T m_half_m = m_half * (cl + cr / phi) / (cr + cl);
  const T c_plus = alpha_l * (1.0 + beta_l) * ml - beta_l * ml_p - m_half_p;
  const T c_minus = alpha_r * (1.0 + beta_r) * mr - beta_r * mr_m + m_half_m;

  const T mass_l = ch * wl.rho * c_plus;  // C_1/2 rho_L C+
  const T mass_r = ch * wr.rho * c_minus;

  std::array<T, D + 2 + S> f;
  f[L::rho] = mass_l + mass_r;
  const T pl = split_plus(ml) * wl.p;
  const T pr = split_minus(mr) * wr.p;
  for (int d = 0; d < D; ++d) f[L::mom(d)] = mass_l * wl.u[d] + mass_r * wr.u[d] + (pl + pr) * face.normal[d];

  const T cbar = ch - face.lt;  // eq. 34
  T e_l = 0.5 * wl.p * (ubar_l + cbar);
  T e_r = 0.5 * wr.p * (ubar_r - cbar);
  if (upwind_supersonic_energy) {
    e_l = select(ml >= 1.0, wl.p * ubar_l, select(ml <= -1.0, 0.0, e_l));
    e_r = select(mr <= -1.0, wr.p * ubar_r, select(mr >= 1.0, 0.0, e_r));
  }
  f[L::energy] = mass_l * wl.e + mass_r * wr.e + e_l + e_r;
  for (int k = 0; k < S; ++k) f[L::scalar(k)] = mass_l * wl.phi[k] + mass_r * wr.phi[k];
  return f;
}
}  // namespace detail

/// Zha's low-diffusion E-CUSP flux with grid speed (l_t, Ubar, Cbar) and extra scalars carried
/// by the convective part.
struct LowDiffusionECusp {
  /// true (default): at |M| >= 1 a side's energy pressure term is fully upwind, p Ubar or 0, the
  /// supersonic branch that eq. 33 omits just as eq. 35 omits it for P+-; it joins the subsonic
  /// branch continuously at M = 1 (and at M = -1 when l_t = 0).
  /// false: eq. 33 as printed for every Mach number; then the energy flux of a supersonic face
  /// still depends on the downwind state (by p_R (Ubar_R - Cbar)/2), i.e. it is not upwind.
  bool upwind_supersonic_energy = true;

  template <int D, int S>
  [[nodiscard]] typename gas::IdealGas<D, S>::Conserved operator()(const typename gas::IdealGas<D, S>::Conserved& ql,
                                                                   const typename gas::IdealGas<D, S>::Conserved& qr,
                                                                   const FaceGeometry<D>& face,
                                                                   const gas::IdealGas<D, S>& gas) const {
    constexpr int nv = D + 2 + S;
    std::array<Real, nv> a, b;
    for (int v = 0; v < nv; ++v) {
      a[v] = ql[v];
      b[v] = qr[v];
    }
    const auto f = detail::lde_kernel<Real, D, S>(upwind_supersonic_energy, a, b, face, gas.gamma());
    typename gas::IdealGas<D, S>::Conserved out;
    for (int v = 0; v < nv; ++v) out[v] = f[v];
    return out;
  }
};

namespace detail {
/// LDE fluxes of the faces j0 .. j0 + lanes(T) - 1 with one kernel call on T.
template <class T, int D, int S>
void lde_group(const LowDiffusionECusp& lde, const typename gas::IdealGas<D, S>::Conserved* ql,
               const typename gas::IdealGas<D, S>::Conserved* qr, const FaceGeometry<D>& face,
               const gas::IdealGas<D, S>& gas, typename gas::IdealGas<D, S>::Conserved* f) {
  constexpr int nv = D + 2 + S, n = lanes_of<T>(nullptr);
  std::array<T, nv> a, b;
  for (int v = 0; v < nv; ++v)
    for (int j = 0; j < n; ++j) {
      set_lane(a[v], j, ql[j][v]);
      set_lane(b[v], j, qr[j][v]);
    }
  const auto r = lde_kernel<T, D, S>(lde.upwind_supersonic_energy, a, b, face, gas.gamma());
  for (int v = 0; v < nv; ++v)
    for (int j = 0; j < n; ++j) f[j][v] = get_lane(r[v], j);
}

/// LDE fluxes of N faces that share one geometry (faces along a line of a uniform grid):
/// f[j] = lde(ql[j], qr[j], face, gas) for j < N, bitwise; four faces per kernel call (two
/// SIMD registers of two) where the compiler has vector extensions, else two.
template <int D, int S, int N>
void lde_faces(const LowDiffusionECusp& lde, const typename gas::IdealGas<D, S>::Conserved* ql,
               const typename gas::IdealGas<D, S>::Conserved* qr, const FaceGeometry<D>& face,
               const gas::IdealGas<D, S>& gas, typename gas::IdealGas<D, S>::Conserved* f) {
#if defined(HILDE_LDE_SIMD)
  using Wide = Twice<Real2>;
#else
  using Wide = Twice<Real>;
#endif
  constexpr int w = lanes_of<Wide>(nullptr);
  int j = 0;
  for (; j + w <= N; j += w) lde_group<Wide, D, S>(lde, ql + j, qr + j, face, gas, f + j);
  for (; j < N; ++j) f[j] = lde(ql[j], qr[j], face, gas);
}
}  // namespace detail

static_assert(InviscidFlux<LowDiffusionECusp, gas::IdealGas<1>>);
static_assert(InviscidFlux<LowDiffusionECusp, gas::IdealGas<2, 1>>);
static_assert(InviscidFlux<LowDiffusionECusp, gas::IdealGas<3, 1>>);

}  // namespace hilde::flux
