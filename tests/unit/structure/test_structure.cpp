// Structural policies (docs/structure.md): the 2-DOF pitch/plunge section of eq. 42-45 against
// closed-form solutions (wind-off modes, undamped modal response, damped eigenvalues, static
// balance), the time order of BDF2/BDF1, the fully coupled pseudo-time iteration against the
// monolithic implicit step, bitwise checkpoint/restore, and the Rigid and PrescribedMotion policies.
// Eigen's Householder products inside EigenSolver trip GCC's -Wmaybe-uninitialized (a false
// positive, reported after inlining, so only a file-wide setting silences it) when Eigen is not on a
// system include path, as in the one-file compile line.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "hilde/structure/concepts.hpp"
#include "hilde/structure/pitch_plunge_2dof.hpp"
#include "hilde/structure/prescribed_motion.hpp"
#include "hilde/structure/rigid.hpp"

using namespace hilde;
using structure::Loads;
using structure::PitchPlunge2Dof;
using structure::PitchPlungeParameters;
using structure::Pose;

static_assert(structure::StructuralModel<structure::Rigid>);
static_assert(structure::StructuralModel<structure::PrescribedMotion>);
static_assert(structure::StructuralModel<PitchPlunge2Dof>);

namespace {

/// A value for CAPTURE in scientific notation (Catch prints doubles in fixed notation).
std::string sci(Real v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10e", v);
  return buf;
}

/// Not a structural model: a pose, but no step interface.
struct NotAModel {
  [[maybe_unused]] static constexpr bool dynamic = false;
  [[nodiscard]] Pose pose() const { return {}; }
};
static_assert(!structure::StructuralModel<NotAModel>);

constexpr Real deg = std::numbers::pi / 180;
using Vec4 = Eigen::Vector4d;
using Mat4 = Eigen::Matrix4d;
using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

PitchPlungeParameters undamped(PitchPlungeParameters p) {
  p.delta_alpha = 0;
  p.delta_h = 0;
  return p;
}

/// The 2x2 mass and stiffness of eq. 42, written out again here (not taken from the class).
Mat2 mass2(const PitchPlungeParameters& p) {
  Mat2 m;
  m << 1, -p.x_alpha, -p.x_alpha, p.r_alpha * p.r_alpha;
  return m;
}
Mat2 stiff2(const PitchPlungeParameters& p) {
  Mat2 k;
  k << p.omega_h * p.omega_h, 0, 0, p.r_alpha * p.r_alpha * p.omega_alpha * p.omega_alpha;
  return k;
}
Mat2 damp2(const PitchPlungeParameters& p) {
  Mat2 c;
  c << 2 * p.delta_h * p.omega_h, 0, 0, 2 * p.r_alpha * p.r_alpha * p.delta_alpha * p.omega_alpha;
  return c;
}

/// First-order system matrix of eq. 42 without loads, dS/dt = A S, built from the 2x2 matrices.
Mat4 state_matrix(const PitchPlungeParameters& p) {
  const Mat2 mi = mass2(p).inverse();
  const Mat2 kk = -mi * stiff2(p), cc = -mi * damp2(p);
  Mat4 a = Mat4::Zero();  // S = (h, h', q2, q2')
  a(0, 1) = 1;
  a(2, 3) = 1;
  a(1, 0) = kk(0, 0), a(1, 2) = kk(0, 1), a(3, 0) = kk(1, 0), a(3, 2) = kk(1, 1);
  a(1, 1) = cc(0, 0), a(1, 3) = cc(0, 1), a(3, 1) = cc(1, 0), a(3, 3) = cc(1, 1);
  return a;
}

/// Undamped coupled frequencies from the eigenvalues (+-i omega) of the undamped state matrix.
Vec2 undamped_frequencies(PitchPlungeParameters p);

/// Exact free response S(t) = V exp(Lambda t) V^{-1} S0 of the (possibly damped) system.
struct ExactFree {
  Eigen::Matrix4cd v, v_inv;
  Eigen::Vector4cd lambda;
  explicit ExactFree(const PitchPlungeParameters& p) {
    const Eigen::EigenSolver<Eigen::MatrixXd> es(state_matrix(p));
    v = es.eigenvectors();
    v_inv = v.inverse();
    lambda = es.eigenvalues();
  }
  [[nodiscard]] Vec4 at(const Vec4& s0, Real t) const {
    const Eigen::Vector4cd c = v_inv * s0.cast<std::complex<Real>>();
    Eigen::Vector4cd e;
    for (int i = 0; i < 4; ++i) e[i] = std::exp(lambda[i] * t) * c[i];
    return (v * e).real();
  }
};

Vec2 undamped_frequencies(PitchPlungeParameters p) {
  p.delta_alpha = p.delta_h = 0;
  const Eigen::EigenSolver<Eigen::MatrixXd> es(state_matrix(p));
  std::vector<Real> w;
  for (int i = 0; i < 4; ++i) {
    if (es.eigenvalues()[i].imag() > 0) w.push_back(es.eigenvalues()[i].imag());
  }
  REQUIRE(w.size() == 2);
  return Vec2(std::min(w[0], w[1]), std::max(w[0], w[1]));
}

/// Advances `n` steps with zero loads (one pseudo iteration solves each step exactly: dtau = inf).
void run_free(PitchPlunge2Dof& s, Real dt, Index n, bool bdf2) {
  for (Index i = 0; i < n; ++i) {
    s.begin_step(dt, bdf2);
    s.pseudo_iteration({});
    s.end_step();
  }
}

/// Linear "aerodynamics" c_l = a alpha, c_m = b alpha (alpha absolute, radians).
struct LinearLoads {
  Real a, b;
  [[nodiscard]] Loads operator()(const Pose& p) const { return {.cl = a * p.alpha, .cm = b * p.alpha}; }
};

/// One fully coupled step: pseudo iterations with loads from the latest pose until the residual
/// is below tol; returns the iterations used (0 if the cap was hit).
int coupled_step(PitchPlunge2Dof& s, const LinearLoads& aero, Real dt, Real tol, int cap = 500) {
  s.begin_step(dt, true);
  for (int m = 1; m <= cap; ++m) {
    if (s.pseudo_iteration(aero(s.pose())) < tol) {
      s.end_step();
      return m;
    }
  }
  s.end_step();
  return 0;
}

/// Max-norm error of the state after T/dt steps against the exact free response.
Real free_error(const PitchPlungeParameters& p, const Vec4& s0, Real t_end, Real dt, bool bdf2) {
  PitchPlunge2Dof s(p, 0.0, Pose{.h = s0[0], .alpha = s0[2], .h_dot = s0[1], .alpha_dot = s0[3]});
  s.start(0);
  const auto n = static_cast<Index>(std::llround(t_end / dt));
  run_free(s, dt, n, bdf2);
  return (s.state() - ExactFree(p).at(s0, static_cast<Real>(n) * dt)).cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("PitchPlunge2Dof: wind-off coupled frequencies of Table 1", "[structure]") {
  const auto p = PitchPlungeParameters::nlr7301_m0768();
  const auto w = PitchPlunge2Dof::wind_off_frequencies(p);
  CAPTURE(sci(w[0]), sci(w[1]));
  CHECK(w[0] == Approx(0.2349).margin(5e-5));
  CHECK(w[1] == Approx(0.3415).margin(5e-5));
  // the same from a general eigensolver: the undamped state matrix has eigenvalues +-i omega
  const Vec2 w_eig = undamped_frequencies(p);
  CHECK(w[0] == Approx(w_eig[0]).epsilon(1e-12));
  CHECK(w[1] == Approx(w_eig[1]).epsilon(1e-12));
  // in Hz at U_inf = 254.5 m/s, c = 0.3 m (docs/references.md: about 31.7 and 46.1 Hz)
  CHECK(w[0] * 254.5 / (2 * std::numbers::pi * 0.3) == Approx(31.7).margin(0.05));
  CHECK(w[1] * 254.5 / (2 * std::numbers::pi * 0.3) == Approx(46.1).margin(0.05));
  // the member function, and the M = 0.753 set (frequencies ~ 1/U_inf: both scale alike)
  const PitchPlunge2Dof s(p, 0.0, Pose{});
  CHECK(s.wind_off_frequencies()[0] == Approx(w[0]).epsilon(1e-15));  // not bitwise: clang may fold
  CHECK(s.wind_off_frequencies()[1] == Approx(w[1]).epsilon(1e-15));  // a*b+c of constants as an FMA
  const auto w753 = PitchPlunge2Dof::wind_off_frequencies(PitchPlungeParameters::nlr7301_m0753());
  CAPTURE(sci(w753[0]), sci(w753[1]));
  CHECK(w753[0] > w[0]);
  CHECK(w753[1] > w[1]);
}

TEST_CASE("PitchPlunge2Dof: matrices of eq. 44 and the parameters of Table 1", "[structure]") {
  const auto p = PitchPlungeParameters::nlr7301_m0768();
  CHECK(p.x_alpha == 0.0484);
  CHECK(p.r_alpha == 0.197);
  CHECK(p.delta_alpha == 0.0041);
  CHECK(p.delta_h == 0.0073);
  CHECK(p.mu == 942);
  CHECK(p.omega_alpha == 0.31988);
  CHECK(p.omega_h == 0.24306);
  const auto q = PitchPlungeParameters::nlr7301_m0753();
  CHECK(q.omega_alpha == 0.32625);
  CHECK(q.omega_h == 0.24790);
  CHECK(q.mu == 942);
  // -M^{-1} K of eq. 44 is the state matrix of eq. 42 assembled from its 2x2 blocks
  const PitchPlunge2Dof s(p, 0.75 * deg, Pose{.alpha = 0.75 * deg});
  const Mat4 a = -s.mass_matrix().inverse() * s.stiffness_matrix();
  CHECK((a - state_matrix(p)).cwiseAbs().maxCoeff() < 1e-14);
  CHECK(s.load_vector({.cl = 1, .cm = 2}) == Vec4(0, 2 / (std::numbers::pi * 942), 0, 4 / (std::numbers::pi * 942)));
  CHECK(s.state() == Vec4::Zero());  // alpha = alpha_0 at rest
  CHECK(s.alpha0() == 0.75 * deg);
}

TEST_CASE("PitchPlunge2Dof: undamped free vibration follows the modal solution", "[structure]") {
  const auto p = undamped(PitchPlungeParameters::nlr7301_m0768());
  const Real alpha0 = 0.75 * deg, offset = 1.0 * deg;
  // modal solution of M2 q'' + K2 q = 0, q(0) = (0, offset), q'(0) = 0: q = sum phi_i c_i cos(w_i t),
  // (K2 - w^2 M2) phi = 0 gives phi = (x_a w^2, w^2 - w_h^2) from its first row, c from q(0)
  const Vec2 w = undamped_frequencies(p);
  Mat2 phi;
  for (int i = 0; i < 2; ++i) phi.col(i) = Vec2(p.x_alpha * w[i] * w[i], w[i] * w[i] - p.omega_h * p.omega_h);
  CHECK((stiff2(p) * phi.col(0) - w[0] * w[0] * mass2(p) * phi.col(0)).norm() < 1e-15);
  CHECK((stiff2(p) * phi.col(1) - w[1] * w[1] * mass2(p) * phi.col(1)).norm() < 1e-15);
  const Vec2 modal = phi.partialPivLu().solve(Vec2(0, offset));
  auto exact = [&](Real t) {
    Vec2 q = Vec2::Zero(), qd = Vec2::Zero();
    for (int i = 0; i < 2; ++i) {
      q += phi.col(i) * modal[i] * std::cos(w[i] * t);
      qd -= phi.col(i) * modal[i] * w[i] * std::sin(w[i] * t);
    }
    return std::pair{q, qd};
  };
  const Real dt = 0.01, t_end = 5 * 2 * std::numbers::pi / w[0];  // five periods of the slow mode
  const auto n = static_cast<Index>(t_end / dt);
  PitchPlunge2Dof s(p, alpha0, Pose{.alpha = alpha0 + offset});
  s.start(0);
  Real err_q = 0, err_qd = 0, amp_h = 0;
  for (Index i = 1; i <= n; ++i) {
    s.begin_step(dt, true);
    s.pseudo_iteration({});
    s.end_step();
    const auto [q, qd] = exact(static_cast<Real>(i) * dt);
    const Pose pose = s.pose();
    err_q = std::max({err_q, std::abs(pose.h - q[0]), std::abs(pose.alpha - alpha0 - q[1])});
    err_qd = std::max({err_qd, std::abs(pose.h_dot - qd[0]), std::abs(pose.alpha_dot - qd[1])});
    amp_h = std::max(amp_h, std::abs(q[0]));
  }
  CAPTURE(sci(err_q / offset), sci(err_qd / offset), sci(amp_h / offset), n);
  // the response is coupled: the pitch offset drives a plunge of the same order
  CHECK(amp_h > 0.05 * offset);
  // BDF2 phase error (2/9) (w dt)^2 w t ~ 1.2e-4 rad for the fast mode here (BDF1 would damp ~8 %)
  CHECK(err_q < 3e-4 * offset);
  CHECK(err_qd < 3e-4 * offset * w[1]);
  CHECK(s.time() == Approx(static_cast<Real>(n) * dt).epsilon(1e-12));
  CHECK(s.steps() == n);
}

TEST_CASE("PitchPlunge2Dof: damped decay rate matches the eigenvalues of the state matrix", "[structure]") {
  const auto p = PitchPlungeParameters::nlr7301_m0768();
  const Mat4 a = -PitchPlunge2Dof::mass_matrix(p).inverse() * PitchPlunge2Dof::stiffness_matrix(p);
  const Eigen::EigenSolver<Eigen::MatrixXd> es(a);
  const Real dt = 0.02;
  for (int k = 0; k < 4; ++k) {
    const std::complex<Real> lambda = es.eigenvalues()[k];
    if (lambda.imag() <= 0) continue;  // one of each conjugate pair
    // a single damped mode: S(0) = Re(v_k), S(t) = Re(v_k e^{lambda t})
    const Eigen::Vector4cd v = es.eigenvectors().col(k);
    const int comp = std::abs(v[0]) > std::abs(v[2]) ? 0 : 2;  // the larger of h and q2
    const Vec4 s0 = 0.01 * v.real() / std::abs(v[comp]);
    PitchPlunge2Dof s(p, 0.0, Pose{});
    s.set_state(s0);
    s.start(0);
    // peaks of the dominant component over ~12 periods, refined by a parabola through 3 samples
    const Real period = 2 * std::numbers::pi / lambda.imag();
    const auto n = static_cast<Index>(12 * period / dt);
    std::vector<Real> t_peak, log_peak;
    Real y_mm = s0[comp], y_m = s0[comp];
    for (Index i = 1; i <= n; ++i) {
      s.begin_step(dt, true);
      s.pseudo_iteration({});
      s.end_step();
      const Real y = s.state()[comp];
      if (i >= 2 && y_m > y_mm && y_m >= y) {
        const Real denom = y_mm - 2 * y_m + y;
        const Real shift = 0.5 * (y_mm - y) / denom;  // in steps, relative to sample i - 1
        t_peak.push_back((static_cast<Real>(i - 1) + shift) * dt);
        log_peak.push_back(std::log(y_m - 0.25 * (y_mm - y) * shift));
      }
      y_mm = y_m;
      y_m = y;
    }
    REQUIRE(t_peak.size() >= 10);
    // least-squares slope of log(peak) against time = measured decay rate
    const auto m = static_cast<Real>(t_peak.size());
    Real st = 0, sl = 0, stt = 0, stl = 0;
    for (std::size_t j = 0; j < t_peak.size(); ++j) {
      st += t_peak[j], sl += log_peak[j], stt += t_peak[j] * t_peak[j], stl += t_peak[j] * log_peak[j];
    }
    const Real sigma = (m * stl - st * sl) / (m * stt - st * st);
    const Real omega_d = 2 * std::numbers::pi * (m - 1) / (t_peak.back() - t_peak.front());
    const Real log_decrement = -sigma * 2 * std::numbers::pi / omega_d;
    const Real zeta = -lambda.real() / std::abs(lambda);  // damping ratio of the eigenvalue
    CAPTURE(k, sci(lambda.real()), sci(lambda.imag()), sci(sigma), sci(omega_d), sci(log_decrement), sci(zeta),
            t_peak.size());
    // BDF2's own damping ~ w^4 dt^3 / 4 ~ 1e-7 per unit time (~1e-4 of the physical decay rate)
    CHECK(sigma == Approx(lambda.real()).epsilon(3e-4));
    CHECK(omega_d == Approx(lambda.imag()).epsilon(1e-4));
    CHECK(log_decrement == Approx(-2 * std::numbers::pi * lambda.real() / lambda.imag()).epsilon(3e-4));
    // the modes are nearly the uncoupled ones: damping ratios close to the Lehr values
    const bool plunge_mode = lambda.imag() < 0.29;
    CHECK(zeta == Approx(plunge_mode ? p.delta_h : p.delta_alpha).epsilon(0.3));
  }
}

TEST_CASE("PitchPlunge2Dof: BDF2 converges at 2nd order, BDF1 at 1st order", "[structure]") {
  const auto p = PitchPlungeParameters::nlr7301_m0768();
  const Vec4 s0(0.002, 0, 1.0 * deg, 0);
  const Real t_end = 40;
  for (const bool bdf2 : {true, false}) {
    const Real dt0 = bdf2 ? 0.2 : 0.02;
    std::vector<Real> err;
    for (int level = 0; level < 4; ++level) err.push_back(free_error(p, s0, t_end, dt0 / std::pow(2.0, level), bdf2));
    for (std::size_t j = 1; j < err.size(); ++j) {
      const Real order = std::log2(err[j - 1] / err[j]);
      CAPTURE(bdf2, j, sci(err[j - 1]), sci(err[j]), sci(order));
      if (bdf2) {
        CHECK(order >= 1.8);
        CHECK(order <= 2.2);
      } else {
        CHECK(order >= 0.9);
        CHECK(order <= 1.1);
      }
    }
  }
}

TEST_CASE("PitchPlunge2Dof: static aeroelastic equilibrium under the Case E mean loads", "[structure]") {
  const auto p = PitchPlungeParameters::nlr7301_m0768();
  const Real alpha0 = 0.75 * deg;
  const Loads case_e{.cl = 0.2803, .cm = -0.0816};
  PitchPlunge2Dof s(p, alpha0, Pose{.alpha = alpha0});
  s.start(0);
  // one pseudo iteration per step solves it exactly (dtau = inf, fixed loads): a second one finds ~0
  s.begin_step(0.1, true);
  const Real r0 = s.pseudo_iteration(case_e);
  const Real r1 = s.pseudo_iteration(case_e);
  CAPTURE(sci(r0), sci(r1));
  CHECK(r0 > 1e-5);
  CHECK(r1 < 1e-17);
  s.end_step();
  // damped transient to rest (Table 1 damping, decay rate ~1.3e-3 per c/U_inf)
  Index steps = 1;
  Real change = 1;
  while (change > 1e-17 && steps < 1'000'000) {
    const Vec4 before = s.state();
    s.begin_step(0.1, true);
    s.pseudo_iteration(case_e);
    s.end_step();
    change = (s.state() - before).cwiseAbs().maxCoeff();
    ++steps;
  }
  const Pose eq = s.static_equilibrium(case_e);
  const Pose got = s.pose();
  CAPTURE(steps, sci(got.h), sci((got.alpha - alpha0) / deg), sci(got.alpha / deg), sci(got.h * 300));
  REQUIRE(change <= 1e-17);
  CHECK(std::abs(got.h - eq.h) < 1e-14);
  CHECK(std::abs(got.alpha - eq.alpha) < 1e-14);
  CHECK(std::abs(got.h_dot) < 1e-15);
  CHECK(std::abs(got.alpha_dot) < 1e-15);
  // the balance K2 q = 2/(pi mu) (c_l, c_m) by hand
  const Real f = 2 / (std::numbers::pi * 942);
  CHECK(eq.h == Approx(f * 0.2803 / (0.24306 * 0.24306)).epsilon(1e-14));
  CHECK(eq.alpha - alpha0 == Approx(f * -0.0816 / (0.197 * 0.197 * 0.31988 * 0.31988)).epsilon(1e-12));
  CHECK(eq.h_dot == 0);
  CHECK(eq.alpha_dot == 0);
  // docs/references.md: mean alpha ~ alpha_0 - 0.80 deg ~ -0.05 deg, mean h ~ +0.0032 c ~ +0.96 mm
  CHECK((eq.alpha - alpha0) / deg == Approx(-0.80).margin(0.005));
  CHECK(eq.alpha / deg == Approx(-0.05).margin(0.005));
  CHECK(eq.h == Approx(0.0032).margin(0.00005));
  CHECK(eq.h * 300 == Approx(0.96).margin(0.005));
}

TEST_CASE("PitchPlunge2Dof: fully coupled pseudo iterations converge to the monolithic implicit step",
          "[structure]") {
  auto p = PitchPlungeParameters::nlr7301_m0768();
  p.mu = 30;  // a light structure: the aerodynamic coupling matters (f a = 0.13)
  const Real alpha0 = 0.75 * deg, dt = 0.1;
  const LinearLoads aero{.a = 2 * std::numbers::pi, .b = -0.2};
  const Pose initial{.h = 0.001, .alpha = alpha0 + 0.5 * deg};
  const Real f = 2 / (std::numbers::pi * p.mu);
  // monolithic: (a0/dt M + K - J) S^{n+1} = M (a1 S^n - a2 S^{n-1})/dt + Q0, Q = J S + Q0
  const Mat4 mass = PitchPlunge2Dof::mass_matrix(p), stiff = PitchPlunge2Dof::stiffness_matrix(p);
  Mat4 jac = Mat4::Zero();
  jac(1, 2) = f * aero.a;
  jac(3, 2) = f * aero.b;
  const Vec4 q0(0, f * aero.a * alpha0, 0, f * aero.b * alpha0);
  for (const Real dtau : {std::numeric_limits<Real>::infinity(), 0.5}) {
    PitchPlunge2Dof s(p, alpha0, initial, dtau);
    s.start(0);
    Vec4 sn(initial.h, 0, initial.alpha - alpha0, 0), snm1 = sn;
    Real worst = 0, coupling = 0;
    int max_iter = 0;
    for (int n = 0; n < 40; ++n) {
      const bool bdf2 = n > 0;
      const Real a0 = bdf2 ? 1.5 : 1, a1 = bdf2 ? 2 : 1, a2 = bdf2 ? 0.5 : 0;
      const Vec4 rhs = mass * (a1 * sn - a2 * snm1) / dt + q0;
      const Vec4 mono = ((a0 / dt) * mass + stiff - jac).partialPivLu().solve(rhs);
      const Vec4 uncoupled = ((a0 / dt) * mass + stiff).partialPivLu().solve(rhs - q0);
      const int iters = coupled_step(s, aero, dt, 1e-15);
      REQUIRE(iters > 0);
      max_iter = std::max(max_iter, iters);
      worst = std::max(worst, (s.state() - mono).cwiseAbs().maxCoeff());
      coupling = std::max(coupling, (mono - uncoupled).cwiseAbs().maxCoeff());
      snm1 = sn;
      sn = mono;
    }
    CAPTURE(dtau, sci(worst), sci(coupling), max_iter);
    CHECK(worst < 1e-12);
    CHECK(coupling > 1e-4);  // the loads really change the step
  }
}

TEST_CASE("PitchPlunge2Dof: an extrapolated start reaches the same step in fewer pseudo iterations",
          "[structure]") {
  auto p = PitchPlungeParameters::nlr7301_m0768();
  p.mu = 30;
  const Real alpha0 = 0.75 * deg, dt = 0.05, dtau = 2.0;
  const LinearLoads aero{.a = 2 * std::numbers::pi, .b = -0.2};
  const Pose initial{.h = 0.001, .alpha = alpha0 + 0.5 * deg, .alpha_dot = 0.002};
  PitchPlunge2Dof a(p, alpha0, initial, dtau), b(p, alpha0, initial, dtau);
  a.start(0);
  b.start(0);
  int iters_a = 0, iters_b = 0;
  for (int n = 0; n < 30; ++n) {
    const Vec4 sn = b.state(), snm1 = b.checkpoint().state_nm1;
    iters_a += coupled_step(a, aero, dt, 1e-14);
    b.begin_step(dt, true);
    b.extrapolate();
    // the first step is BDF1 (no S^{n-1}): the start stays S^n; then 2 S^n - S^{n-1}, exactly
    if (n == 0)
      CHECK(b.state() == sn);
    else
      CHECK(b.state() == Vec4(2.0 * sn - snm1));
    int m = 1;
    while (b.pseudo_iteration(aero(b.pose())) >= 1e-14 && m < 500) ++m;
    b.end_step();
    iters_b += m;
    const Real diff = (a.state() - b.state()).cwiseAbs().maxCoeff();
    CAPTURE(n, sci(diff));
    REQUIRE(diff < 1e-12);  // the same step: both iterated to a residual of 1e-14 (states ~1e-3)
  }
  CAPTURE(iters_a, iters_b);
  CHECK(iters_b < iters_a);
  CHECK_THROWS_WITH(a.extrapolate(), Catch::Contains("outside a step"));
}

TEST_CASE("PitchPlunge2Dof: checkpoint and restore reproduce the continued run bitwise", "[structure]") {
  const auto p = PitchPlungeParameters::nlr7301_m0768();
  const Real alpha0 = 0.75 * deg, dt = 0.05, dtau = 2.0;
  const LinearLoads aero{.a = 6.0, .b = -0.1};
  auto continue_run = [&](PitchPlunge2Dof& s, int steps) {
    std::vector<Vec4> out;
    for (int n = 0; n < steps; ++n) {
      coupled_step(s, aero, dt, 1e-12);
      out.push_back(s.state());
    }
    return out;
  };
  for (const int before : {0, 25}) {
    PitchPlunge2Dof a(p, alpha0, Pose{.h = 0.001, .alpha = alpha0 + 1 * deg, .alpha_dot = 0.001}, dtau);
    a.start(3.0);
    continue_run(a, before);
    const PitchPlunge2Dof::Checkpoint c = a.checkpoint();
    CHECK(c.steps == before);
    CHECK(c.bdf2_available == (before > 0));
    CHECK(c.state == c.state_n);
    const auto reference = continue_run(a, 30);

    PitchPlunge2Dof b(p, alpha0, Pose{.h = -0.3, .alpha = 0.2}, dtau);  // a different state
    b.start(0);
    continue_run(b, 3);
    b.restore(c);
    CHECK(b.time() == c.time);
    CHECK(b.steps() == before);
    const auto again = continue_run(b, 30);
    for (std::size_t n = 0; n < reference.size(); ++n) {
      CAPTURE(before, n);
      REQUIRE(again[n] == reference[n]);  // exact, every component
    }
    CHECK(b.time() == a.time());
    CHECK(b.steps() == a.steps());
    // the checkpoint carries what matters: dropping the BDF2 history changes the result
    if (before > 0) {
      PitchPlunge2Dof d(p, alpha0, Pose{}, dtau);
      auto broken = c;
      broken.bdf2_available = false;
      d.restore(broken);
      CHECK(continue_run(d, 1)[0] != reference[0]);
    }
  }
}

TEST_CASE("PitchPlunge2Dof: BDF1 on request, dt changes and the step protocol", "[structure]") {
  const auto p = PitchPlungeParameters::nlr7301_m0768();
  PitchPlunge2Dof s(p, 0.0, Pose{.alpha = 0.01});
  s.start(0);
  s.begin_step(0.1, true);
  CHECK_FALSE(s.bdf2_step());  // first step after start(): BDF1
  CHECK(s.time() == Approx(0.1));
  const Pose mid = s.pose();
  CHECK(mid.alpha == 0.01);  // first iterate = S^n
  s.pseudo_iteration({});
  s.end_step();
  s.begin_step(0.1, true);
  CHECK(s.bdf2_step());
  s.pseudo_iteration({});
  s.end_step();
  s.begin_step(0.1, false);
  CHECK_FALSE(s.bdf2_step());
  s.end_step();
  // BDF2 with a changed dt is refused; BDF1 may change it
  CHECK_THROWS_WITH(s.begin_step(0.05, true), Catch::Contains("dt"));
  CHECK_NOTHROW(s.begin_step(0.05, false));
  s.end_step();
  CHECK_NOTHROW(s.begin_step(0.05, true));
  s.end_step();
  CHECK(s.steps() == 5);
  CHECK_THROWS_AS(s.pseudo_iteration({}), std::invalid_argument);  // outside a step
  CHECK_THROWS_AS(s.end_step(), std::invalid_argument);
  s.begin_step(0.05, true);
  CHECK_THROWS_WITH(s.pseudo_iteration({.cl = std::nan(""), .cm = 0}), Catch::Contains("loads"));
  CHECK_THROWS_AS(s.checkpoint(), std::invalid_argument);  // inside a step
  // a BDF1 run differs from a BDF2 run
  PitchPlunge2Dof a(p, 0.0, Pose{.alpha = 0.01}), b(p, 0.0, Pose{.alpha = 0.01});
  a.start(0);
  b.start(0);
  run_free(a, 0.1, 20, true);
  run_free(b, 0.1, 20, false);
  CHECK(a.state() != b.state());
}

TEST_CASE("PitchPlunge2Dof: invalid parameters are rejected with their name", "[structure][parameters]") {
  const auto good = PitchPlungeParameters::nlr7301_m0768();
  CHECK_NOTHROW(good.validate());
  CHECK_NOTHROW(PitchPlungeParameters::nlr7301_m0753().validate());
  auto with = [&](auto field, Real v) {
    auto p = good;
    p.*field = v;
    return p;
  };
  using P = PitchPlungeParameters;
  CHECK_THROWS_WITH(with(&P::mu, 0).validate(), Catch::Contains("mu must"));
  CHECK_THROWS_WITH(with(&P::mu, -1).validate(), Catch::Contains("mu must"));
  CHECK_THROWS_WITH(with(&P::omega_h, 0).validate(), Catch::Contains("omega_h must"));
  CHECK_THROWS_WITH(with(&P::omega_alpha, std::nan("")).validate(), Catch::Contains("omega_alpha must"));
  CHECK_THROWS_WITH(with(&P::r_alpha, 0).validate(), Catch::Contains("r_alpha must"));
  CHECK_THROWS_WITH(with(&P::delta_h, -0.1).validate(), Catch::Contains("delta_h must"));
  CHECK_THROWS_WITH(with(&P::delta_alpha, HUGE_VAL).validate(), Catch::Contains("delta_alpha must"));
  CHECK_THROWS_WITH(with(&P::x_alpha, std::nan("")).validate(), Catch::Contains("x_alpha must"));
  CHECK_THROWS_WITH(with(&P::x_alpha, 0.2).validate(), Catch::Contains("|x_alpha| must be < r_alpha"));
  CHECK_NOTHROW(with(&P::delta_h, 0).validate());
  CHECK_THROWS_AS(PitchPlunge2Dof(with(&P::mu, 0), 0.0, Pose{}), std::invalid_argument);
  // the structural pseudo step
  for (const Real dtau : {0.0, -1.0, std::nan(""), -HUGE_VAL}) {
    CHECK_THROWS_WITH(PitchPlunge2Dof(good, 0.0, Pose{}, dtau), Catch::Contains("dtau"));
  }
  CHECK_NOTHROW(PitchPlunge2Dof(good, 0.0, Pose{}, HUGE_VAL));
  CHECK_THROWS_WITH(PitchPlunge2Dof(good, std::nan(""), Pose{}), Catch::Contains("alpha0"));
  PitchPlunge2Dof s(good, 0.0, Pose{});
  CHECK_THROWS_WITH(s.begin_step(0.0, true), Catch::Contains("dt must"));
  CHECK_THROWS_WITH(s.begin_step(-0.01, true), Catch::Contains("dt must"));
}

TEST_CASE("PrescribedMotion: pose and rates follow the harmonic formula", "[structure]") {
  const structure::PrescribedMotionParameters p{.omega = 0.3, .alpha_mean = 0.5 * deg, .alpha_amp = 1.0 * deg,
                                                .alpha_phase = 0.4, .h_mean = 0.01, .h_amp = 0.02, .h_phase = -1.1};
  structure::PrescribedMotion m(p);
  STATIC_REQUIRE_FALSE(structure::PrescribedMotion::dynamic);
  for (const Real t : {0.0, 0.7, 3.0, 41.3, -5.0}) {
    const Pose q = m.pose_at(t);
    CHECK(q.alpha == Approx(0.5 * deg + 1.0 * deg * std::sin(0.3 * t + 0.4)).epsilon(1e-15));
    CHECK(q.h == Approx(0.01 + 0.02 * std::sin(0.3 * t - 1.1)).epsilon(1e-15));
    CHECK(q.alpha_dot == Approx(0.3 * 1.0 * deg * std::cos(0.3 * t + 0.4)).epsilon(1e-15));
    CHECK(q.h_dot == Approx(0.3 * 0.02 * std::cos(0.3 * t - 1.1)).epsilon(1e-15));
    // the rates are the time derivatives (central difference, error ~ e^2 omega^3 amp)
    const Real e = 1e-5;
    const Pose lo = m.pose_at(t - e), hi = m.pose_at(t + e);
    CHECK((hi.alpha - lo.alpha) / (2 * e) == Approx(q.alpha_dot).margin(1e-9));
    CHECK((hi.h - lo.h) / (2 * e) == Approx(q.h_dot).margin(1e-9));
  }
  // pose() is at the end of the open step, t^n between steps; the loads play no part
  m.start(2.0);
  CHECK(m.time() == 2.0);
  CHECK(m.pose().alpha == m.pose_at(2.0).alpha);
  for (int n = 1; n <= 10; ++n) {
    m.begin_step(0.25, true);
    CHECK(m.time() == Approx(2.0 + 0.25 * n).epsilon(1e-14));
    const Pose q = m.pose();
    CHECK(m.pseudo_iteration({.cl = 10, .cm = -3}) == 0);
    const Pose r = m.pose();
    CHECK(q.alpha == r.alpha);
    CHECK(q.h == m.pose_at(2.0 + 0.25 * n).h);
    m.end_step();
    CHECK(m.pose().alpha == q.alpha);
  }
  CHECK(m.time() == 4.5);
  // the start-up of the authors' code: h = 0, alpha = alpha_0 + 1 deg sin(k t)
  const structure::PrescribedMotion forced({.omega = 0.1, .alpha_mean = 0.75 * deg, .alpha_amp = 1.0 * deg});
  CHECK(forced.pose_at(0).alpha == 0.75 * deg);
  CHECK(forced.pose_at(0).h == 0);
  CHECK(forced.pose_at(0).h_dot == 0);
}

TEST_CASE("PrescribedMotion: invalid parameters are rejected with their name", "[structure][parameters]") {
  using P = structure::PrescribedMotionParameters;
  CHECK_NOTHROW(P{}.validate());
  CHECK_THROWS_WITH(P{.omega = -0.1}.validate(), Catch::Contains("omega must"));
  CHECK_THROWS_WITH(P{.omega = std::nan("")}.validate(), Catch::Contains("omega must"));
  CHECK_THROWS_WITH(P{.alpha_mean = HUGE_VAL}.validate(), Catch::Contains("alpha_mean must"));
  CHECK_THROWS_WITH(P{.alpha_amp = -1}.validate(), Catch::Contains("alpha_amp must"));
  CHECK_THROWS_WITH(P{.alpha_phase = std::nan("")}.validate(), Catch::Contains("alpha_phase must"));
  CHECK_THROWS_WITH(P{.h_mean = std::nan("")}.validate(), Catch::Contains("h_mean must"));
  CHECK_THROWS_WITH(P{.h_amp = -0.01}.validate(), Catch::Contains("h_amp must"));
  CHECK_THROWS_WITH(P{.h_phase = -HUGE_VAL}.validate(), Catch::Contains("h_phase must"));
  CHECK_THROWS_AS(structure::PrescribedMotion(P{.h_amp = -1}), std::invalid_argument);
  structure::PrescribedMotion m(P{.omega = 1});
  CHECK_THROWS_WITH(m.begin_step(0, true), Catch::Contains("dt must"));
  CHECK_THROWS_WITH(m.start(std::nan("")), Catch::Contains("t0"));
}

TEST_CASE("Rigid: the pose never moves", "[structure]") {
  structure::Rigid r(0.01, 2.0 * deg);
  STATIC_REQUIRE_FALSE(structure::Rigid::dynamic);
  r.start(0);
  for (int n = 0; n < 5; ++n) {
    r.begin_step(0.1, true);
    CHECK(r.pseudo_iteration({.cl = 1e3, .cm = -1e3}) == 0);
    r.end_step();
  }
  const Pose q = r.pose();
  CHECK(q.h == 0.01);
  CHECK(q.alpha == 2.0 * deg);
  CHECK(q.h_dot == 0);
  CHECK(q.alpha_dot == 0);
  const Pose z = structure::Rigid{}.pose();
  CHECK((z.h == 0 && z.alpha == 0 && z.h_dot == 0 && z.alpha_dot == 0));
  CHECK_THROWS_WITH(structure::Rigid(0, std::nan("")), Catch::Contains("alpha"));
  CHECK_THROWS_WITH(structure::Rigid(HUGE_VAL, 0), Catch::Contains("h must"));
}
