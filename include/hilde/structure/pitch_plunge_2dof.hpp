// Two-degree-of-freedom pitch/plunge typical section (source paper section 5, eq. 42-45) in the
// non-dimensional form of the paper (docs/conventions.md, docs/structure.md):
//
//   [ 1     -x_a  ] q'' + 2 [ d_h w_h   0           ] q' + [ w_h^2   0          ] q = 2/(pi mu) [ c_l ]
//   [ -x_a  r_a^2 ]         [ 0         r_a^2 d_a w_a ]     [ 0       r_a^2 w_a^2 ]              [ c_m ]
//
// with q = (h, alpha - alpha_0): h = plunge / chord positive up, alpha the pitch (radians, nose-up),
// alpha_0 the wind-off angle, ' = d/dt with t in units of c/U_inf, x_a = S_a/(m c) (c.g. aft of the
// elastic axis positive), r_a^2 = I_a/(m c^2), d = Lehr damping (fraction of critical), w per c/U_inf,
// mu = m/(pi rho_inf b^2) with b = c/2, c_m about the elastic axis. As a first-order system (eq. 44)
//
//   M dS/dt + K S = Q,   S = (q1, q1', q2, q2'),   Q = (0, 2/(pi mu) c_l, 0, 2/(pi mu) c_m),
//
//   M = [1 0 0 0; 0 1 0 -x_a; 0 0 1 0; 0 -x_a 0 r_a^2],
//   K = [0 -1 0 0; w_h^2 2 d_h w_h 0 0; 0 0 0 -1; 0 0 r_a^2 w_a^2 2 r_a^2 d_a w_a],
//
// and each physical step is solved by pseudo-time iterations m (eq. 45, generalised to BDF1/BDF2)
//
//   (I/dtau + a0/dt M + K) dS = Q^m - M (a0 S^m - a1 S^n + a2 S^{n-1})/dt - K S^m,   S^{m+1} = S^m + dS,
//
// BDF2: (a0, a1, a2) = (1.5, 2, 0.5); BDF1: (1, 1, 0). The right-hand side is the residual whose
// max-norm pseudo_iteration returns; at convergence it vanishes and S^{n+1} solves the implicit BDF
// step exactly whatever dtau is. dtau = +inf (default) drops the 1/dtau term, so that with fixed
// loads a single pseudo iteration solves the step exactly.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"
#include "hilde/structure/concepts.hpp"

namespace hilde::structure {

/// Non-dimensional parameters of eq. 42 (the paper's Table 1 notation).
struct PitchPlungeParameters {
  Real x_alpha = 0;      ///< static unbalance S_a/(m c), c.g. aft of the elastic axis positive
  Real r_alpha = 0;      ///< radius of gyration about the elastic axis / chord, > |x_alpha|
  Real delta_alpha = 0;  ///< Lehr damping of pitch (fraction of critical), >= 0
  Real delta_h = 0;      ///< Lehr damping of plunge, >= 0
  Real mu = 0;           ///< mass ratio m / (pi rho_inf b^2), b = c/2; > 0
  Real omega_alpha = 0;  ///< uncoupled pitch circular frequency (per c/U_inf), > 0
  Real omega_h = 0;      ///< uncoupled plunge circular frequency (per c/U_inf), > 0

  /// Throws std::invalid_argument naming the first invalid parameter. x_alpha^2 < r_alpha^2 keeps
  /// the mass matrix positive definite.
  void validate() const {
    auto finite = [](Real v, const char* name) {
      require(std::isfinite(v),
              std::string("PitchPlungeParameters: ") + name + " must be finite, got " + std::to_string(v));
    };
    auto positive = [&](Real v, const char* name) {
      finite(v, name);
      require(v > 0, std::string("PitchPlungeParameters: ") + name + " must be > 0, got " + std::to_string(v));
    };
    auto non_negative = [&](Real v, const char* name) {
      finite(v, name);
      require(v >= 0, std::string("PitchPlungeParameters: ") + name + " must be >= 0, got " + std::to_string(v));
    };
    finite(x_alpha, "x_alpha");
    positive(r_alpha, "r_alpha");
    non_negative(delta_alpha, "delta_alpha");
    non_negative(delta_h, "delta_h");
    positive(mu, "mu");
    positive(omega_alpha, "omega_alpha");
    positive(omega_h, "omega_h");
    require(x_alpha * x_alpha < r_alpha * r_alpha,
            "PitchPlungeParameters: |x_alpha| must be < r_alpha (positive definite mass matrix), got x_alpha = " +
                std::to_string(x_alpha) + ", r_alpha = " + std::to_string(r_alpha));
  }

  /// Table 1 of the paper, M = 0.768 (NLR 7301, test case 77).
  [[nodiscard]] static PitchPlungeParameters nlr7301_m0768() {
    return {.x_alpha = 0.0484, .r_alpha = 0.197, .delta_alpha = 0.0041, .delta_h = 0.0073, .mu = 942,
            .omega_alpha = 0.31988, .omega_h = 0.24306};
  }
  /// Table 1 of the paper, M = 0.753 (the same structure; the frequencies scale with 1/U_inf).
  [[nodiscard]] static PitchPlungeParameters nlr7301_m0753() {
    return {.x_alpha = 0.0484, .r_alpha = 0.197, .delta_alpha = 0.0041, .delta_h = 0.0073, .mu = 942,
            .omega_alpha = 0.32625, .omega_h = 0.24790};
  }
};

/// The 2-DOF typical section integrated implicitly by BDF2 (BDF1 for the first step after start()
/// or on request) in dual time, eq. 45 (file comment). Usable alone: begin_step, pseudo_iteration
/// with the loads until the returned residual is small, end_step.
class PitchPlunge2Dof {
 public:
  using Parameters = PitchPlungeParameters;
  using Vector = Eigen::Vector4d;  ///< S = (h, h', alpha - alpha_0, alpha')
  using Matrix = Eigen::Matrix4d;
  static constexpr bool dynamic = true;

  /// Everything a restart needs to continue a run bitwise (taken between steps). The parameters,
  /// alpha_0 and dtau are not in it: they belong to the case and are given to the constructor.
  struct Checkpoint {
    Vector state = Vector::Zero();      ///< S (the current state; equals state_n between steps)
    Vector state_n = Vector::Zero();    ///< S^n
    Vector state_nm1 = Vector::Zero();  ///< S^{n-1} (meaningful when bdf2_available)
    bool bdf2_available = false;        ///< a previous level exists: the next step may be BDF2
    Index steps = 0;                    ///< steps completed since start()
    Real time = 0;                      ///< t^n
    Real dt = 0;                        ///< dt of the last completed step (BDF2 needs the same dt)
  };

  /// \param p       structural parameters (validated here)
  /// \param alpha0  wind-off pitch angle alpha_0 (radians)
  /// \param initial initial pose; its alpha is absolute (q2 = alpha - alpha0)
  /// \param dtau    structural pseudo time step, > 0; +inf (default) drops the 1/dtau term
  PitchPlunge2Dof(const Parameters& p, Real alpha0, const Pose& initial,
                  Real dtau = std::numeric_limits<Real>::infinity())
      : m_p(p), m_alpha0(alpha0), m_dtau(dtau) {
    p.validate();
    require(std::isfinite(alpha0), "PitchPlunge2Dof: alpha0 must be finite, got " + std::to_string(alpha0));
    require(!std::isnan(dtau) && dtau > 0, "PitchPlunge2Dof: dtau must be > 0 (or +inf), got " + std::to_string(dtau));
    m_mass = mass_matrix(p);
    m_stiffness = stiffness_matrix(p);
    set_state(initial);
  }

  // --- the StructuralModel interface -----------------------------------------------------------
  /// Starts a physical-time history at the current state and time t0: S^n = S, no previous level
  /// (the next step is BDF1), step count 0.
  void start(Real t0) {
    require(std::isfinite(t0), "PitchPlunge2Dof: t0 must be finite, got " + std::to_string(t0));
    m_in_step = false;
    m_state_n = m_state;
    m_state_nm1 = m_state;
    m_bdf2_available = false;
    m_steps = 0;
    m_time = t0;
    m_dt = 0;
    m_last_dt = 0;
  }

  /// Opens the step t^n -> t^n + dt: BDF2 when `bdf2` and a previous level exists, else BDF1;
  /// factorises I/dtau + a0/dt M + K and takes S^n as the first iterate. Calling it again before
  /// end_step restarts the step from S^n. BDF2 assumes the dt of the previous step (as eq. 40 of
  /// the flow does): a different dt throws; pass bdf2 = false (or call start()) to change dt.
  void begin_step(Real dt, bool bdf2) {
    require(std::isfinite(dt) && dt > 0, "PitchPlunge2Dof: dt must be > 0, got " + std::to_string(dt));
    m_bdf2 = bdf2 && m_bdf2_available;
    if (m_bdf2) {
      require(std::abs(dt - m_last_dt) <= 1e-12 * m_last_dt,
              "PitchPlunge2Dof: BDF2 needs the dt of the previous step (" + std::to_string(m_last_dt) + "), got " +
                  std::to_string(dt) + "; use bdf2 = false for a step that changes dt");
    }
    m_a0 = m_bdf2 ? 1.5 : 1.0;
    m_a1 = m_bdf2 ? 2.0 : 1.0;
    m_a2 = m_bdf2 ? 0.5 : 0.0;
    m_dt = dt;
    Matrix a = (m_a0 / dt) * m_mass + m_stiffness;
    if (std::isfinite(m_dtau)) a.diagonal().array() += 1.0 / m_dtau;
    m_lu.compute(a);
    m_state = m_state_n;
    m_in_step = true;
  }

  /// Inside a BDF2 step: takes the linear extrapolation 2 S^n - S^{n-1} as the iterate (the start
  /// of a coupled step whose flow starts alike, DualTimeOptions::extrapolate); a BDF1 step keeps S^n.
  void extrapolate() {
    require(m_in_step, "PitchPlunge2Dof: extrapolate outside a step (call begin_step first)");
    if (m_bdf2) m_state = 2.0 * m_state_n - m_state_nm1;
  }

  /// One pseudo iteration of eq. 45 with the given loads (of the latest flow iterate). Returns the
  /// max-norm of the residual Q - M (a0 S^m - a1 S^n + a2 S^{n-1})/dt - K S^m before the update.
  Real pseudo_iteration(const Loads& loads) {
    require(m_in_step, "PitchPlunge2Dof: pseudo_iteration outside a step (call begin_step first)");
    require(std::isfinite(loads.cl) && std::isfinite(loads.cm),
            "PitchPlunge2Dof: non-finite loads c_l = " + std::to_string(loads.cl) +
                ", c_m = " + std::to_string(loads.cm));
    const Vector r = residual(loads);
    m_state += m_lu.solve(r);
    return r.cwiseAbs().maxCoeff();
  }

  /// Accepts the iterate as S^{n+1}: t^{n+1} = t^n + dt.
  void end_step() {
    require(m_in_step, "PitchPlunge2Dof: end_step outside a step (call begin_step first)");
    m_state_nm1 = m_state_n;
    m_state_n = m_state;
    m_bdf2_available = true;
    m_time = time();
    m_last_dt = m_dt;
    m_dt = 0;
    ++m_steps;
    m_in_step = false;
  }

  /// The pose of the current state: the iterate of t^n + dt inside a step, S^n between steps.
  [[nodiscard]] Pose pose() const { return pose_of(m_state); }

  // --- plain values ------------------------------------------------------------------------------
  /// The residual of eq. 45 at the current iterate (inside a step), without updating it.
  [[nodiscard]] Vector residual(const Loads& loads) const {
    require(m_in_step, "PitchPlunge2Dof: residual outside a step (call begin_step first)");
    return load_vector(loads) - m_mass * ((m_a0 * m_state - m_a1 * m_state_n + m_a2 * m_state_nm1) / m_dt) -
           m_stiffness * m_state;
  }
  /// Q = (0, 2/(pi mu) c_l, 0, 2/(pi mu) c_m).
  [[nodiscard]] Vector load_vector(const Loads& loads) const {
    const Real f = load_factor();
    return Vector(0, f * loads.cl, 0, f * loads.cm);
  }
  /// 2/(pi mu).
  [[nodiscard]] Real load_factor() const { return 2.0 / (std::numbers::pi * m_p.mu); }

  /// M of eq. 44.
  [[nodiscard]] static Matrix mass_matrix(const Parameters& p) {
    Matrix m = Matrix::Identity();
    m(1, 3) = m(3, 1) = -p.x_alpha;
    m(3, 3) = p.r_alpha * p.r_alpha;
    return m;
  }
  /// K of eq. 44 (stiffness, damping and the kinematic rows dq/dt - q' = 0).
  [[nodiscard]] static Matrix stiffness_matrix(const Parameters& p) {
    const Real r2 = p.r_alpha * p.r_alpha;
    Matrix k = Matrix::Zero();
    k(0, 1) = -1;
    k(1, 0) = p.omega_h * p.omega_h;
    k(1, 1) = 2 * p.delta_h * p.omega_h;
    k(2, 3) = -1;
    k(3, 2) = r2 * p.omega_alpha * p.omega_alpha;
    k(3, 3) = 2 * r2 * p.delta_alpha * p.omega_alpha;
    return k;
  }
  [[nodiscard]] const Matrix& mass_matrix() const { return m_mass; }
  [[nodiscard]] const Matrix& stiffness_matrix() const { return m_stiffness; }

  /// Undamped coupled natural frequencies (per c/U_inf, ascending): omega^2 are the eigenvalues of
  /// K2 q = omega^2 M2 q with M2 = [1 -x_a; -x_a r_a^2], K2 = diag(w_h^2, r_a^2 w_a^2), i.e. the roots
  /// of (r_a^2 - x_a^2) s^2 - r_a^2 (w_h^2 + w_a^2) s + r_a^2 w_h^2 w_a^2 = 0. Table 1, M = 0.768:
  /// 0.23490 and 0.34145 (docs/references.md: 0.2349 and 0.3415).
  [[nodiscard]] static std::array<Real, 2> wind_off_frequencies(const Parameters& p) {
    const Real r2 = p.r_alpha * p.r_alpha;
    const Real wh2 = p.omega_h * p.omega_h, wa2 = p.omega_alpha * p.omega_alpha;
    const Real a = r2 - p.x_alpha * p.x_alpha, b = r2 * (wh2 + wa2), c = r2 * wh2 * wa2;
    const Real s_high = (b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
    const Real s_low = c / (a * s_high);  // product of the roots: no cancellation
    return {std::sqrt(s_low), std::sqrt(s_high)};
  }
  [[nodiscard]] std::array<Real, 2> wind_off_frequencies() const { return wind_off_frequencies(m_p); }

  /// Static aeroelastic balance for constant loads, K2 q = 2/(pi mu) (c_l, c_m): h = f c_l / w_h^2,
  /// alpha = alpha_0 + f c_m / (r_a^2 w_a^2), f = 2/(pi mu), rates 0 (x_alpha does not enter).
  [[nodiscard]] Pose static_equilibrium(const Loads& loads) const {
    const Real f = load_factor();
    return Pose{.h = f * loads.cl / (m_p.omega_h * m_p.omega_h),
                .alpha = m_alpha0 + f * loads.cm / (m_p.r_alpha * m_p.r_alpha * m_p.omega_alpha * m_p.omega_alpha)};
  }

  // --- state, accessors, checkpoints -------------------------------------------------------------
  [[nodiscard]] const Parameters& parameters() const { return m_p; }
  [[nodiscard]] Real alpha0() const { return m_alpha0; }
  [[nodiscard]] Real dtau() const { return m_dtau; }
  /// S = (h, h', alpha - alpha_0, alpha'), the current state (iterate inside a step).
  [[nodiscard]] const Vector& state() const { return m_state; }
  /// S^n and S^{n-1} (the latter meaningful once a step was completed).
  [[nodiscard]] const Vector& state_n() const { return m_state_n; }
  [[nodiscard]] const Vector& state_nm1() const { return m_state_nm1; }
  /// The time of pose(): t^n + dt inside a step, t^n between steps.
  [[nodiscard]] Real time() const { return m_time + m_dt; }
  /// Steps completed since start().
  [[nodiscard]] Index steps() const { return m_steps; }
  [[nodiscard]] bool in_step() const { return m_in_step; }
  /// Whether the last begin_step chose BDF2.
  [[nodiscard]] bool bdf2_step() const { return m_bdf2; }

  /// The pose of a state vector S (alpha = alpha_0 + S[2]).
  [[nodiscard]] Pose pose_of(const Vector& s) const {
    return Pose{.h = s[0], .alpha = m_alpha0 + s[2], .h_dot = s[1], .alpha_dot = s[3]};
  }
  /// The state vector of a pose.
  [[nodiscard]] Vector state_of(const Pose& p) const { return Vector(p.h, p.h_dot, p.alpha - m_alpha0, p.alpha_dot); }

  /// A new initial condition (between steps): S = s, then start(time()) (history and step count reset).
  void set_state(const Vector& s) {
    require(!m_in_step, "PitchPlunge2Dof: set_state inside a step");
    require(s.allFinite(), "PitchPlunge2Dof: set_state with a non-finite state");
    m_state = s;
    start(time());
  }
  void set_state(const Pose& p) { set_state(state_of(p)); }

  /// The checkpoint of the current history (between steps).
  [[nodiscard]] Checkpoint checkpoint() const {
    require(!m_in_step, "PitchPlunge2Dof: checkpoint inside a step (take it after end_step)");
    return Checkpoint{.state = m_state, .state_n = m_state_n, .state_nm1 = m_state_nm1,
                      .bdf2_available = m_bdf2_available, .steps = m_steps, .time = m_time, .dt = m_last_dt};
  }
  /// Continues from a checkpoint (instead of start()): the following steps reproduce the run that
  /// wrote it bitwise, given the same parameters, alpha_0 and dtau.
  void restore(const Checkpoint& c) {
    require(c.state.allFinite() && c.state_n.allFinite() && c.state_nm1.allFinite() && std::isfinite(c.time),
            "PitchPlunge2Dof: restore from a non-finite checkpoint");
    require(c.steps >= 0, "PitchPlunge2Dof: restore with a negative step count");
    require(!c.bdf2_available || (std::isfinite(c.dt) && c.dt > 0),
            "PitchPlunge2Dof: restore with BDF2 available needs the last dt > 0");
    m_state = c.state;
    m_state_n = c.state_n;
    m_state_nm1 = c.state_nm1;
    m_bdf2_available = c.bdf2_available;
    m_steps = c.steps;
    m_time = c.time;
    m_last_dt = c.dt;
    m_dt = 0;
    m_in_step = false;
  }

 private:
  Parameters m_p;
  Real m_alpha0 = 0;
  Real m_dtau = std::numeric_limits<Real>::infinity();
  Matrix m_mass = Matrix::Identity();
  Matrix m_stiffness = Matrix::Zero();
  Vector m_state = Vector::Zero();      // S^{n+1,m} inside a step, S^n between steps
  Vector m_state_n = Vector::Zero();    // S^n
  Vector m_state_nm1 = Vector::Zero();  // S^{n-1}
  bool m_bdf2_available = false;
  bool m_bdf2 = false;
  bool m_in_step = false;
  Index m_steps = 0;
  Real m_time = 0;     // t^n
  Real m_dt = 0;       // the open step's dt, 0 between steps
  Real m_last_dt = 0;  // dt of the last completed step
  Real m_a0 = 1, m_a1 = 1, m_a2 = 0;
  Eigen::PartialPivLU<Matrix> m_lu;
};

}  // namespace hilde::structure
