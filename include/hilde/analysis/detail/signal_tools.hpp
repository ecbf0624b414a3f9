// Tools of the LCO time-history analysis (analysis/oscillation.hpp) on plain sampled signals: input
// checks, the cumulative trapezoidal integral of a linear interpolant, interpolation, the running
// mean and half range over a one-period window, and the parabola refinement of sampled extremes.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <deque>
#include <string>
#include <vector>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"

namespace hilde::analysis::detail {

inline void check_series(const char* name, const std::vector<Real>& v, std::size_t n) {
  require(v.size() == n, std::string("analyse_oscillation: ") + name + " has " + std::to_string(v.size()) +
                             " samples, t has " + std::to_string(n));
  for (std::size_t i = 0; i < v.size(); ++i)  // messages built only on failure
    if (!std::isfinite(v[i]))
      require(false, std::string("analyse_oscillation: ") + name + "[" + std::to_string(i) +
                         "] is not a finite number (" + std::to_string(v[i]) + ")");
}

inline void check_times(const std::vector<Real>& t) {
  for (std::size_t i = 0; i < t.size(); ++i) {  // messages built only on failure
    if (!std::isfinite(t[i])) require(false, "analyse_oscillation: t[" + std::to_string(i) + "] is not a finite number");
    if (i > 0 && !(t[i] > t[i - 1]))
      require(false, "analyse_oscillation: t must increase strictly, but t[" + std::to_string(i) +
                         "] = " + std::to_string(t[i]) + " <= t[" + std::to_string(i - 1) +
                         "] = " + std::to_string(t[i - 1]));
  }
}

/// First index with t[i] >= x.
[[nodiscard]] inline std::size_t first_at_or_after(const std::vector<Real>& t, Real x) {
  return static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), x) - t.begin());
}

/// Linear interpolant of (t, s) at x in [t.front(), t.back()].
[[nodiscard]] inline Real interpolate(const std::vector<Real>& t, const std::vector<Real>& s, Real x) {
  std::size_t i = first_at_or_after(t, x);
  if (i >= t.size()) return s.back();
  if (t[i] == x || i == 0) return s[i];
  const Real w = (x - t[i - 1]) / (t[i] - t[i - 1]);
  return s[i - 1] + w * (s[i] - s[i - 1]);
}

/// Running integral of the linear interpolant of s, exact at any time in the record.
class CumulativeIntegral {
 public:
  CumulativeIntegral(const std::vector<Real>& t, const std::vector<Real>& s) : m_t(t), m_s(s), m_i(t.size(), 0) {
    for (std::size_t k = 1; k < t.size(); ++k) m_i[k] = m_i[k - 1] + 0.5 * (s[k] + s[k - 1]) * (t[k] - t[k - 1]);
  }
  /// Integral from t.front() to x.
  [[nodiscard]] Real at(Real x) const {
    std::size_t i = first_at_or_after(m_t, x);
    if (i >= m_t.size()) return m_i.back();
    if (i == 0 || m_t[i] == x) return m_i[i];
    const Real w = (x - m_t[i - 1]) / (m_t[i] - m_t[i - 1]);
    const Real sx = m_s[i - 1] + w * (m_s[i] - m_s[i - 1]);
    return m_i[i - 1] + 0.5 * (m_s[i - 1] + sx) * (x - m_t[i - 1]);
  }

 private:
  const std::vector<Real>& m_t;
  const std::vector<Real>& m_s;
  std::vector<Real> m_i;
};

[[nodiscard]] inline Real median(std::vector<Real> v) {
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m), v.end());
  if (v.size() % 2 == 1) return v[m];
  const Real hi = v[m];
  const Real lo = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m));
  return 0.5 * (lo + hi);
}

/// Wrap degrees to (-180, 180].
[[nodiscard]] inline Real wrap_deg(Real x) {
  x = std::fmod(x, 360.0);
  if (x <= -180.0) x += 360.0;
  if (x > 180.0) x -= 360.0;
  return x;
}

/// Window [a, b] of length `period` centred at x, shifted to stay inside [t0, t1] (the whole
/// record when it is shorter than one period).
struct Window {
  Real a, b;
};
[[nodiscard]] inline Window centred_window(Real x, Real period, Real t0, Real t1) {
  if (t1 - t0 <= period) return {t0, t1};
  Real a = x - 0.5 * period, b = x + 0.5 * period;
  if (a < t0) {
    a = t0;
    b = t0 + period;
  } else if (b > t1) {
    b = t1;
    a = t1 - period;
  }
  return {a, b};
}

/// Schmitt-trigger up-crossings of d = s - m: armed once d < -band, counted at the first sign
/// change from d < 0 to d >= 0 after that (time linearly interpolated), then disarmed.
[[nodiscard]] inline std::vector<Real> up_crossings(const std::vector<Real>& t, const std::vector<Real>& d,
                                                    const std::vector<Real>& band) {
  std::vector<Real> out;
  bool armed = false;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (armed && i > 0 && d[i - 1] < 0 && d[i] >= 0) {
      out.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-d[i - 1]) / (d[i] - d[i - 1]));
      armed = false;
    }
    if (d[i] < -band[i]) armed = true;
  }
  return out;
}

[[nodiscard]] inline std::vector<Real> periods_of(const std::vector<Real>& c) {
  std::vector<Real> p;
  for (std::size_t k = 1; k < c.size(); ++k) p.push_back(c[k] - c[k - 1]);
  return p;
}

/// Running mean and running half range over the one-period window of every sample.
inline void running_mean_and_half_range(const std::vector<Real>& t, const std::vector<Real>& s, Real period,
                                        std::vector<Real>& mean, std::vector<Real>& half_range) {
  const std::size_t n = t.size();
  const CumulativeIntegral integral(t, s);
  mean.assign(n, 0);
  half_range.assign(n, 0);
  std::deque<std::size_t> qmax, qmin;  // sliding-window extremes; window bounds never move back
  std::size_t next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Window w = centred_window(t[i], period, t.front(), t.back());
    mean[i] = (integral.at(w.b) - integral.at(w.a)) / (w.b - w.a);
    while (next < n && t[next] <= w.b) {
      while (!qmax.empty() && s[qmax.back()] <= s[next]) qmax.pop_back();
      qmax.push_back(next);
      while (!qmin.empty() && s[qmin.back()] >= s[next]) qmin.pop_back();
      qmin.push_back(next);
      ++next;
    }
    while (!qmax.empty() && t[qmax.front()] < w.a) qmax.pop_front();
    while (!qmin.empty() && t[qmin.front()] < w.a) qmin.pop_front();
    if (!qmax.empty() && !qmin.empty()) half_range[i] = 0.5 * (s[qmax.front()] - s[qmin.front()]);
  }
}

/// Extreme of the parabola through (t0, y0), (t1, y1), (t2, y2), y1 being a local extreme of the
/// three; y1 itself when the parabola is flat or its vertex falls outside [t0, t2].
[[nodiscard]] inline Real parabola_extreme(Real t0, Real y0, Real t1, Real y1, Real t2, Real y2) {
  const Real d01 = (y1 - y0) / (t1 - t0), d12 = (y2 - y1) / (t2 - t1);
  const Real c = (d12 - d01) / (t2 - t0);
  if (c == 0) return y1;
  const Real b = d01 + c * (t1 - t0);  // slope at t1
  const Real tv = t1 - b / (2 * c);
  if (!(tv >= t0 && tv <= t2)) return y1;
  return y1 - b * b / (4 * c);
}

/// Sample extreme at i refined by a parabola when it is a local extreme of its neighbours.
[[nodiscard]] inline Real refined(const std::vector<Real>& t, const std::vector<Real>& s, std::size_t i, bool is_max) {
  if (i == 0 || i + 1 >= t.size()) return s[i];
  const bool local = is_max ? (s[i] >= s[i - 1] && s[i] >= s[i + 1]) : (s[i] <= s[i - 1] && s[i] <= s[i + 1]);
  if (!local) return s[i];
  const Real v = parabola_extreme(t[i - 1], s[i - 1], t[i], s[i], t[i + 1], s[i + 1]);
  return is_max ? std::max(v, s[i]) : std::min(v, s[i]);
}

}  // namespace hilde::analysis::detail
