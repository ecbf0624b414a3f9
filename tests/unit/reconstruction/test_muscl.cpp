// MUSCL with the minmod, van Leer and monotonized-central limiters, and first order, on plain
// values: limiter algebra, face values between the two cells of the face (no new extrema), TVD
// of the resulting upwind scheme, 2nd order on smooth monotone data, and the clipping at extrema.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <span>
#include <tuple>
#include <vector>

#include "hilde/reconstruction/first_order.hpp"
#include "hilde/reconstruction/muscl.hpp"

using namespace hilde;
using namespace hilde::reconstruction;
using AllMuscl = std::tuple<Muscl<Minmod>, Muscl<VanLeer>, Muscl<MonotonizedCentral>>;

namespace {
constexpr Real pi = 3.14159265358979323846;

template <class R>
FacePair<Real> faces_at(const R& r, const std::vector<Real>& q, std::size_t f) {
  // face between q[f-1] and q[f]
  std::array<Real, 4> s{q[f - 2], q[f - 1], q[f], q[f + 1]};
  return r.face_values(std::span<const Real, 4>(s));
}

/// Max over faces of |left face value - exp(x_face)| for exact cell averages of exp on [0, 1].
template <class R>
Real exp_face_error(const R& r, int n) {
  const Real h = 1.0 / n;
  std::vector<Real> q;
  for (int i = -2; i < n + 2; ++i) q.push_back((std::exp((i + 1) * h) - std::exp(i * h)) / h);
  Real e = 0;
  for (int f = 0; f <= n; ++f) {
    const auto fp = faces_at(r, q, static_cast<std::size_t>(f + 2));
    e = std::max({e, std::abs(fp.left - std::exp(f * h)), std::abs(fp.right - std::exp(f * h))});
  }
  return e;
}

Real total_variation(const std::vector<Real>& u) {
  Real tv = 0;
  for (std::size_t i = 0; i < u.size(); ++i) tv += std::abs(u[(i + 1) % u.size()] - u[i]);
  return tv;
}
}  // namespace

TEMPLATE_LIST_TEST_CASE("MUSCL limiters: symmetric, odd, zero at extrema, exact on linear data",
                        "[reconstruction][muscl]", AllMuscl) {
  const auto phi = TestType{}.limiter;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<Real> u(-2, 2);
  for (int k = 0; k < 1000; ++k) {
    const Real a = u(rng), b = u(rng);
    CHECK(phi(a, b) == Approx(phi(b, a)).margin(1e-15));
    CHECK(phi(-a, -b) == -phi(a, b));
    if (a * b <= 0) CHECK(phi(a, b) == 0.0);
    // TVD region of Sweby: the limited slope lies between 0 and 2 min(|a|, |b|), sign of a and b
    CHECK(std::abs(phi(a, b)) <= 2 * std::min(std::abs(a), std::abs(b)) * (1 + 1e-15));
    CHECK(phi(a, a) == Approx(a).epsilon(1e-15));
  }
  const TestType r{};
  const std::array<Real, 4> lin{1.0, 1.5, 2.0, 2.5};
  const auto fp = r.face_values(std::span<const Real, 4>(lin));
  CHECK(fp.left == Approx(1.75).epsilon(1e-15));
  CHECK(fp.right == Approx(1.75).epsilon(1e-15));
}

TEMPLATE_LIST_TEST_CASE("MUSCL face values stay between the two cells of the face (no new extrema)",
                        "[reconstruction][muscl]", AllMuscl) {
  const TestType r{};
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<Real> u(-1, 1);
  std::vector<Real> q(2000);
  for (auto& v : q) v = u(rng);
  for (std::size_t k = 0; k < 300; ++k) q[1000 + k] = k < 150 ? 0.0 : 1.0;  // a clean step too
  for (std::size_t f = 2; f + 2 <= q.size(); ++f) {
    const auto fp = faces_at(r, q, f);
    const Real lo = std::min(q[f - 1], q[f]), hi = std::max(q[f - 1], q[f]);
    const Real tol = 1e-15 * (1 + std::abs(hi));
    CHECK(fp.left >= lo - tol);
    CHECK(fp.left <= hi + tol);
    CHECK(fp.right >= lo - tol);
    CHECK(fp.right <= hi + tol);
  }
}

TEMPLATE_LIST_TEST_CASE("MUSCL upwind scheme is TVD for linear advection at CFL 1/2", "[reconstruction][muscl]",
                        AllMuscl) {
  // u_t + u_x = 0 with forward Euler and the upwind flux F_{i+1/2} = left face value. Since each
  // slope is at most twice either one-sided difference, the update is
  // u_i - nu C_i (u_i - u_{i-1}) with 0 <= C_i <= 2, TVD for nu <= 1/2 (Harten 1983).
  const TestType r{};
  const int n = 200;
  std::vector<Real> q(n);
  for (int i = 0; i < n; ++i) {
    const Real x = (i + 0.5) / n;
    q[static_cast<std::size_t>(i)] = (x > 0.1 && x < 0.35 ? 1.0 : 0.0) + std::exp(-200 * (x - 0.7) * (x - 0.7));
  }
  const Real qmin = *std::min_element(q.begin(), q.end()), qmax = *std::max_element(q.begin(), q.end());
  const Real nu = 0.5;
  Real tv = total_variation(q);
  for (int step = 0; step < 400; ++step) {
    std::vector<Real> left(n);  // left value at the face i+1/2
    for (int i = 0; i < n; ++i) {
      const auto at = [&](int k) { return q[static_cast<std::size_t>((k + n) % n)]; };
      const std::array<Real, 4> s{at(i - 1), at(i), at(i + 1), at(i + 2)};
      left[static_cast<std::size_t>(i)] = r.face_values(std::span<const Real, 4>(s)).left;
    }
    for (int i = 0; i < n; ++i)
      q[static_cast<std::size_t>(i)] -=
          nu * (left[static_cast<std::size_t>(i)] - left[static_cast<std::size_t>((i - 1 + n) % n)]);
    const Real tv_new = total_variation(q);
    REQUIRE(tv_new <= tv + 1e-13);
    tv = tv_new;
  }
  CHECK(*std::min_element(q.begin(), q.end()) >= qmin - 1e-14);
  CHECK(*std::max_element(q.begin(), q.end()) <= qmax + 1e-14);
}

TEMPLATE_LIST_TEST_CASE("MUSCL face values are 2nd order on smooth monotone data", "[reconstruction][muscl]",
                        AllMuscl) {
  const TestType r{};
  const Real e40 = exp_face_error(r, 40), e80 = exp_face_error(r, 80), e160 = exp_face_error(r, 160);
  INFO("max face error of exp: " << e40 << " " << e80 << " " << e160);
  CHECK(std::log2(e40 / e80) > 1.9);
  CHECK(std::log2(e80 / e160) > 1.9);
  CHECK(std::log2(e80 / e160) < 2.1);
}

TEMPLATE_LIST_TEST_CASE("MUSCL face values stay 2nd order across smooth extrema (one reconstruction)",
                        "[reconstruction][muscl]", AllMuscl) {
  // Every TVD limiter sets the slope to zero at a smooth extremum, but it clips only where
  // |f'| = O(h), so the face value there is still O(h^2) from the point value (measured order 2.00
  // in max norm on a sine). The familiar loss of accuracy of TVD schemes at extrema comes from
  // repeating this clipping every step, not from a single reconstruction.
  const TestType r{};
  auto err = [&](int n) {
    const Real h = 1.0 / n;
    std::vector<Real> q;
    for (int i = -2; i < n + 2; ++i)
      q.push_back((std::cos(2 * pi * i * h) - std::cos(2 * pi * (i + 1) * h)) / (2 * pi * h));
    Real e = 0;
    for (int f = 0; f <= n; ++f) {
      const auto fp = faces_at(r, q, static_cast<std::size_t>(f + 2));
      e = std::max({e, std::abs(fp.left - std::sin(2 * pi * f * h)), std::abs(fp.right - std::sin(2 * pi * f * h))});
    }
    return e;
  };
  const Real o = std::log2(err(100) / err(200));
  INFO("max-norm order on sin(2 pi x), 100 -> 200 cells: " << o);
  CHECK(o > 1.9);
}

TEST_CASE("first order: face values are the cell values, error O(h)", "[reconstruction][first_order]") {
  const FirstOrder r;
  const std::array<Real, 2> s{1.25, -3.5};
  const auto fp = r.face_values(std::span<const Real, 2>(s));
  CHECK(fp.left == 1.25);
  CHECK(fp.right == -3.5);
  auto err = [](int n) {
    const Real h = 1.0 / n;
    Real e = 0;
    for (int i = 0; i < n; ++i) {
      const Real avg = (std::exp((i + 1) * h) - std::exp(i * h)) / h;
      e = std::max(e, std::abs(avg - std::exp((i + 1) * h)));
    }
    return e;
  };
  CHECK(std::log2(err(80) / err(160)) == Approx(1.0).margin(0.02));
}
