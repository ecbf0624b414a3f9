// structure::ForcedThenFree (the forced start-up, then the free 2-DOF structure, as one model):
// the same poses bit for bit as the two models run one after the other by hand, the response to
// the loads switching at the release, checkpoint and restore on both sides of it, the limits
// (release at once, never) and the errors.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "hilde/structure/forced_then_free.hpp"
#include "hilde/structure/pitch_plunge_2dof.hpp"
#include "hilde/structure/prescribed_motion.hpp"

using namespace hilde;
using structure::Loads;
using structure::PitchPlunge2Dof;
using structure::PitchPlungeParameters;
using structure::Pose;
using structure::PrescribedMotion;
using Sequence = structure::ForcedThenFree<PrescribedMotion, PitchPlunge2Dof>;

static_assert(structure::StructuralModel<Sequence>);
static_assert(structure::ReleasableModel<PitchPlunge2Dof>);
static_assert(!structure::ReleasableModel<PrescribedMotion>);  // no state to place, no checkpoint

namespace {

constexpr Real deg = std::numbers::pi / 180, dt = 0.05, alpha0 = 0.75 * deg;

/// Quasi-steady loads of a pose (pitch and plunge rate), enough to move the free model.
Loads loads_of(const Pose& p) { return {.cl = 6.0 * (p.alpha + 0.5 * p.h_dot), .cm = -0.1 * p.alpha}; }

/// The authors' start-up: h = 0, alpha = alpha_0 + 1 deg sin(0.2 t).
PrescribedMotion startup() {
  structure::PrescribedMotionParameters mp;
  mp.omega = 0.2;
  mp.alpha_mean = alpha0;
  mp.alpha_amp = 1 * deg;
  return PrescribedMotion(mp);
}
PitchPlunge2Dof free_model() {
  return PitchPlunge2Dof(PitchPlungeParameters::nlr7301_m0768(), alpha0, Pose{.h = 0.002, .alpha = alpha0});
}

/// One step as a fully coupled loop drives a model (structure/concepts.hpp): iterations with the
/// loads of the latest pose until the residual is small; a model that does not respond once.
template <class M>
Pose step(M& m, bool& responded) {
  m.begin_step(dt, true);
  if constexpr (requires { m.responds_to_loads(); })
    responded = m.responds_to_loads();
  else
    responded = M::dynamic;
  for (int k = 0; k < 200; ++k)
    if (m.pseudo_iteration(loads_of(m.pose())) < 1e-13 || !responded) break;
  m.end_step();
  return m.pose();
}

bool same(const Pose& a, const Pose& b) {
  return a.h == b.h && a.alpha == b.alpha && a.h_dot == b.h_dot && a.alpha_dot == b.alpha_dot;
}

}  // namespace

TEST_CASE("ForcedThenFree: the forced steps, then the free model released at the forced pose, bit for bit",
          "[structure]") {
  constexpr int forced_steps = 4, steps = 12;
  Sequence seq(startup(), free_model(), forced_steps);
  CHECK_FALSE(seq.released());
  CHECK(same(seq.pose(), startup().pose()));  // before start: the forced model's pose at t = 0
  seq.start(0);

  // by hand: the start-up for 4 steps, then a free model placed at its pose and started there
  PrescribedMotion forced = startup();
  forced.start(0);
  PitchPlunge2Dof free = free_model();
  bool responded = false, by_hand_responded = false;
  Pose released_at{};
  for (int n = 1; n <= steps; ++n) {
    CAPTURE(n);
    Pose by_hand;
    if (n <= forced_steps) {
      by_hand = step(forced, by_hand_responded);
    } else {
      if (n == forced_steps + 1) {
        released_at = forced.pose();
        free.set_state(released_at);
        free.start(forced.time());
      }
      by_hand = step(free, by_hand_responded);
    }
    const Pose p = step(seq, responded);
    CHECK(responded == by_hand_responded);
    CHECK(responded == (n > forced_steps));
    REQUIRE(same(p, by_hand));
    CHECK(seq.released() == (n > forced_steps));
    CHECK(seq.steps() == n);
  }
  CHECK(same(seq.release_pose(), released_at));
  CHECK(std::abs(released_at.alpha - alpha0 - 1 * deg * std::sin(0.2 * forced_steps * dt)) < 1e-15);
  CHECK(seq.release_pose().h == 0);
  CHECK(seq.pose().h != 0);  // the free model moved under the loads
  CHECK(seq.free().steps() == steps - forced_steps);
}

TEST_CASE("ForcedThenFree: checkpoint and restore before, at and after the release continue bit for bit",
          "[structure]") {
  constexpr int forced_steps = 3;
  for (const int before : {1, 3, 6}) {
    CAPTURE(before);
    Sequence a(startup(), free_model(), forced_steps);
    a.start(0);
    bool r = false;
    for (int n = 0; n < before; ++n) step(a, r);
    const Sequence::Checkpoint ck = a.checkpoint();
    CHECK(ck.steps == before);
    CHECK(ck.released == (before > forced_steps));
    std::vector<Pose> reference;
    for (int n = 0; n < 6; ++n) reference.push_back(step(a, r));

    Sequence b(startup(), free_model(), forced_steps);
    b.start(0);
    for (int n = 0; n < 5; ++n) step(b, r);  // elsewhere, released
    b.restore(ck);
    CHECK(b.released() == ck.released);
    for (int n = 0; n < 6; ++n) {
      CAPTURE(n);
      REQUIRE(same(step(b, r), reference[std::size_t(n)]));
    }
  }
}

TEST_CASE("ForcedThenFree: released at once, never released, and the errors", "[structure]") {
  bool r = false;
  Sequence at_once(startup(), free_model(), 0);
  CHECK(at_once.released());
  at_once.start(0);
  PitchPlunge2Dof alone = free_model();
  alone.start(0);
  for (int n = 0; n < 5; ++n) REQUIRE(same(step(at_once, r), step(alone, r)));

  Sequence never(startup(), free_model(), Sequence::never);
  never.start(0);
  PrescribedMotion forced = startup();
  forced.start(0);
  for (int n = 1; n <= 5; ++n) {
    REQUIRE(same(step(never, r), step(forced, r)));
    CHECK_FALSE(r);
  }
  CHECK_FALSE(never.released());

  CHECK_THROWS_WITH(Sequence(startup(), free_model(), -1), Catch::Contains("forced_steps must be >= 0"));
  Sequence short_start(startup(), free_model(), 2);
  auto ck = never.checkpoint();  // 5 forced steps: more than this sequence forces
  CHECK_THROWS_WITH(short_start.restore(ck), Catch::Contains("past its forced_steps"));
}
