// The physical-time levels of BDF1/BDF2 dual time stepping (paper eq. 40): the kept levels Q^n and
// Q^{n-1}, the coefficients of the step being taken, the time and the step count. A policy on
// plain values: any default-constructible, copyable State (a double, a std::vector, a solver's
// block fields) works; the state being iterated stays with its owner, which hands it in at the
// start and end of a step.
//
//   dQ/dt at n+1 ~ (a0 Q^{n+1} - a1 Q^n + a2 Q^{n-1}) / dt,
//   BDF1: (a0, a1, a2) = (1, 1, 0);  BDF2 (constant dt): (3/2, 2, 1/2).
//
// The first step after start() is BDF1 (no level n-1 yet); later steps BDF2 when asked for.
#pragma once

#include <array>
#include <utility>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"

namespace hilde::time {

/// Coefficients (a0, a1, a2) of the BDF time derivative (a0 Q^{n+1} - a1 Q^n + a2 Q^{n-1}) / dt.
using BdfCoefficients = std::array<Real, 3>;
inline constexpr BdfCoefficients bdf1_coefficients{1.0, 1.0, 0.0};
inline constexpr BdfCoefficients bdf2_coefficients{1.5, 2.0, 0.5};

/// The BDF time derivative of one value: (a0 u - a1 qn + a2 qnm1) / dt.
[[nodiscard]] constexpr Real bdf_derivative(const BdfCoefficients& a, Real dt, Real u, Real qn, Real qnm1 = 0) {
  return (a[0] * u - a[1] * qn + a[2] * qnm1) / dt;
}

/// The levels of a BDF1/BDF2 physical-time history (see the file comment).
template <class State>
class BdfLevels {
 public:
  /// Starts the history at u, time t0, step 0: the next step is BDF1.
  void start(const State& u, Real t0 = 0) {
    m_qn = u;
    m_has_qn = true;
    m_has_qnm1 = false;
    m_time = t0;
    m_steps = 0;
  }
  /// Whether start() (or restore with a level n) has been called.
  [[nodiscard]] bool started() const { return m_has_qn; }

  /// Begins step n -> n+1 of size dt from the current state u: starts the history at u (time 0)
  /// when it has not been started; BDF2 when `bdf2` and level n-1 exists, else BDF1. Returns the
  /// step's coefficients.
  const BdfCoefficients& begin_step(const State& u, Real dt, bool bdf2) {
    require(dt > 0, "BdfLevels::begin_step: dt must be > 0");
    if (!started()) start(u);
    m_coefficients = bdf2 && m_has_qnm1 ? bdf2_coefficients : bdf1_coefficients;
    m_dt = dt;
    m_in_step = true;
    return m_coefficients;
  }
  /// Ends the current step: u becomes level n+1, the time advances by dt.
  void end_step(const State& u) {
    require(m_in_step, "BdfLevels::end_step: no step begun");
    m_qnm1 = std::move(m_qn);
    m_has_qnm1 = true;
    m_qn = u;
    m_time += m_dt;
    ++m_steps;
    m_in_step = false;
  }
  /// Gives up the current step: u goes back to level n (which a step never changes).
  void abandon(State& u) {
    require(m_in_step && started(), "BdfLevels::abandon: no step begun");
    u = m_qn;
    m_in_step = false;
  }

  [[nodiscard]] bool in_step() const { return m_in_step; }
  /// The coefficients of the current (or last) step.
  [[nodiscard]] const BdfCoefficients& coefficients() const { return m_coefficients; }
  /// Whether the current (or last) step is BDF2, i.e. reads level n-1.
  [[nodiscard]] bool second_order() const { return m_coefficients[2] != 0; }
  /// The size of the current (or last) step.
  [[nodiscard]] Real dt() const { return m_dt; }
  [[nodiscard]] Real time() const { return m_time; }
  [[nodiscard]] Index steps() const { return m_steps; }
  /// Level n (started() must hold).
  [[nodiscard]] const State& level_n() const {
    require(started(), "BdfLevels::level_n: the history has not been started");
    return m_qn;
  }
  /// Level n-1, or nullptr before the second level exists.
  [[nodiscard]] const State* level_nm1() const { return m_has_qnm1 ? &m_qnm1 : nullptr; }

  /// For checkpoints: the kept levels (with whether they exist), the time and the step count.
  struct Checkpoint {
    State qn{}, qnm1{};
    bool has_qn = false, has_qnm1 = false;
    Real time = 0;
    Index steps = 0;
  };
  [[nodiscard]] Checkpoint checkpoint() const {
    require(!m_in_step, "BdfLevels::checkpoint: inside a step");
    return Checkpoint{m_qn, m_qnm1, m_has_qn, m_has_qnm1, m_time, m_steps};
  }
  /// Continues from a checkpoint (outside a step): the next step is the one that would have
  /// followed it, bit for bit.
  void restore(Checkpoint c) {
    require(c.has_qn || !c.has_qnm1, "BdfLevels::restore: a level n-1 without a level n");
    m_qn = std::move(c.qn);
    m_qnm1 = std::move(c.qnm1);
    m_has_qn = c.has_qn;
    m_has_qnm1 = c.has_qnm1;
    m_time = c.time;
    m_steps = c.steps;
    m_in_step = false;
  }

 private:
  State m_qn{}, m_qnm1{};  ///< levels n and n-1 (meaningful when m_has_qn, m_has_qnm1)
  bool m_has_qn = false, m_has_qnm1 = false;
  BdfCoefficients m_coefficients = bdf1_coefficients;
  Real m_dt = 1;
  Real m_time = 0;
  Index m_steps = 0;
  bool m_in_step = false;
};

}  // namespace hilde::time
