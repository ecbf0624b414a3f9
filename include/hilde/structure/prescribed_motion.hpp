// Prescribed (forced) harmonic pitch and plunge, the same frequency for both:
//   alpha(t) = alpha_mean + alpha_amp sin(omega t + alpha_phase),
//   h(t)     = h_mean     + h_amp     sin(omega t + h_phase),
// with the exact rates alpha_dot = omega alpha_amp cos(omega t + alpha_phase) (likewise h_dot).
// t in units of c/U_inf, omega per c/U_inf (reduced frequency k = omega c / (2 U_inf) = omega / 2),
// angles and phases in radians, h / chord positive up. Also the forced start-up of the authors'
// code (docs/references.md: h = 0, alpha = alpha_0 + 1 deg sin(k t) for the first steps) is one of these.
#pragma once

#include <cmath>
#include <string>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"
#include "hilde/structure/concepts.hpp"

namespace hilde::structure {

/// Parameters of PrescribedMotion (see the file comment for the formulas).
struct PrescribedMotionParameters {
  Real omega = 0;        ///< circular frequency (per c/U_inf), >= 0
  Real alpha_mean = 0;   ///< radians
  Real alpha_amp = 0;    ///< radians, >= 0
  Real alpha_phase = 0;  ///< radians
  Real h_mean = 0;       ///< plunge / chord
  Real h_amp = 0;        ///< plunge / chord, >= 0
  Real h_phase = 0;      ///< radians

  /// Throws std::invalid_argument naming the first parameter that is not finite, or a negative
  /// omega or amplitude.
  void validate() const {
    auto finite = [](Real v, const char* name) {
      require(std::isfinite(v), std::string("PrescribedMotionParameters: ") + name + " must be finite, got " +
                                    std::to_string(v));
    };
    auto non_negative = [&](Real v, const char* name) {
      finite(v, name);
      require(v >= 0, std::string("PrescribedMotionParameters: ") + name + " must be >= 0, got " + std::to_string(v));
    };
    non_negative(omega, "omega");
    finite(alpha_mean, "alpha_mean");
    non_negative(alpha_amp, "alpha_amp");
    finite(alpha_phase, "alpha_phase");
    finite(h_mean, "h_mean");
    non_negative(h_amp, "h_amp");
    finite(h_phase, "h_phase");
  }
};

/// Forced harmonic motion. pose() is the motion at the end of the current step, t^n + dt, once
/// begin_step(dt, .) was called, and at t^n between steps; it does not depend on the loads.
class PrescribedMotion {
 public:
  using Parameters = PrescribedMotionParameters;
  static constexpr bool dynamic = false;

  /// \param p  motion (validated here)
  /// \param t0 initial time (start() sets it again)
  explicit PrescribedMotion(const Parameters& p, Real t0 = 0) : m_p(p), m_time(t0) {
    p.validate();
    require(std::isfinite(t0), "PrescribedMotion: t0 must be finite, got " + std::to_string(t0));
  }

  [[nodiscard]] const Parameters& parameters() const { return m_p; }

  /// The pose at any time t (plain values; no state involved).
  [[nodiscard]] Pose pose_at(Real t) const {
    const Real pa = m_p.omega * t + m_p.alpha_phase;
    const Real ph = m_p.omega * t + m_p.h_phase;
    return Pose{.h = m_p.h_mean + m_p.h_amp * std::sin(ph),
                .alpha = m_p.alpha_mean + m_p.alpha_amp * std::sin(pa),
                .h_dot = m_p.omega * m_p.h_amp * std::cos(ph),
                .alpha_dot = m_p.omega * m_p.alpha_amp * std::cos(pa)};
  }

  /// Sets the time to t0 (a restart continues from the time it saved: start(saved time)).
  void start(Real t0) {
    require(std::isfinite(t0), "PrescribedMotion: t0 must be finite, got " + std::to_string(t0));
    m_time = t0;
    m_dt = 0;
  }
  /// Opens the step t^n -> t^n + dt (dt > 0); calling it again before end_step replaces dt.
  void begin_step(Real dt, bool /*bdf2*/) {
    require(std::isfinite(dt) && dt > 0, "PrescribedMotion: dt must be > 0, got " + std::to_string(dt));
    m_dt = dt;
  }
  /// No dynamics: nothing to update, residual 0.
  Real pseudo_iteration(const Loads& /*loads*/) { return 0; }
  /// t^{n+1} = t^n + dt.
  void end_step() {
    m_time = time();
    m_dt = 0;
  }

  /// The time of pose(): t^n + dt inside a step, t^n between steps.
  [[nodiscard]] Real time() const { return m_time + m_dt; }
  [[nodiscard]] Pose pose() const { return pose_at(time()); }

 private:
  Parameters m_p;
  Real m_time = 0;  ///< t^n
  Real m_dt = 0;    ///< the open step's dt, 0 between steps
};

}  // namespace hilde::structure
