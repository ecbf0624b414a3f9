// Exact solution of the Riemann problem of the 1D Euler equations of an ideal gas, after Toro,
// "Riemann Solvers and Numerical Methods for Fluid Dynamics", 3rd ed., ch. 4 (Springer 2009,
// doi:10.1007/b79761): pressure function f(p) = f_L(p) + f_R(p) + (u_R - u_L), Newton iteration
// for p* from the adaptive PVRS/TRRS/TSRS guess, and sampling of the self-similar solution
// (shocks, rarefaction fans, contact). Initial data that would create vacuum are rejected.
// Header-only, depends on the standard library only; tests reach it as "common/exact_riemann.hpp"
// (through hilde_examples_lib) or through tests/support/exact_riemann.hpp.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace hilde::examples {

/// Primitive state (density, velocity, pressure) of the 1D Euler equations.
struct RiemannState {
  double rho = 0;
  double u = 0;
  double p = 0;
};

/// Thrown when the initial data generate vacuum: the pressure positivity condition
/// 2/(gamma-1) (c_L + c_R) > u_R - u_L (Toro section 4.6) fails.
class RiemannVacuumError : public std::domain_error {
 public:
  using std::domain_error::domain_error;
};

/// Solution in the star region between the two nonlinear waves.
struct RiemannStar {
  double p = 0;       ///< p*
  double u = 0;       ///< u*, the speed of the contact
  double rho_l = 0;   ///< density left of the contact
  double rho_r = 0;   ///< density right of the contact
  int iterations = 0; ///< Newton iterations used
};

/// Cell average of the conserved variables (rho, rho u, rho E).
struct RiemannAverage {
  double rho = 0;
  double mom = 0;
  double energy = 0;
};

/// Exact Riemann solver for left/right states of an ideal gas with ratio of specific heats gamma.
/// The star state is solved on construction; sample(s) evaluates the solution at s = (x - x0)/t.
class ExactRiemann {
 public:
  /// Throws std::invalid_argument for non-positive or non-finite input and RiemannVacuumError
  /// when the data generate vacuum.
  ExactRiemann(RiemannState left, RiemannState right, double gamma = 1.4, double tolerance = 1e-14,
               int max_iterations = 100)
      : m_l(left), m_r(right), m_gamma(gamma) {
    check_state(left, "left");
    check_state(right, "right");
    if (!(std::isfinite(gamma) && gamma > 1.0))
      throw std::invalid_argument("ExactRiemann: gamma must be a finite number > 1, got " + std::to_string(gamma));
    if (!(tolerance > 0 && max_iterations >= 1))
      throw std::invalid_argument("ExactRiemann: tolerance must be > 0 and max_iterations >= 1");
    m_cl = std::sqrt(gamma * left.p / left.rho);
    m_cr = std::sqrt(gamma * right.p / right.rho);
    const double du = right.u - left.u;
    const double du_crit = 2.0 / (gamma - 1.0) * (m_cl + m_cr);
    if (du >= du_crit) {
      std::ostringstream os;
      os.precision(10);
      os << "ExactRiemann: the initial data generate vacuum: u_R - u_L = " << du
         << " >= 2 (c_L + c_R) / (gamma - 1) = " << du_crit
         << " (pressure positivity condition); this solver does not handle vacuum";
      throw RiemannVacuumError(os.str());
    }
    solve_star(tolerance, max_iterations);
  }

  [[nodiscard]] const RiemannStar& star() const { return m_star; }
  [[nodiscard]] const RiemannState& left() const { return m_l; }
  [[nodiscard]] const RiemannState& right() const { return m_r; }
  [[nodiscard]] double gamma() const { return m_gamma; }
  [[nodiscard]] bool left_is_shock() const { return m_star.p > m_l.p; }
  [[nodiscard]] bool right_is_shock() const { return m_star.p > m_r.p; }

  /// Toro's pressure function f(p) = f_L(p) + f_R(p) + u_R - u_L; its root is p*.
  [[nodiscard]] double pressure_function(double p) const {
    return branch(p, m_l, m_cl).f + branch(p, m_r, m_cr).f + (m_r.u - m_l.u);
  }

  /// Speeds s = x/t at which the solution is not smooth (shocks, fan heads and tails, contact),
  /// ascending. A shock contributes one speed, a rarefaction two.
  [[nodiscard]] std::vector<double> wave_speeds() const {
    std::vector<double> s;
    const double g = m_gamma;
    if (left_is_shock()) {
      s.push_back(m_l.u - m_cl * std::sqrt((g + 1) / (2 * g) * m_star.p / m_l.p + (g - 1) / (2 * g)));
    } else {
      s.push_back(m_l.u - m_cl);
      s.push_back(m_star.u - m_cl * std::pow(m_star.p / m_l.p, (g - 1) / (2 * g)));
    }
    s.push_back(m_star.u);
    if (right_is_shock()) {
      s.push_back(m_r.u + m_cr * std::sqrt((g + 1) / (2 * g) * m_star.p / m_r.p + (g - 1) / (2 * g)));
    } else {
      s.push_back(m_star.u + m_cr * std::pow(m_star.p / m_r.p, (g - 1) / (2 * g)));
      s.push_back(m_r.u + m_cr);
    }
    return s;
  }

  /// State at speed s = (x - x0) / t (Toro section 4.5). On a discontinuity the right value is taken
  /// for shocks and fan edges (the solution is continuous there except at shocks and the contact).
  [[nodiscard]] RiemannState sample(double s) const {
    const double g = m_gamma;
    if (s < m_star.u) {  // left of the contact
      if (left_is_shock()) {
        const double sl = m_l.u - m_cl * std::sqrt((g + 1) / (2 * g) * m_star.p / m_l.p + (g - 1) / (2 * g));
        return s < sl ? m_l : RiemannState{m_star.rho_l, m_star.u, m_star.p};
      }
      const double head = m_l.u - m_cl;
      const double tail = m_star.u - m_cl * std::pow(m_star.p / m_l.p, (g - 1) / (2 * g));
      if (s < head) return m_l;
      if (s >= tail) return {m_star.rho_l, m_star.u, m_star.p};
      // inside the left fan: the C+ Riemann invariant and isentropy through the fan
      const double base = 2 / (g + 1) + (g - 1) / ((g + 1) * m_cl) * (m_l.u - s);
      return {m_l.rho * std::pow(base, 2 / (g - 1)), 2 / (g + 1) * (m_cl + 0.5 * (g - 1) * m_l.u + s),
              m_l.p * std::pow(base, 2 * g / (g - 1))};
    }
    // right of the contact
    if (right_is_shock()) {
      const double sr = m_r.u + m_cr * std::sqrt((g + 1) / (2 * g) * m_star.p / m_r.p + (g - 1) / (2 * g));
      return s < sr ? RiemannState{m_star.rho_r, m_star.u, m_star.p} : m_r;
    }
    const double head = m_r.u + m_cr;
    const double tail = m_star.u + m_cr * std::pow(m_star.p / m_r.p, (g - 1) / (2 * g));
    if (s >= head) return m_r;
    if (s < tail) return {m_star.rho_r, m_star.u, m_star.p};
    // inside the right fan (mirror image of the left one)
    const double base = 2 / (g + 1) - (g - 1) / ((g + 1) * m_cr) * (m_r.u - s);
    return {m_r.rho * std::pow(base, 2 / (g - 1)), 2 / (g + 1) * (-m_cr + 0.5 * (g - 1) * m_r.u + s),
            m_r.p * std::pow(base, 2 * g / (g - 1))};
  }

  /// State at position x and time t > 0 for a diaphragm at x0 (t = 0 gives the initial data).
  [[nodiscard]] RiemannState at(double x, double t, double x0 = 0) const {
    if (t <= 0) return x < x0 ? m_l : m_r;
    return sample((x - x0) / t);
  }

  /// Average of the conserved variables over [xa, xb] at time t: split at every wave, then a
  /// 5-point Gauss rule on each piece, where the solution is constant or a smooth fan profile.
  [[nodiscard]] RiemannAverage average(double xa, double xb, double t, double x0 = 0) const {
    if (!(xb > xa)) throw std::invalid_argument("ExactRiemann::average: need xb > xa");
    std::vector<double> cuts{xa};
    if (t > 0) {
      for (double s : wave_speeds()) {
        const double x = x0 + s * t;
        if (x > xa && x < xb) cuts.push_back(x);
      }
    } else if (x0 > xa && x0 < xb) {
      cuts.push_back(x0);
    }
    cuts.push_back(xb);
    std::sort(cuts.begin(), cuts.end());
    static constexpr std::array<double, 5> nodes{-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                                 0.9061798459386640};
    static constexpr std::array<double, 5> weights{0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                                   0.4786286704993665, 0.2369268850561891};
    RiemannAverage sum;
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      const double a = cuts[k], b = cuts[k + 1];
      for (std::size_t m = 0; m < nodes.size(); ++m) {
        const double x = 0.5 * (a + b) + 0.5 * (b - a) * nodes[m];
        const double w = 0.5 * (b - a) * weights[m];
        const RiemannState q = at(x, t, x0);
        sum.rho += w * q.rho;
        sum.mom += w * q.rho * q.u;
        sum.energy += w * (q.p / (m_gamma - 1) + 0.5 * q.rho * q.u * q.u);
      }
    }
    const double inv = 1.0 / (xb - xa);
    return {sum.rho * inv, sum.mom * inv, sum.energy * inv};
  }

 private:
  struct Branch {
    double f;   // f_K(p)
    double df;  // f_K'(p)
  };

  static void check_state(const RiemannState& w, const char* side) {
    if (!(std::isfinite(w.rho) && std::isfinite(w.u) && std::isfinite(w.p) && w.rho > 0 && w.p > 0)) {
      std::ostringstream os;
      os << "ExactRiemann: the " << side << " state needs finite rho > 0 and p > 0, got rho = " << w.rho
         << ", u = " << w.u << ", p = " << w.p << " (vacuum initial states are not supported)";
      throw std::invalid_argument(os.str());
    }
  }

  /// f_K and its derivative: shock (Rankine-Hugoniot) branch for p > p_K, rarefaction (isentropic) otherwise.
  [[nodiscard]] Branch branch(double p, const RiemannState& w, double c) const {
    const double g = m_gamma;
    if (p > w.p) {
      const double a = 2 / ((g + 1) * w.rho);
      const double b = (g - 1) / (g + 1) * w.p;
      const double q = std::sqrt(a / (p + b));
      return {(p - w.p) * q, q * (1 - 0.5 * (p - w.p) / (b + p))};
    }
    const double r = p / w.p;
    return {2 * c / (g - 1) * (std::pow(r, (g - 1) / (2 * g)) - 1),
            1 / (w.rho * c) * std::pow(r, -(g + 1) / (2 * g))};
  }

  /// Adaptive initial guess (Toro section 4.3.2 and ch. 9): the primitive-variable (PVRS) value when
  /// the pressure ratio is small and it lies between p_L and p_R, two-rarefaction below, two-shock above.
  [[nodiscard]] double initial_guess() const {
    const double g = m_gamma;
    const double pmin = std::min(m_l.p, m_r.p), pmax = std::max(m_l.p, m_r.p);
    const double ppv = std::max(
        0.0, 0.5 * (m_l.p + m_r.p) - 0.125 * (m_r.u - m_l.u) * (m_l.rho + m_r.rho) * (m_cl + m_cr));
    if (pmax / pmin <= 2.0 && ppv >= pmin && ppv <= pmax) return ppv;
    if (ppv < pmin) {  // two-rarefaction approximation (exact if both waves are fans)
      const double z = (g - 1) / (2 * g);
      const double num = m_cl + m_cr - 0.5 * (g - 1) * (m_r.u - m_l.u);
      const double den = m_cl / std::pow(m_l.p, z) + m_cr / std::pow(m_r.p, z);
      return std::pow(num / den, 1 / z);
    }
    // two-shock approximation with the PVRS value as the estimate
    const auto gk = [&](const RiemannState& w) {
      return std::sqrt(2 / ((g + 1) * w.rho) / (ppv + (g - 1) / (g + 1) * w.p));
    };
    const double gl = gk(m_l), gr = gk(m_r);
    return (gl * m_l.p + gr * m_r.p - (m_r.u - m_l.u)) / (gl + gr);
  }

  void solve_star(double tolerance, int max_iterations) {
    const double floor = 1e-14 * std::min(m_l.p, m_r.p);
    double p = std::max(initial_guess(), floor);
    int k = 0;
    bool converged = false;
    while (k < max_iterations) {
      ++k;
      const Branch bl = branch(p, m_l, m_cl), br = branch(p, m_r, m_cr);
      double p_new = p - (bl.f + br.f + (m_r.u - m_l.u)) / (bl.df + br.df);
      if (!(p_new > 0)) p_new = std::max(0.5 * p, floor);  // keep the iterate in the domain of f
      const double change = 2 * std::abs(p_new - p) / (p_new + p);
      p = p_new;
      if (change < tolerance) {
        converged = true;
        break;
      }
    }
    if (!converged || !std::isfinite(p))
      throw std::runtime_error("ExactRiemann: Newton iteration for p* did not converge in " +
                               std::to_string(max_iterations) + " iterations");
    const double g = m_gamma;
    const Branch bl = branch(p, m_l, m_cl), br = branch(p, m_r, m_cr);
    m_star.p = p;
    m_star.u = 0.5 * (m_l.u + m_r.u) + 0.5 * (br.f - bl.f);
    m_star.iterations = k;
    const auto star_density = [&](const RiemannState& w) {
      const double r = p / w.p;
      if (p > w.p) {  // behind a shock: Rankine-Hugoniot
        const double gr = (g - 1) / (g + 1);
        return w.rho * (r + gr) / (gr * r + 1);
      }
      return w.rho * std::pow(r, 1 / g);  // behind a rarefaction: isentropic
    };
    m_star.rho_l = star_density(m_l);
    m_star.rho_r = star_density(m_r);
  }

  RiemannState m_l, m_r;
  double m_gamma;
  double m_cl = 0, m_cr = 0;
  RiemannStar m_star;
};

}  // namespace hilde::examples
