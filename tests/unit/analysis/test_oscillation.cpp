// LCO post-processing (hilde/analysis/oscillation.hpp, docs/lco_analysis.md) on synthetic
// histories of known frequency, amplitudes, means and phase, shaped like the paper's Case E at
// M = 0.768 (Table 3): h = 0.0032 + 0.0027 sin(w t) (chords), alpha = -0.05 + 0.2287 sin(w t + 172 deg)
// (degrees), w = 0.26 per c/U_inf, dt = 0.01 like the solver. Tolerances are stated at each check;
// the errors measured when they were set are in the comments (about 100x below the tolerance for
// exact signals, a few x for noisy ones).
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "hilde/analysis/oscillation.hpp"

using namespace hilde;
using namespace hilde::analysis;

namespace {

constexpr Real pi = std::numbers::pi;
constexpr Real deg = pi / 180;
constexpr Real omega = 0.26;
constexpr Real period = 2 * pi / omega;  // 24.166 c/U_inf
constexpr Real h_mean = 0.0032, h_amp = 0.0027;
constexpr Real a_mean = -0.05, a_amp = 0.2287;  // degrees
constexpr Real cl_mean = 0.2803, cl_amp = 0.03, cm_mean = -0.0816, cm_amp = 0.004;

struct History {
  std::vector<Real> t, h, alpha, cl, cm;
};

struct Shape {
  Real t_end = 40.5 * period;
  Real dt = 0.01;
  std::function<Real(Real)> envelope = [](Real) { return 1.0; };
  Real phase_deg = 172;                     ///< alpha relative to h (alpha leads)
  std::function<Real(Real)> phase_wobble{};  ///< extra alpha phase (deg) as a function of t
  Real jitter = 0;                          ///< sample times k dt + jitter dt U(-1, 1)
  Real noise = 0;                           ///< Gaussian noise, standard deviation / amplitude
};

History make(const Shape& s) {
  History r;
  std::mt19937 gen(20240611);
  std::uniform_real_distribution<Real> uniform(-1, 1);
  std::normal_distribution<Real> normal(0, 1);
  for (long k = 0; static_cast<Real>(k) * s.dt <= s.t_end; ++k) {
    const Real t = static_cast<Real>(k) * s.dt + (k > 0 ? s.jitter * s.dt * uniform(gen) : 0);
    const Real e = s.envelope(t);
    const Real ph = s.phase_deg + (s.phase_wobble ? s.phase_wobble(t) : 0);
    r.t.push_back(t);
    r.h.push_back(h_mean + e * h_amp * std::sin(omega * t) + s.noise * h_amp * normal(gen));
    r.alpha.push_back(a_mean + e * a_amp * std::sin(omega * t + ph * deg) + s.noise * a_amp * normal(gen));
    r.cl.push_back(cl_mean + e * cl_amp * std::sin(omega * t + 100 * deg));
    r.cm.push_back(cm_mean + e * cm_amp * std::sin(omega * t - 60 * deg));
  }
  return r;
}

OscillationAnalysis analyse(const History& r, const OscillationOptions& o = {}) {
  return analyse_oscillation(r.t, r.h, r.alpha, r.cl, r.cm, o);
}

/// Complete cycles of alpha = sin(w t + phi) on [0, t_end]: up-crossings at w t = 2 pi k - phi, k >= 1.
std::size_t expected_cycles(Real t_end, Real phase_deg = 172) {
  return static_cast<std::size_t>(std::floor((omega * t_end + phase_deg * deg) / (2 * pi))) - 1;
}

Real rel(Real value, Real exact) { return std::abs(value / exact - 1); }

/// Largest per-cycle errors against the steady signals.
struct Errors {
  Real period = 0, h_amp = 0, a_amp = 0, h_mean = 0, a_mean = 0, phase = 0, start = 0;
};
Errors cycle_errors(const OscillationAnalysis& r, Real phase_deg = 172) {
  Errors e;
  for (std::size_t k = 0; k < r.cycles.size(); ++k) {
    const Cycle& c = r.cycles[k];
    e.period = std::max(e.period, rel(c.period, period));
    e.h_amp = std::max(e.h_amp, rel(c.h.amplitude, h_amp));
    e.a_amp = std::max(e.a_amp, rel(c.alpha.amplitude, a_amp));
    e.h_mean = std::max(e.h_mean, std::abs(c.h.mean - h_mean) / h_amp);
    e.a_mean = std::max(e.a_mean, std::abs(c.alpha.mean - a_mean) / a_amp);
    e.phase = std::max(e.phase, std::abs(detail::wrap_deg(c.phase_deg - phase_deg)));
    const Real start = (2 * pi * static_cast<Real>(k + 1) - phase_deg * deg) / omega;
    e.start = std::max(e.start, std::abs(c.t_start - start) / period);
  }
  return e;
}

}  // namespace

TEST_CASE("Steady LCO at dt = 0.01: cycles, period, amplitudes, means, phase", "[analysis]") {
  const History hist = make({});
  const OscillationAnalysis r = analyse(hist);
  REQUIRE(r.cycles.size() == expected_cycles(40.5 * period));  // 39
  CHECK(r.status == OscillationStatus::converged);
  CHECK(r.converged);
  CHECK(r.has_cl);
  CHECK(r.has_cm);
  CHECK(r.lco_cycles == 3);
  const Errors e = cycle_errors(r);
  INFO("period " << e.period << " h " << e.h_amp << " alpha " << e.a_amp << " means " << e.h_mean << ", " << e.a_mean
                 << " phase " << e.phase << " start " << e.start);
  CHECK(e.period < 1e-8);   // measured 9e-11
  CHECK(e.start < 1e-8);    // crossing times, fraction of a period
  CHECK(e.h_amp < 1e-9);    // measured 6e-13
  CHECK(e.a_amp < 1e-9);
  CHECK(e.h_mean < 1e-9);   // measured 2e-11 (of the amplitude)
  CHECK(e.a_mean < 1e-9);
  CHECK(e.phase < 1e-6);    // degrees; measured 7e-9
  CHECK(rel(r.window_period, period) < 1e-8);

  const Cycle& lco = r.lco;
  CHECK(lco.t_end == r.cycles.back().t_end);
  CHECK(lco.t_start == r.cycles[r.cycles.size() - 3].t_start);
  CHECK(rel(lco.frequency, 1 / period) < 1e-9);      // 1 / period, not omega
  CHECK(rel(lco.frequency * 2 * pi, omega) < 1e-9);
  CHECK(rel(lco.h.amplitude, h_amp) < 1e-9);
  CHECK(rel(lco.alpha.amplitude, a_amp) < 1e-9);
  CHECK(rel(lco.cl.amplitude, cl_amp) < 1e-9);
  CHECK(rel(lco.cm.amplitude, cm_amp) < 1e-9);
  CHECK(std::abs(lco.h.mean - h_mean) < 1e-9 * h_amp);
  CHECK(std::abs(lco.alpha.mean - a_mean) < 1e-9 * a_amp);
  CHECK(std::abs(lco.cl.mean - cl_mean) < 1e-9 * cl_amp);
  CHECK(std::abs(lco.cm.mean - cm_mean) < 1e-9 * cm_amp);
  CHECK(std::abs(lco.h.max - (h_mean + h_amp)) < 1e-9 * h_amp);
  CHECK(std::abs(lco.h.min - (h_mean - h_amp)) < 1e-9 * h_amp);
  CHECK(lco.phase_deg == Approx(172).margin(1e-6));
  // fundamentals relative to the cycle start (alpha's up-crossing): alpha at 0 deg, h at -172 deg
  CHECK(lco.alpha.fundamental_phase_deg == Approx(0).margin(1e-6));
  CHECK(lco.h.fundamental_phase_deg == Approx(-172).margin(1e-6));
  CHECK(lco.cl.fundamental_phase_deg == Approx(100 - 172).margin(1e-6));
  CHECK(rel(lco.h.fundamental_amplitude, h_amp) < 1e-6);  // trapezoid of s cos: O((w dt)^2)
  CHECK(rel(lco.alpha.fundamental_amplitude, a_amp) < 1e-6);
  CHECK(std::abs(r.last_relative_change) < 1e-10);
  CHECK(std::abs(r.last_relative_change_h) < 1e-10);
  CHECK(std::abs(r.growth_rate) < 1e-10);
  // Hz at the paper's scaling: f U_inf / c = 0.26 / (2 pi) * 254.5 / 0.3 = 35.1 Hz
  CHECK(lco.frequency * 254.5 / 0.3 == Approx(35.104).epsilon(1e-4));
}

TEST_CASE("Phase sign: alpha lagging h gives a negative phase", "[analysis]") {
  Shape s;
  s.phase_deg = -30;
  const OscillationAnalysis r = analyse(make(s));
  // alpha = sin(w t - 30 deg) starts below the band, so its crossing at w t = 30 deg counts:
  // 41 crossings (w t = 30 deg + 2 pi k, k = 0 .. 40), 40 cycles
  REQUIRE(r.cycles.size() == 40);
  CHECK(r.cycles.front().t_start == Approx(30 * deg / omega).epsilon(1e-9));
  CHECK(r.lco.phase_deg == Approx(-30).margin(1e-6));
  CHECK(r.converged);
}

TEST_CASE("Non-uniform and coarse sampling", "[analysis]") {
  SECTION("dt = 0.01 with sample times jittered by +-0.4 dt") {
    Shape s;
    s.jitter = 0.4;
    const OscillationAnalysis r = analyse(make(s));
    REQUIRE(r.cycles.size() == expected_cycles(s.t_end));
    CHECK(r.converged);
    const Errors e = cycle_errors(r);
    INFO("period " << e.period << " h " << e.h_amp << " alpha " << e.a_amp << " means " << e.h_mean << ", "
                   << e.a_mean << " phase " << e.phase);
    CHECK(e.period < 1e-7);  // measured 2e-9
    CHECK(e.h_amp < 1e-9);   // measured 1e-12
    CHECK(e.a_amp < 1e-9);
    CHECK(e.h_mean < 1e-7);  // measured 1e-8
    CHECK(e.a_mean < 1e-7);
    CHECK(e.phase < 1e-5);   // measured 5e-7 deg
  }
  SECTION("dt = 0.5: 48 samples per period") {
    Shape s;
    s.dt = 0.5;
    const OscillationAnalysis r = analyse(make(s));
    REQUIRE(r.cycles.size() == expected_cycles(s.t_end));
    const Errors e = cycle_errors(r);
    INFO("period " << e.period << " h " << e.h_amp << " alpha " << e.a_amp << " phase " << e.phase);
    CHECK(e.period < 1e-4);  // measured 1.1e-5
    CHECK(e.h_amp < 5e-5);   // measured 4.4e-6 (parabola refinement)
    CHECK(e.a_amp < 5e-5);   // measured 4.9e-6
    CHECK(e.phase < 1e-2);   // measured 8.5e-4 deg
    CHECK(rel(r.lco.frequency, 1 / period) < 1e-6);
  }
}

TEST_CASE("Growing then saturating envelope (Landau): growing, then converged to the saturated LCO", "[analysis]") {
  // A(t) = 1 / sqrt(1 + (1/A0^2 - 1) exp(-2 sigma t)), A0 = 1e-3, sigma = 0.02: saturated by t ~ 800
  Shape s;
  s.envelope = [](Real t) {
    const Real a0 = 1e-3, sigma = 0.02;
    return 1 / std::sqrt(1 + (1 / (a0 * a0) - 1) * std::exp(-2 * sigma * t));
  };
  SECTION("record up to t = 350: still growing") {
    s.t_end = 350;
    const OscillationAnalysis r = analyse(make(s));
    REQUIRE(r.cycles.size() == expected_cycles(s.t_end));  // the 1e-3 cycles at the start count too
    CHECK(r.status == OscillationStatus::growing);
    CHECK_FALSE(r.converged);
    CHECK(r.last_relative_change > 0.1);  // measured 0.333
    CHECK(r.growth_rate > 0);
    CHECK(r.growth_rate < 0.02);  // below the linear rate sigma, saturation has begun: measured 0.0183
  }
  SECTION("record up to t = 1500: converged") {
    s.t_end = 1500;
    const OscillationAnalysis r = analyse(make(s));
    REQUIRE(r.cycles.size() == expected_cycles(s.t_end));
    CHECK(r.status == OscillationStatus::converged);
    CHECK(rel(r.lco.h.amplitude, h_amp) < 1e-9);
    CHECK(rel(r.lco.alpha.amplitude, a_amp) < 1e-9);
    CHECK(rel(r.lco.frequency, 1 / period) < 1e-9);
    CHECK(r.lco.phase_deg == Approx(172).margin(1e-6));
    CHECK(std::abs(r.lco.alpha.mean - a_mean) < 1e-9 * a_amp);
    CHECK(std::abs(r.last_relative_change) < 1e-10);
    // while it grew, the first cycles were tiny but detected: the band is relative to the local amplitude
    CHECK(r.cycles.front().alpha.amplitude < 1e-2 * a_amp);
  }
}

TEST_CASE("Exponential growth and decay: status and measured rate", "[analysis]") {
  const Real sigma = 0.002;  // per c/U_inf: 4.7 % per cycle
  const Real per_cycle = 1 - std::exp(-sigma * period);
  SECTION("growing") {
    Shape s;
    s.t_end = 20.5 * period;
    s.envelope = [sigma](Real t) { return std::exp(sigma * t); };
    const OscillationAnalysis r = analyse(make(s));
    REQUIRE(r.cycles.size() == expected_cycles(s.t_end));
    CHECK(r.status == OscillationStatus::growing);
    CHECK(rel(r.growth_rate, sigma) < 1e-6);  // measured 7e-11
    CHECK(r.last_relative_change == Approx(per_cycle).margin(1e-6));  // r = 1 - exp(-sigma T) for growth
    CHECK(r.last_relative_change_h == Approx(per_cycle).margin(1e-6));
    CHECK(rel(r.cycles.back().period, period) < 1e-7);  // the running mean keeps the crossings exact
  }
  SECTION("decaying, still large") {
    Shape s;
    s.t_end = 30.5 * period;
    s.envelope = [sigma](Real t) { return std::exp(-sigma * t); };
    const OscillationAnalysis r = analyse(make(s));
    REQUIRE(r.cycles.size() == expected_cycles(s.t_end));
    CHECK(r.status == OscillationStatus::decaying);
    CHECK(r.tail_amplitude > 0.01 * r.largest_amplitude);  // by rule 5, amplitude falling each cycle
    CHECK(rel(r.growth_rate, -sigma) < 1e-6);
    CHECK(r.last_relative_change == Approx(-per_cycle).margin(1e-6));
  }
  SECTION("decayed to 1e-4 of the start") {
    Shape s;
    s.t_end = 200.5 * period;
    s.envelope = [sigma](Real t) { return std::exp(-sigma * t); };
    const OscillationAnalysis r = analyse(make(s));
    REQUIRE(r.cycles.size() == expected_cycles(s.t_end));
    CHECK(r.status == OscillationStatus::decaying);
    CHECK(r.tail_amplitude < 0.01 * r.largest_amplitude);  // rule 2
    CHECK(rel(r.growth_rate, -sigma) < 1e-6);
  }
  SECTION("died out, then constant") {
    Shape s;
    s.t_end = 60.5 * period;
    s.envelope = [](Real t) { return t < 300 ? std::exp(-0.01 * t) : 0.0; };
    const OscillationAnalysis r = analyse(make(s));
    CHECK(r.status == OscillationStatus::decaying);
    CHECK(r.tail_amplitude == 0);
  }
}

TEST_CASE("Drifting mean (the start-up's static deflection settling): every cycle found", "[analysis]") {
  // alpha's mean falls from alpha_0 = 0.75 to -0.05 deg with time constant 150 (0.8 deg: 3.5
  // amplitudes; 0.13 deg per period at the start); h's mean rises from 0 to 0.0032
  History hist;
  const Real tau = 150;
  for (long k = 0; static_cast<Real>(k) * 0.01 <= 40.5 * period; ++k) {
    const Real t = static_cast<Real>(k) * 0.01, drift = std::exp(-t / tau);
    hist.t.push_back(t);
    hist.h.push_back(h_mean * (1 - drift) + h_amp * std::sin(omega * t));
    hist.alpha.push_back(a_mean + 0.8 * drift + a_amp * std::sin(omega * t + 172 * deg));
  }
  const OscillationAnalysis r = analyse_oscillation(hist.t, hist.h, hist.alpha);
  REQUIRE(r.cycles.size() == expected_cycles(40.5 * period));
  CHECK_FALSE(r.has_cl);
  Real period_err = 0, mean_err = 0;
  for (const Cycle& c : r.cycles) {
    period_err = std::max(period_err, rel(c.period, period));
    // exact time average of the drifting mean over [t_start, t_end] (the sine averages to 0)
    const Real exact = a_mean + 0.8 * tau / c.period * (std::exp(-c.t_start / tau) - std::exp(-c.t_end / tau));
    mean_err = std::max(mean_err, std::abs(c.alpha.mean - exact) / a_amp);
  }
  INFO("period " << period_err << " mean " << mean_err);
  CHECK(period_err < 2e-4);  // measured 8e-5 in the first cycle, 2e-7 in the last
  CHECK(mean_err < 1e-6);    // measured 3e-7
  // half peak-to-peak includes the drift within a cycle: the first cycle reads 12 % high, the last 0.03 %
  CHECK(rel(r.cycles.back().alpha.amplitude, a_amp) < 1e-3);
  CHECK(r.lco.phase_deg == Approx(172).margin(0.01));  // measured 172.0014
}

TEST_CASE("Amplitude modulation (4-cycle beat): not converged yet", "[analysis]") {
  Shape s;
  s.envelope = [](Real t) { return 1 + 0.05 * std::sin(2 * pi * t / (4 * period)); };
  const OscillationAnalysis r = analyse(make(s));
  REQUIRE(r.cycles.size() == expected_cycles(s.t_end));
  CHECK(r.status == OscillationStatus::not_converged);
  CHECK(r.max_relative_change > 0.01);
  // a looser tolerance accepts it
  OscillationOptions o;
  o.tolerance = o.tolerance_h = 0.1;
  CHECK(analyse(make(s), o).status == OscillationStatus::converged);
}

TEST_CASE("Noise: cycle count unchanged, values within the noise", "[analysis]") {
  SECTION("2 % Gaussian noise on h and alpha") {
    Shape s;
    s.noise = 0.02;
    const OscillationAnalysis r = analyse(make(s));
    REQUIRE(r.cycles.size() == expected_cycles(s.t_end));  // no extra crossing from the noise
    const Errors e = cycle_errors(r);
    INFO("period " << e.period << " phase " << e.phase << " start " << e.start << " means " << e.h_mean << ", "
                   << e.a_mean);
    CHECK(e.period < 0.02);   // measured 0.0082
    CHECK(e.start < 0.02);    // the first crossing after arming is early by ~ noise / slope
    CHECK(e.phase < 0.5);     // degrees; measured 0.15
    CHECK(e.h_mean < 5e-3);   // measured 1.3e-3
    CHECK(e.a_mean < 5e-3);
    CHECK(rel(r.lco.frequency, 1 / period) < 5e-3);  // measured 1.6e-3
    CHECK(r.lco.phase_deg == Approx(172).margin(0.2));
    // half peak-to-peak of noisy samples is biased up by about 2-3 noise deviations: measured +5 %
    for (const Cycle& c : r.cycles) {
      CHECK(c.alpha.amplitude > a_amp);
      CHECK(c.alpha.amplitude < 1.12 * a_amp);
    }
    CHECK_FALSE(r.converged);  // cycle-to-cycle scatter of the bias is above 1e-3
  }
  SECTION("1e-4 noise: still converged at tolerance 1e-3") {
    Shape s;
    s.noise = 1e-4;
    const OscillationAnalysis r = analyse(make(s));
    REQUIRE(r.cycles.size() == expected_cycles(s.t_end));
    CHECK(r.status == OscillationStatus::converged);
    CHECK(rel(r.lco.alpha.amplitude, a_amp) < 1e-3);  // measured 1.4e-4
    CHECK(rel(r.lco.h.amplitude, h_amp) < 1e-3);
    CHECK(r.lco.phase_deg == Approx(172).margin(5e-3));  // measured 1e-4
    CHECK(rel(r.lco.frequency, 1 / period) < 1e-4);     // measured 1.2e-5
  }
}

TEST_CASE("Phase near 180 deg: per-cycle phases wrap, the LCO phase is a circular mean", "[analysis]") {
  Shape s;
  s.phase_deg = 180;
  s.phase_wobble = [](Real t) { return 0.05 * std::sin(omega * t / 7); };
  OscillationOptions o;
  o.converged_cycles = 6;
  const OscillationAnalysis r = analyse(make(s), o);
  REQUIRE(r.cycles.size() >= 30);
  bool positive = false, negative = false;
  for (const Cycle& c : r.cycles) {
    CHECK(c.phase_deg > -180);
    CHECK(c.phase_deg <= 180);
    CHECK(std::abs(detail::wrap_deg(c.phase_deg - 180)) < 0.06);
    positive = positive || c.phase_deg > 0;
    negative = negative || c.phase_deg < 0;
  }
  CHECK(positive);
  CHECK(negative);
  std::vector<Real> last;
  for (std::size_t k = r.cycles.size() - 6; k < r.cycles.size(); ++k) last.push_back(r.cycles[k].phase_deg);
  CHECK(std::abs(detail::wrap_deg(r.lco.phase_deg - 180)) < 0.06);
  CHECK(r.lco.phase_deg == Approx(detail::circular_mean_deg(last)).margin(1e-12));
  CHECK(detail::circular_mean_deg({179.0, -179.0}) == Approx(180).margin(1e-9));
  CHECK(detail::circular_mean_deg({10.0, 30.0}) == Approx(20).margin(1e-9));
  CHECK(detail::wrap_deg(-180) == 180);
  CHECK(detail::wrap_deg(540) == 180);
  CHECK(detail::wrap_deg(-190) == Approx(170));
}

TEST_CASE("Plunge as the reference signal", "[analysis]") {
  OscillationOptions o;
  o.reference = ReferenceSignal::plunge;
  const History hist = make({});
  const OscillationAnalysis r = analyse(hist, o);
  CHECK(r.reference == ReferenceSignal::plunge);
  // h = sin(w t): up-crossings at w t = 2 pi k, k >= 1 (t = 0 is not preceded by a dip)
  REQUIRE(r.cycles.size() == 39);
  for (std::size_t k = 0; k < r.cycles.size(); ++k)
    CHECK(std::abs(r.cycles[k].t_start - static_cast<Real>(k + 1) * period) < 1e-8 * period);
  CHECK(r.converged);
  CHECK(r.lco.phase_deg == Approx(172).margin(1e-6));
  CHECK(r.lco.h.fundamental_phase_deg == Approx(0).margin(1e-6));
  CHECK(r.lco.alpha.fundamental_phase_deg == Approx(172).margin(1e-6));
  CHECK(rel(r.lco.alpha.amplitude, a_amp) < 1e-9);
}

TEST_CASE("detect_cycles alone on a plain vector", "[analysis]") {
  std::vector<Real> t, s;
  for (int k = 0; k <= 10050; ++k) {
    t.push_back(0.01 * k);
    s.push_back(5 + 2 * std::sin(2 * pi * t.back()));  // period 1
  }
  const CycleDetection d = detect_cycles(t, s);
  REQUIRE(d.crossings.size() == 100);  // t = 1 .. 100 (t = 0 has no dip before it, the record ends at 100.5)
  for (std::size_t k = 0; k < d.crossings.size(); ++k) CHECK(std::abs(d.crossings[k] - (k + 1.0)) < 1e-9);
  CHECK(d.window_period == Approx(1).epsilon(1e-9));
}

TEST_CASE("Too few cycles, constant and empty records", "[analysis]") {
  SECTION("2.5 periods: one complete cycle") {
    Shape s;
    s.t_end = 2.5 * period;
    const OscillationAnalysis r = analyse(make(s));
    REQUIRE(r.cycles.size() == expected_cycles(s.t_end));  // 1
    CHECK(r.status == OscillationStatus::too_few_cycles);
    CHECK(r.lco_cycles == static_cast<Index>(r.cycles.size()));
    CHECK(rel(r.lco.alpha.amplitude, a_amp) < 1e-6);  // values are reported all the same
  }
  SECTION("N + 1 cycles are needed") {
    Shape s;
    s.t_end = 4.7 * period;  // crossings k = 1..5: 4 cycles
    REQUIRE(expected_cycles(s.t_end) == 4);
    CHECK(analyse(make(s)).status == OscillationStatus::converged);
    OscillationOptions o;
    o.converged_cycles = 4;
    CHECK(analyse(make(s), o).status == OscillationStatus::too_few_cycles);
  }
  SECTION("constant signals") {
    const std::vector<Real> t{0, 1, 2, 3, 4, 5}, c(6, 0.3);
    const OscillationAnalysis r = analyse_oscillation(t, c, c);
    CHECK(r.cycles.empty());
    CHECK(r.status == OscillationStatus::too_few_cycles);
    CHECK(r.window_period == 0);
    CHECK_FALSE(r.has_cl);
  }
  SECTION("empty") {
    const std::vector<Real> none;
    CHECK(analyse_oscillation(none, none, none).status == OscillationStatus::too_few_cycles);
  }
}

TEST_CASE("Status names", "[analysis]") {
  CHECK(to_string(OscillationStatus::too_few_cycles) == "too few cycles");
  CHECK(to_string(OscillationStatus::not_converged) == "not converged yet");
  CHECK(to_string(OscillationStatus::growing) == "growing");
  CHECK(to_string(OscillationStatus::decaying) == "decaying");
  CHECK(to_string(OscillationStatus::converged) == "converged");
  CHECK(to_string(ReferenceSignal::pitch) == "pitch");
  CHECK(to_string(ReferenceSignal::plunge) == "plunge");
}

TEST_CASE("Invalid input is rejected with std::invalid_argument", "[analysis]") {
  const std::vector<Real> t{0, 1, 2, 3}, s{0, 1, 0, -1}, short3{0, 1, 0};
  const Real nan = std::numeric_limits<Real>::quiet_NaN();
  const Real inf = std::numeric_limits<Real>::infinity();
  CHECK_THROWS_AS(analyse_oscillation(t, short3, s), std::invalid_argument);
  CHECK_THROWS_WITH(analyse_oscillation(t, short3, s), Catch::Contains("h has 3 samples"));
  CHECK_THROWS_WITH(analyse_oscillation(t, s, short3), Catch::Contains("alpha"));
  CHECK_THROWS_WITH(analyse_oscillation(t, s, s, short3), Catch::Contains("cl"));
  CHECK_THROWS_WITH(analyse_oscillation(t, s, s, {}, short3), Catch::Contains("cm"));
  CHECK_THROWS_WITH(analyse_oscillation({0, 1, 1, 2}, s, s), Catch::Contains("increase strictly"));
  CHECK_THROWS_WITH(analyse_oscillation({0, 2, 1, 3}, s, s), Catch::Contains("t[2]"));
  CHECK_THROWS_WITH(analyse_oscillation({0, 1, nan, 3}, s, s), Catch::Contains("t[2]"));
  CHECK_THROWS_WITH(analyse_oscillation(t, s, {0, nan, 0, 0}), Catch::Contains("alpha[1]"));
  CHECK_THROWS_WITH(analyse_oscillation(t, {0, 0, 0, inf}, s), Catch::Contains("h[3]"));
  CHECK_THROWS_WITH(analyse_oscillation(t, s, s, s, {nan, 0, 0, 0}), Catch::Contains("cm[0]"));
  CHECK_NOTHROW(analyse_oscillation(t, s, s, s, s));

  auto bad = [&](auto change, const char* what) {
    OscillationOptions o;
    change(o);
    CHECK_THROWS_AS(o.validate(), std::invalid_argument);
    CHECK_THROWS_WITH(analyse_oscillation(t, s, s, {}, {}, o), Catch::Contains(what));
  };
  bad([](OscillationOptions& o) { o.hysteresis = 0; }, "hysteresis");
  bad([](OscillationOptions& o) { o.hysteresis = 1; }, "hysteresis");
  bad([&](OscillationOptions& o) { o.hysteresis = nan; }, "hysteresis");
  bad([](OscillationOptions& o) { o.converged_cycles = 0; }, "converged_cycles");
  bad([](OscillationOptions& o) { o.tolerance = 0; }, "tolerance");
  bad([&](OscillationOptions& o) { o.tolerance_h = nan; }, "tolerance_h");
  bad([](OscillationOptions& o) { o.decayed_fraction = 1; }, "decayed_fraction");
  bad([](OscillationOptions& o) { o.min_amplitude = -1; }, "min_amplitude");
  bad([](OscillationOptions& o) { o.max_window_iterations = 0; }, "max_window_iterations");
  CHECK_NOTHROW(OscillationOptions{}.validate());
}
