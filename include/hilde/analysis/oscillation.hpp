// Post-processing of a limit-cycle-oscillation (LCO) time history (source paper section 6.2,
// Tables 2-4; docs/lco_analysis.md): the cycles of a reference signal, per cycle its period,
// frequency, the amplitude (half peak-to-peak) and mean of plunge h, pitch alpha, c_l and c_m, the
// phase of alpha relative to h, and whether the last cycles form a converged LCO.
//
// Plain std::vector<double> samples at increasing (uniform or non-uniform) times t_k; units pass
// through: with t in c/U_inf the frequencies are per c/U_inf (Hz = f U_inf / c, with f = 1/period,
// not the angular omega), amplitudes and means are in the units of each signal (alpha in degrees
// in, degrees out).
//
// Definitions (all documented again at the functions that implement them):
// - cycle: the interval between two successive counted upward crossings of the reference signal's
//   running mean (pitch by default). The running mean m(t) is the time average of the linear
//   interpolant of the signal over a window of one period centred at t (shifted to stay inside
//   the record at its ends); the window period is the median cycle period, found by iterating
//   from the crossings of the record's global mean. Crossing times are linearly interpolated
//   between samples. Hysteresis (Schmitt trigger): an upward crossing counts only if the signal
//   has been below m - hysteresis * A(t) since the previous counted crossing, A(t) being the half
//   range of the signal's samples in the same one-period window (the "current amplitude").
// - amplitude: half of (max - min) within the cycle; an extreme sample that is a local extreme of
//   its two neighbours is refined by the vertex of the parabola through the three samples.
// - mean: trapezoidal time average of the linear interpolant over exactly [t_start, t_end].
// - phase: of the fundamental Fourier component over the cycle, s ~ mean + R sin(w (t - t_start)
//   + phi), w = 2 pi / period; phase_deg = phi_alpha - phi_h wrapped to (-180, 180], positive when
//   alpha leads h (reaches its maximum earlier).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"
#include "hilde/analysis/detail/signal_tools.hpp"

namespace hilde::analysis {

/// Which signal delimits the cycles.
enum class ReferenceSignal { pitch, plunge };

[[nodiscard]] inline std::string to_string(ReferenceSignal r) { return r == ReferenceSignal::pitch ? "pitch" : "plunge"; }

/// What the last cycles say about the oscillation (rules at OscillationOptions).
enum class OscillationStatus {
  too_few_cycles,  ///< fewer than converged_cycles + 1 complete cycles (and not decayed)
  not_converged,   ///< enough cycles, but the amplitude changes are neither all small nor all of one sign
  growing,         ///< the reference amplitude rose by more than `tolerance` in each of the last N cycles
  decaying,        ///< ... fell by more than `tolerance` in each of the last N cycles, or died out
  converged        ///< every change of the last N cycles within tolerance, reference and h
};

[[nodiscard]] inline std::string to_string(OscillationStatus s) {
  switch (s) {
    case OscillationStatus::too_few_cycles: return "too few cycles";
    case OscillationStatus::not_converged: return "not converged yet";
    case OscillationStatus::growing: return "growing";
    case OscillationStatus::decaying: return "decaying";
    case OscillationStatus::converged: return "converged";
  }
  return "unknown";
}

/// Options of analyse_oscillation. With A_k the amplitude of the reference signal in cycle k
/// (k = 0 .. n-1, n complete cycles) the relative change of cycle k is
///   r_k = (A_k - A_{k-1}) / max(A_k, A_{k-1})   (0 when both are 0),
/// and the status is decided in this order:
///   1. no complete cycle: too_few_cycles;
///   2. the half range of the reference over the last window period of the record is below
///      decayed_fraction * max_k A_k: decaying (the oscillation died out);
///   3. n < converged_cycles + 1: too_few_cycles;
///   4. |r_k| <= tolerance and |r_k of h| <= tolerance_h for the last N = converged_cycles
///      changes (k = n-N .. n-1, so N + 1 cycles are involved): converged;
///   5. r_k > tolerance for all of the last N: growing; r_k < -tolerance for all: decaying;
///   6. otherwise: not_converged.
/// "decaying" by rule 5 means the amplitude is currently falling: it may still level off at a
/// smaller LCO; OscillationAnalysis::growth_rate says how fast it falls.
struct OscillationOptions {
  ReferenceSignal reference = ReferenceSignal::pitch;  ///< the signal whose up-crossings delimit cycles
  Real hysteresis = 0.25;       ///< fraction of the current amplitude the signal must dip below the mean
  Index converged_cycles = 3;   ///< N: the LCO values are the mean over the last N cycles
  Real tolerance = 1e-3;        ///< on |r_k| of the reference signal
  Real tolerance_h = 1e-3;      ///< on |r_k| of the plunge h (when h is not the reference)
  Real decayed_fraction = 1e-2; ///< rule 2: "died out" below this fraction of the largest amplitude
  /// Absolute floor of the hysteresis band (units of the reference signal); the band is also never
  /// below 1e-9 of the record's half range, so round-off wiggles of a constant signal are no cycles.
  Real min_amplitude = 0;
  int max_window_iterations = 8;  ///< refinements of the running-mean window period

  void validate() const {
    require(std::isfinite(hysteresis) && hysteresis > 0 && hysteresis < 1,
            "OscillationOptions: hysteresis must be in (0, 1), got " + std::to_string(hysteresis));
    require(converged_cycles >= 1,
            "OscillationOptions: converged_cycles must be >= 1, got " + std::to_string(converged_cycles));
    require(std::isfinite(tolerance) && tolerance > 0,
            "OscillationOptions: tolerance must be > 0, got " + std::to_string(tolerance));
    require(std::isfinite(tolerance_h) && tolerance_h > 0,
            "OscillationOptions: tolerance_h must be > 0, got " + std::to_string(tolerance_h));
    require(std::isfinite(decayed_fraction) && decayed_fraction > 0 && decayed_fraction < 1,
            "OscillationOptions: decayed_fraction must be in (0, 1), got " + std::to_string(decayed_fraction));
    require(std::isfinite(min_amplitude) && min_amplitude >= 0,
            "OscillationOptions: min_amplitude must be >= 0, got " + std::to_string(min_amplitude));
    require(max_window_iterations >= 1,
            "OscillationOptions: max_window_iterations must be >= 1, got " + std::to_string(max_window_iterations));
  }
};

/// One signal over one cycle [t_start, t_end].
struct SignalCycle {
  Real amplitude = 0;  ///< (max - min) / 2
  Real max = 0;        ///< largest value in the cycle (parabola-refined)
  Real min = 0;        ///< smallest value in the cycle (parabola-refined)
  Real mean = 0;       ///< time average over exactly the cycle (trapezoidal)
  Real fundamental_amplitude = 0;  ///< R of the fundamental: s ~ mean + R sin(w (t - t_start) + phi)
  Real fundamental_phase_deg = 0;  ///< phi in degrees, (-180, 180]
};

/// One complete cycle of the reference signal.
struct Cycle {
  Real t_start = 0;    ///< counted up-crossing that opens the cycle
  Real t_end = 0;      ///< next counted up-crossing
  Real period = 0;     ///< t_end - t_start
  Real frequency = 0;  ///< 1 / period (cycles per unit t, not angular)
  SignalCycle h, alpha, cl, cm;  ///< cl, cm: zeros when not given
  /// Phase of alpha relative to h, degrees in (-180, 180]: phi_alpha - phi_h of the fundamentals,
  /// positive when alpha leads h. NaN when either fundamental is exactly zero.
  Real phase_deg = 0;
};

/// Everything analyse_oscillation finds.
struct OscillationAnalysis {
  OscillationStatus status = OscillationStatus::too_few_cycles;
  ReferenceSignal reference = ReferenceSignal::pitch;
  bool has_cl = false, has_cm = false;
  Real window_period = 0;     ///< period of the running-mean window (0: no cycle found)
  std::vector<Cycle> cycles;  ///< every complete cycle of the record, in time order
  /// Means over the last lco_cycles cycles (t_start of the first, t_end of the last; period =
  /// (t_end - t_start) / lco_cycles and frequency = 1 / period; phases by circular mean). Filled
  /// whenever there is a cycle, converged or not: `converged` says whether to trust it as the LCO.
  Cycle lco;
  Index lco_cycles = 0;       ///< min(converged_cycles, cycles.size())
  bool converged = false;     ///< status == converged
  Real last_relative_change = 0;    ///< r_{n-1} of the reference (0 with fewer than 2 cycles)
  Real last_relative_change_h = 0;  ///< r_{n-1} of h
  Real max_relative_change = 0;     ///< max |r_k| of the reference over the last N changes (or fewer)
  Real max_relative_change_h = 0;   ///< max |r_k| of h over the same changes
  /// Exponential growth rate of the reference amplitude over the last N changes (or fewer), per
  /// unit t: ln(A_{n-1} / A_{n-1-m}) / (centre time difference); negative when decaying. 0 with
  /// fewer than 2 cycles.
  Real growth_rate = 0;
  Real largest_amplitude = 0;  ///< max_k A_k of the reference
  Real tail_amplitude = 0;     ///< half range of the reference over the record's last window period
};

/// Counted up-crossings of a signal's running mean (see the file comment).
struct CycleDetection {
  std::vector<Real> crossings;  ///< times of the counted up-crossings; cycles lie between neighbours
  Real window_period = 0;       ///< the running-mean window (0 when fewer than 2 crossings)
};

namespace detail {

/// Amplitude, extremes, mean and fundamental of s over [a, b] (a, b inside the record).
[[nodiscard]] inline SignalCycle signal_cycle(const std::vector<Real>& t, const std::vector<Real>& s, Real a, Real b) {
  SignalCycle c;
  const std::size_t i0 = first_at_or_after(t, a);
  std::size_t i1 = first_at_or_after(t, b);  // first >= b; samples i0 .. i1-1 lie in [a, b)
  if (i1 < t.size() && t[i1] == b) ++i1;
  const Real sa = interpolate(t, s, a), sb = interpolate(t, s, b);

  // extremes: samples of the cycle (parabola-refined) and the interpolated end values
  Real mx = std::max(sa, sb), mn = std::min(sa, sb);
  if (i1 > i0) {
    std::size_t imax = i0, imin = i0;
    for (std::size_t i = i0; i < i1; ++i) {
      if (s[i] > s[imax]) imax = i;
      if (s[i] < s[imin]) imin = i;
    }
    mx = std::max(mx, refined(t, s, imax, true));
    mn = std::min(mn, refined(t, s, imin, false));
  }
  c.max = mx;
  c.min = mn;
  c.amplitude = 0.5 * (mx - mn);

  // trapezoidal integrals of g(t, s) over the nodes a, t[i0 .. i1-1], b
  auto integrate = [&](auto&& g) {
    Real sum = 0, tp = a, gp = g(a, sa);
    for (std::size_t i = i0; i < i1; ++i) {
      const Real gi = g(t[i], s[i]);
      sum += 0.5 * (gp + gi) * (t[i] - tp);
      tp = t[i];
      gp = gi;
    }
    sum += 0.5 * (gp + g(b, sb)) * (b - tp);
    return sum;
  };
  const Real period = b - a;
  c.mean = integrate([](Real, Real v) { return v; }) / period;
  const Real w = 2 * std::numbers::pi / period, m = c.mean;
  const Real cc = 2 / period * integrate([&](Real x, Real v) { return (v - m) * std::cos(w * (x - a)); });
  const Real cs = 2 / period * integrate([&](Real x, Real v) { return (v - m) * std::sin(w * (x - a)); });
  c.fundamental_amplitude = std::hypot(cc, cs);
  c.fundamental_phase_deg = wrap_deg(std::atan2(cc, cs) * 180 / std::numbers::pi);
  return c;
}

/// Circular mean of angles in degrees, in (-180, 180] (NaN if any is NaN).
[[nodiscard]] inline Real circular_mean_deg(const std::vector<Real>& deg) {
  Real sx = 0, sy = 0;
  for (Real d : deg) {
    sx += std::cos(d * std::numbers::pi / 180);
    sy += std::sin(d * std::numbers::pi / 180);
  }
  return wrap_deg(std::atan2(sy, sx) * 180 / std::numbers::pi);
}

/// r_k = (A_k - A_{k-1}) / max(A_k, A_{k-1}), 0 when both are 0.
[[nodiscard]] inline Real relative_change(Real previous, Real current) {
  const Real d = std::max(std::abs(previous), std::abs(current));
  return d > 0 ? (current - previous) / d : 0;
}

}  // namespace detail

/// Counted up-crossings of the running mean of s (see the file comment for the rule). The window
/// period starts as the median period between hysteresis-filtered crossings of the global mean
/// (band: hysteresis * the record's half range) and is then refined: running mean and current
/// amplitude over the window, crossings, new median period, until it changes by less than 1e-9
/// relative or after `max_window_iterations`. t strictly increasing, s finite (not checked here).
[[nodiscard]] inline CycleDetection detect_cycles(const std::vector<Real>& t, const std::vector<Real>& s,
                                                  Real hysteresis = 0.25, Real min_amplitude = 0,
                                                  int max_window_iterations = 8) {
  CycleDetection out;
  const std::size_t n = t.size();
  if (n < 3) return out;
  const auto [lo, hi] = std::minmax_element(s.begin(), s.end());
  const Real half_range = 0.5 * (*hi - *lo);
  const Real band_floor = std::max(min_amplitude, 1e-9 * half_range);
  if (!(half_range > 0) || half_range <= min_amplitude) return out;

  // first guess: crossings of the global mean
  const detail::CumulativeIntegral integral(t, s);
  const Real global_mean = integral.at(t.back()) / (t.back() - t.front());
  std::vector<Real> d(n), band(n, std::max(hysteresis * half_range, band_floor));
  for (std::size_t i = 0; i < n; ++i) d[i] = s[i] - global_mean;
  std::vector<Real> crossings = detail::up_crossings(t, d, band);
  if (crossings.size() < 2) return out;
  Real period = detail::median(detail::periods_of(crossings));

  std::vector<Real> mean, amplitude;
  for (int it = 0; it < max_window_iterations; ++it) {
    detail::running_mean_and_half_range(t, s, period, mean, amplitude);
    for (std::size_t i = 0; i < n; ++i) {
      d[i] = s[i] - mean[i];
      band[i] = std::max(hysteresis * amplitude[i], band_floor);
    }
    std::vector<Real> c = detail::up_crossings(t, d, band);
    if (c.size() < 2) break;  // keep the previous window's crossings
    crossings = std::move(c);
    out.window_period = period;
    const Real next = detail::median(detail::periods_of(crossings));
    if (std::abs(next - period) <= 1e-9 * period) break;
    period = next;
  }
  if (out.window_period == 0) out.window_period = period;
  out.crossings = std::move(crossings);
  return out;
}

/// Cycles, per-cycle values and the LCO verdict of a time history (see the file comment and
/// OscillationOptions for every definition). h: plunge, alpha: pitch, cl, cm: optional (empty
/// vectors: not given; their SignalCycle stays zero). Throws std::invalid_argument for invalid
/// options, lengths that differ from t's, t not strictly increasing, or a NaN/Inf sample.
[[nodiscard]] inline OscillationAnalysis analyse_oscillation(const std::vector<Real>& t, const std::vector<Real>& h,
                                                             const std::vector<Real>& alpha,
                                                             const std::vector<Real>& cl = {},
                                                             const std::vector<Real>& cm = {},
                                                             const OscillationOptions& options = {}) {
  options.validate();
  const std::size_t n = t.size();
  detail::check_times(t);
  detail::check_series("h", h, n);
  detail::check_series("alpha", alpha, n);
  if (!cl.empty()) detail::check_series("cl", cl, n);
  if (!cm.empty()) detail::check_series("cm", cm, n);

  OscillationAnalysis r;
  r.reference = options.reference;
  r.has_cl = !cl.empty() && n > 0;
  r.has_cm = !cm.empty() && n > 0;
  const std::vector<Real>& ref = options.reference == ReferenceSignal::pitch ? alpha : h;
  const CycleDetection det =
      detect_cycles(t, ref, options.hysteresis, options.min_amplitude, options.max_window_iterations);
  r.window_period = det.window_period;

  for (std::size_t k = 1; k < det.crossings.size(); ++k) {
    Cycle c;
    c.t_start = det.crossings[k - 1];
    c.t_end = det.crossings[k];
    c.period = c.t_end - c.t_start;
    c.frequency = 1 / c.period;
    c.h = detail::signal_cycle(t, h, c.t_start, c.t_end);
    c.alpha = detail::signal_cycle(t, alpha, c.t_start, c.t_end);
    if (r.has_cl) c.cl = detail::signal_cycle(t, cl, c.t_start, c.t_end);
    if (r.has_cm) c.cm = detail::signal_cycle(t, cm, c.t_start, c.t_end);
    c.phase_deg = (c.h.fundamental_amplitude == 0 || c.alpha.fundamental_amplitude == 0)
                      ? std::numeric_limits<Real>::quiet_NaN()
                      : detail::wrap_deg(c.alpha.fundamental_phase_deg - c.h.fundamental_phase_deg);
    r.cycles.push_back(c);
  }
  const std::size_t nc = r.cycles.size();
  if (nc == 0) return r;  // too_few_cycles

  const bool ref_is_h = options.reference == ReferenceSignal::plunge;
  auto amp = [&](std::size_t k) { return ref_is_h ? r.cycles[k].h.amplitude : r.cycles[k].alpha.amplitude; };
  auto amp_h = [&](std::size_t k) { return r.cycles[k].h.amplitude; };

  // LCO values: means over the last L cycles
  const std::size_t big_n = static_cast<std::size_t>(options.converged_cycles);
  const std::size_t L = std::min(big_n, nc);
  r.lco_cycles = static_cast<Index>(L);
  {
    Cycle& m = r.lco;
    const std::size_t first = nc - L;
    m.t_start = r.cycles[first].t_start;
    m.t_end = r.cycles.back().t_end;
    m.period = (m.t_end - m.t_start) / static_cast<Real>(L);
    m.frequency = 1 / m.period;
    auto average = [&](SignalCycle Cycle::*member) {
      SignalCycle a;
      std::vector<Real> phases;
      for (std::size_t k = first; k < nc; ++k) {
        const SignalCycle& s = r.cycles[k].*member;
        a.amplitude += s.amplitude;
        a.max += s.max;
        a.min += s.min;
        a.mean += s.mean;
        a.fundamental_amplitude += s.fundamental_amplitude;
        phases.push_back(s.fundamental_phase_deg);
      }
      const Real inv = 1 / static_cast<Real>(L);
      a.amplitude *= inv;
      a.max *= inv;
      a.min *= inv;
      a.mean *= inv;
      a.fundamental_amplitude *= inv;
      a.fundamental_phase_deg = detail::circular_mean_deg(phases);
      return a;
    };
    m.h = average(&Cycle::h);
    m.alpha = average(&Cycle::alpha);
    m.cl = average(&Cycle::cl);
    m.cm = average(&Cycle::cm);
    std::vector<Real> phases;
    for (std::size_t k = first; k < nc; ++k) phases.push_back(r.cycles[k].phase_deg);
    m.phase_deg = detail::circular_mean_deg(phases);
  }

  // amplitude history
  for (std::size_t k = 0; k < nc; ++k) r.largest_amplitude = std::max(r.largest_amplitude, amp(k));
  {
    const detail::Window w = detail::centred_window(t.back(), r.window_period, t.front(), t.back());
    Real mx = -std::numeric_limits<Real>::infinity(), mn = std::numeric_limits<Real>::infinity();
    for (std::size_t i = detail::first_at_or_after(t, w.a); i < n; ++i) {
      mx = std::max(mx, ref[i]);
      mn = std::min(mn, ref[i]);
    }
    r.tail_amplitude = 0.5 * (mx - mn);
  }
  const std::size_t changes = std::min(big_n, nc - 1);  // the last `changes` values of r_k
  bool all_small = changes > 0, all_up = changes > 0, all_down = changes > 0;
  for (std::size_t k = nc - changes; k < nc; ++k) {
    const Real rk = detail::relative_change(amp(k - 1), amp(k));
    const Real rh = detail::relative_change(amp_h(k - 1), amp_h(k));
    r.max_relative_change = std::max(r.max_relative_change, std::abs(rk));
    r.max_relative_change_h = std::max(r.max_relative_change_h, std::abs(rh));
    all_small = all_small && std::abs(rk) <= options.tolerance && (ref_is_h || std::abs(rh) <= options.tolerance_h);
    all_up = all_up && rk > options.tolerance;
    all_down = all_down && rk < -options.tolerance;
    if (k == nc - 1) {
      r.last_relative_change = rk;
      r.last_relative_change_h = rh;
    }
  }
  if (changes > 0) {
    const std::size_t k0 = nc - 1 - changes, k1 = nc - 1;
    const Real centre0 = 0.5 * (r.cycles[k0].t_start + r.cycles[k0].t_end);
    const Real centre1 = 0.5 * (r.cycles[k1].t_start + r.cycles[k1].t_end);
    if (amp(k0) > 0 && amp(k1) > 0) r.growth_rate = std::log(amp(k1) / amp(k0)) / (centre1 - centre0);
  }

  if (r.tail_amplitude < options.decayed_fraction * r.largest_amplitude)
    r.status = OscillationStatus::decaying;
  else if (nc < big_n + 1)
    r.status = OscillationStatus::too_few_cycles;
  else if (all_small)
    r.status = OscillationStatus::converged;
  else if (all_up)
    r.status = OscillationStatus::growing;
  else if (all_down)
    r.status = OscillationStatus::decaying;
  else
    r.status = OscillationStatus::not_converged;
  r.converged = r.status == OscillationStatus::converged;
  return r;
}

}  // namespace hilde::analysis
