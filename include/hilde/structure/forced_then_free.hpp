// A forced start-up followed by the free structure, as one structural model: the first
// `forced_steps` physical steps follow a model that does not respond to the loads (typically
// structure::PrescribedMotion: the authors' start-up h = 0, alpha = alpha_0 + 1 deg sin(k t), or a
// rigid pose: zero amplitudes), then the free model (structure::PitchPlunge2Dof) is released at the
// forced model's pose and rates and integrates its equations of motion from there. A coupler
// (coupling::FluidStructure) sees one model: it asks responds_to_loads() after begin_step, so the
// forced steps run as a prescribed motion would and the free ones fully coupled.
//
//   ForcedThenFree st(PrescribedMotion(startup), PitchPlunge2Dof(p, alpha0, pose), 200);
//   FluidStructure<Flow, decltype(st)> coupled(flow, st, options);
//
// forced_steps = 0 releases at once (the free model from its own initial pose); forced_steps =
// ForcedThenFree::never keeps the forced model for the whole run. Restarts: checkpoint() between
// steps and restore() give the run that wrote it bit for bit.
#pragma once

#include <concepts>
#include <limits>
#include <string>
#include <utility>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"
#include "hilde/structure/concepts.hpp"

namespace hilde::structure {

/// What the free model of ForcedThenFree must offer beyond a StructuralModel: being placed at a pose
/// (set_state, between steps: its history starts there) and a checkpoint of its history.
template <class S>
concept ReleasableModel = StructuralModel<S> && requires(S s, const S cs, const Pose& p) {
  s.set_state(p);
  typename S::Checkpoint;
  { cs.checkpoint() } -> std::same_as<typename S::Checkpoint>;
  s.restore(cs.checkpoint());
};

/// A forced model for `forced_steps` steps, then the free one released at its pose (file comment).
/// \tparam Forced a StructuralModel with time() (t^n between steps) whose start(t) resumes it at t
/// \tparam Free   a ReleasableModel
template <StructuralModel Forced, ReleasableModel Free>
  requires requires(const Forced& f) {
    { f.time() } -> std::convertible_to<Real>;
  }
class ForcedThenFree {
 public:
  static constexpr bool dynamic = Forced::dynamic || Free::dynamic;
  /// forced_steps for a run that never releases the free model
  static constexpr Index never = std::numeric_limits<Index>::max();

  /// Everything a restart needs (between steps): whether the free model is released, the steps
  /// since start(), the forced model's time t^n and the free model's checkpoint.
  struct Checkpoint {
    bool released = false;
    Index steps = 0;
    Real time = 0;
    typename Free::Checkpoint free{};
  };

  ForcedThenFree(Forced forced, Free free, Index forced_steps)
      : m_forced(std::move(forced)), m_free(std::move(free)), m_forced_steps(forced_steps),
        m_released(forced_steps == 0) {
    require(forced_steps >= 0, "ForcedThenFree: forced_steps must be >= 0, got " + std::to_string(forced_steps));
  }

  // --- the StructuralModel interface -----------------------------------------------------------
  /// Starts a physical-time history at t0: the forced model for the first forced_steps steps (the
  /// free one at once when forced_steps = 0).
  void start(Real t0) {
    m_steps = 0;
    m_released = m_forced_steps == 0;
    if (m_released)
      m_free.start(t0);
    else
      m_forced.start(t0);
  }
  /// Opens a step; the first step after the forced ones first releases the free model at the
  /// forced model's pose (its history starts there: that step is BDF1).
  void begin_step(Real dt, bool bdf2) {
    if (!m_released && m_steps >= m_forced_steps) release();
    if (m_released)
      m_free.begin_step(dt, bdf2);
    else
      m_forced.begin_step(dt, bdf2);
  }
  Real pseudo_iteration(const Loads& loads) {
    return m_released ? m_free.pseudo_iteration(loads) : m_forced.pseudo_iteration(loads);
  }
  void end_step() {
    if (m_released)
      m_free.end_step();
    else
      m_forced.end_step();
    ++m_steps;
  }
  [[nodiscard]] Pose pose() const { return m_released ? m_free.pose() : m_forced.pose(); }
  /// Whether the pose of the open step depends on the loads (the coupler iterates the structure
  /// with the flow then): the active model's `dynamic`. Asked after begin_step.
  [[nodiscard]] bool responds_to_loads() const { return m_released ? Free::dynamic : Forced::dynamic; }
  /// The free model's extrapolated start (DualTimeOptions::extrapolate), when it offers one.
  void extrapolate()
    requires requires(Free f) { f.extrapolate(); }
  {
    if (m_released) m_free.extrapolate();
  }

  // --- the phases -------------------------------------------------------------------------------
  [[nodiscard]] bool released() const { return m_released; }
  [[nodiscard]] Index steps() const { return m_steps; }
  [[nodiscard]] Index forced_steps() const { return m_forced_steps; }
  /// The pose the free model was released at in this run (zero before a release, or when the run
  /// was restored past it).
  [[nodiscard]] const Pose& release_pose() const { return m_release_pose; }
  [[nodiscard]] const Forced& forced() const { return m_forced; }
  [[nodiscard]] const Free& free() const { return m_free; }
  /// The free model, e.g. for its own analysis (wind-off frequencies); placing it or stepping it
  /// directly bypasses the sequence.
  [[nodiscard]] Free& free() { return m_free; }

  [[nodiscard]] Checkpoint checkpoint() const {
    return Checkpoint{.released = m_released, .steps = m_steps, .time = m_forced.time(), .free = m_free.checkpoint()};
  }
  /// Continues from a checkpoint (instead of start()). The free model's checkpoint is restored in
  /// either phase (before the release it is its unstarted initial state, kept for the file).
  void restore(const Checkpoint& c) {
    require(c.steps >= 0, "ForcedThenFree: restore with a negative step count");
    require(c.released || c.steps <= m_forced_steps,
            "ForcedThenFree: restore of a forced phase past its forced_steps (" + std::to_string(c.steps) + " > " +
                std::to_string(m_forced_steps) + ")");
    m_steps = c.steps;
    m_released = c.released;
    m_free.restore(c.free);
    if (!m_released) m_forced.start(c.time);
  }

 private:
  void release() {
    m_release_pose = m_forced.pose();
    m_free.set_state(m_release_pose);
    m_free.start(m_forced.time());
    m_released = true;
  }

  Forced m_forced;
  Free m_free;
  Index m_forced_steps = 0;
  bool m_released = false;
  Index m_steps = 0;
  Pose m_release_pose{};
};

}  // namespace hilde::structure
