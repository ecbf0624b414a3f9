// The isentropic-vortex facade: exact state, dispatch to the per-configuration TUs, the grid
// study and its reporting (tables, summary keys, CSV). Nothing here depends on a solver type.
#include "isentropic_vortex/isentropic_vortex.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "hilde/core/assert.hpp"
#include "hilde/io/summary.hpp"
#include "isentropic_vortex/lib/run_vortex_impl.hpp"

namespace hilde::examples {

namespace {
constexpr Real pi = 3.14159265358979323846;
}

std::string vortex_scheme_key(VortexScheme s) {
  switch (s) {
    case VortexScheme::weno5_lde: return "weno5_lde";
    case VortexScheme::weno5_roe: return "weno5_roe";
    case VortexScheme::muscl_roe: return "muscl_roe";
    case VortexScheme::weno5_lde_tc: return "weno5_lde_tc";
  }
  return "?";
}

std::string vortex_scheme_label(VortexScheme s) {
  switch (s) {
    case VortexScheme::weno5_lde: return "WENO5+LDE";
    case VortexScheme::weno5_roe: return "WENO5+Roe";
    case VortexScheme::muscl_roe: return "MUSCL(vanLeer)+Roe";
    case VortexScheme::weno5_lde_tc: return "WENO5+LDE transverse-corrected";
  }
  return "?";
}

void VortexConfig::validate() const {
  require(n >= 4, "vortex: need at least 4 cells per axis, got " + std::to_string(n));
  require(std::isfinite(half_width) && half_width > 0, "vortex: half_width must be > 0");
  require(std::isfinite(beta) && beta >= 0, "vortex: beta must be >= 0");
  require(std::isfinite(gamma) && gamma > 1, "vortex: gamma must be > 1");
  const Real au = std::abs(u_inf), av = std::abs(v_inf);
  require(std::isfinite(au) && std::isfinite(av) && std::max(au, av) > 0 && (au == av || au == 0 || av == 0),
          "vortex: the free stream must have |u| = |v| or one component zero (so a period exists)");
  require(periods >= 1 && periods == std::floor(periods) && periods <= 100,
          "vortex: periods must be a whole number in [1, 100] (the exact solution is then the initial field)");
  require(std::isfinite(cfl) && cfl > 0, "vortex: cfl must be > 0");
  require(std::isfinite(dt_coefficient), "vortex: dt_coefficient must be finite");
  require(n_gauss >= 1 && n_gauss <= 5, "vortex: n_gauss must be 1..5");
}

Real vortex_period(const VortexConfig& cfg) {
  return 2 * cfg.half_width / std::max(std::abs(cfg.u_inf), std::abs(cfg.v_inf));
}

std::array<Real, 4> vortex_state(const VortexConfig& cfg, Real x, Real y) {
  // u' = -beta/(2 pi) e^((1-r^2)/2) y, v' = beta/(2 pi) e^((1-r^2)/2) x,
  // T = 1 - (g-1) beta^2 / (8 g pi^2) e^(1-r^2), rho = T^(1/(g-1)), p = rho T = rho^g.
  const Real g = cfg.gamma;
  const Real r2 = x * x + y * y;
  const Real e = std::exp(0.5 * (1 - r2));
  const Real du = cfg.beta / (2 * pi) * e;
  const Real t = 1 - (g - 1) * cfg.beta * cfg.beta / (8 * g * pi * pi) * e * e;
  const Real rho = std::pow(t, 1 / (g - 1));
  return {rho, cfg.u_inf - du * y, cfg.v_inf + du * x, rho * t};
}

Real vortex_free_stream_dt(const VortexConfig& cfg, Real h) {
  const Real c = std::sqrt(cfg.gamma);  // rho = p = 1
  return cfg.cfl * h / (std::abs(cfg.u_inf) + std::abs(cfg.v_inf) + 2 * c);
}

VortexRun run_vortex(VortexScheme scheme, const VortexConfig& cfg) {
  switch (scheme) {
    case VortexScheme::weno5_lde: return detail::run_vortex_weno5_lde(cfg);
    case VortexScheme::weno5_roe: return detail::run_vortex_weno5_roe(cfg);
    case VortexScheme::muscl_roe: return detail::run_vortex_muscl_roe(cfg);
    case VortexScheme::weno5_lde_tc: return detail::run_vortex_weno5_lde_tc(cfg);
  }
  throw std::invalid_argument("vortex: unknown scheme");
}

const std::vector<VortexRun>& VortexStudy::of(VortexScheme s) const {
  for (std::size_t k = 0; k < schemes.size(); ++k)
    if (schemes[k] == s) return runs[k];
  throw std::invalid_argument("vortex study: scheme " + vortex_scheme_key(s) + " was not run");
}

VortexStudy run_vortex_study(const std::vector<VortexScheme>& schemes, const std::vector<Index>& grids,
                             VortexConfig base, void (*progress)(const VortexRun&)) {
  require(!schemes.empty() && !grids.empty(), "vortex study: need at least one scheme and one grid");
  require(std::is_sorted(grids.begin(), grids.end()) && std::adjacent_find(grids.begin(), grids.end()) == grids.end(),
          "vortex study: grids must be strictly increasing");
  VortexStudy study;
  study.schemes = schemes;
  study.grids = grids;
  if (base.dt_coefficient < 0) {
    const Real h0 = 2 * base.half_width / static_cast<Real>(grids.front());
    base.dt_coefficient = vortex_free_stream_dt(base, h0) / std::pow(h0, 5.0 / 3.0);
  }
  study.dt_coefficient = base.dt_coefficient;
  study.config = base;
  for (VortexScheme s : schemes) {
    std::vector<VortexRun> row;
    for (Index n : grids) {
      VortexConfig c = base;
      c.n = n;
      row.push_back(run_vortex(s, c));
      if (progress) progress(row.back());
    }
    study.runs.push_back(std::move(row));
  }
  return study;
}

std::vector<Real> observed_orders(const std::vector<VortexRun>& runs, bool linf) {
  std::vector<Real> o;
  for (std::size_t k = 1; k < runs.size(); ++k) {
    const Real a = linf ? runs[k - 1].linf_rho : runs[k - 1].l1_rho;
    const Real b = linf ? runs[k].linf_rho : runs[k].l1_rho;
    o.push_back(std::log(a / b) / std::log(runs[k - 1].h / runs[k].h));
  }
  return o;
}

Real equivalent_grid(const std::vector<VortexRun>& ref, Real target, bool linf, bool* extrapolated, Real tail_order) {
  require(ref.size() >= 2, "equivalent_grid: need at least two runs");
  auto err = [&](std::size_t k) { return std::log(linf ? ref[k].linf_rho : ref[k].l1_rho); };
  auto ln_n = [&](std::size_t k) { return std::log(static_cast<Real>(ref[k].n)); };
  const std::size_t last = ref.size() - 1;
  std::size_t first = last;  // start of the monotonically falling tail
  while (first > 0 && err(first - 1) > err(first)) --first;
  if (extrapolated) *extrapolated = false;
  const Real t = std::log(target);
  if (first == last || t > err(first)) return std::numeric_limits<Real>::quiet_NaN();
  for (std::size_t k = first; k < last; ++k) {
    if (t >= err(k + 1)) {
      const Real slope = (ln_n(k + 1) - ln_n(k)) / (err(k + 1) - err(k));
      return std::exp(ln_n(k) + slope * (t - err(k)));
    }
  }
  if (extrapolated) *extrapolated = true;
  const Real slope = tail_order > 0 ? -1.0 / tail_order : (ln_n(last) - ln_n(last - 1)) / (err(last) - err(last - 1));
  return std::exp(ln_n(last) + slope * (t - err(last)));
}

std::string format_vortex_study(const VortexStudy& study, VortexScheme reference) {
  const VortexConfig& c = study.config;
  std::string out;
  out += fmt::format(
      "Isentropic vortex (Shu): beta = {:g}, free stream (rho, u, v, p) = (1, {:g}, {:g}, 1), gamma = {:g},\n", c.beta,
      c.u_inf, c.v_inf, c.gamma);
  out += fmt::format("periodic box [-{0:g}, {0:g}]^2, t = {1:g} ({2:g} period{3}); density errors against the exact\n",
                     c.half_width, c.periods * vortex_period(c), c.periods, c.periods == 1 ? "" : "s");
  const std::string dt = study.dt_coefficient > 0
                             ? fmt::format("min(CFL {:g} step, C h^(5/3)), C = {:.4f}", c.cfl, study.dt_coefficient)
                             : fmt::format("CFL {:g} step (no h^(5/3) cap)", c.cfl);
  out += fmt::format("cell averages ({0}x{0} Gauss); dt = {1}; WENO5 eps = {2:g}, p = {3}.\n", c.n_gauss, dt,
                     c.weno_epsilon, c.weno_exponent);
  for (std::size_t s = 0; s < study.schemes.size(); ++s) {
    const auto& runs = study.runs[s];
    const auto o1 = observed_orders(runs, false), oi = observed_orders(runs, true);
    out += fmt::format("\n{}\n", vortex_scheme_label(study.schemes[s]));
    out += fmt::format("{:>6} {:>8} {:>7} {:>12} {:>6} {:>12} {:>6} {:>9}\n", "n", "h", "steps", "L1(rho)", "order",
                       "Linf(rho)", "order", "time[s]");
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const auto& r = runs[k];
      const std::string a = k ? fmt::format("{:6.2f}", o1[k - 1]) : std::string(6, ' ');
      const std::string b = k ? fmt::format("{:6.2f}", oi[k - 1]) : std::string(6, ' ');
      out += fmt::format("{:>6} {:8.4f} {:>7} {:12.4e} {} {:12.4e} {} {:9.2f}\n", r.n, r.h, r.steps, r.l1_rho, a,
                         r.linf_rho, b, r.seconds);
    }
  }
  bool have_ref = std::find(study.schemes.begin(), study.schemes.end(), reference) != study.schemes.end();
  if (!have_ref || study.grids.size() < 2) return out;
  const auto& ref = study.of(reference);
  for (bool linf : {false, true}) {
    out += fmt::format("\nError ratio {} / scheme at equal grid ({}):\n{:>6}", vortex_scheme_label(reference),
                       linf ? "Linf" : "L1", "n");
    for (VortexScheme s : study.schemes)
      if (s != reference) out += fmt::format(" {:>12}", vortex_scheme_label(s));
    out += "\n";
    for (std::size_t k = 0; k < study.grids.size(); ++k) {
      out += fmt::format("{:>6}", study.grids[k]);
      for (std::size_t s = 0; s < study.schemes.size(); ++s) {
        if (study.schemes[s] == reference) continue;
        const auto& r = study.runs[s][k];
        out += fmt::format(" {:12.2f}", linf ? ref[k].linf_rho / r.linf_rho : ref[k].l1_rho / r.l1_rho);
      }
      out += "\n";
    }
  }
  out += fmt::format(
      "\nCells per axis {} needs for the same L1 error: log-log interpolation of its errors\n"
      "(- = WENO5 error above {}'s resolved range; * = extrapolated beyond its finest grid with\n"
      "its last observed order, and in brackets with its formal order 2):\n{:>6}",
      vortex_scheme_label(reference), vortex_scheme_label(reference), "n");
  for (VortexScheme s : study.schemes)
    if (s != reference) out += fmt::format(" {:>16}", vortex_scheme_label(s));
  out += "\n";
  for (std::size_t k = 0; k < study.grids.size(); ++k) {
    out += fmt::format("{:>6}", study.grids[k]);
    for (std::size_t s = 0; s < study.schemes.size(); ++s) {
      if (study.schemes[s] == reference) continue;
      bool ex = false;
      const Real n = equivalent_grid(ref, study.runs[s][k].l1_rho, false, &ex);
      std::string cell = "-";
      if (std::isfinite(n)) {
        cell = fmt::format("{:.0f}", n);
        if (ex) cell += fmt::format("* ({:.0f})", equivalent_grid(ref, study.runs[s][k].l1_rho, false, nullptr, 2.0));
      }
      out += fmt::format(" {:>16}", cell);
    }
    out += "\n";
  }
  return out;
}

void add_vortex_summary(io::Summary& summary, const VortexStudy& study, VortexScheme reference) {
  summary.set("vortex_dt_coefficient", study.dt_coefficient);
  summary.set("vortex_t_end", study.config.periods * vortex_period(study.config));
  summary.set("vortex_half_width", study.config.half_width);
  summary.set("vortex_weno_epsilon", study.config.weno_epsilon);
  summary.set("vortex_cfl", study.config.cfl);
  const bool have_ref = std::find(study.schemes.begin(), study.schemes.end(), reference) != study.schemes.end();
  for (std::size_t s = 0; s < study.schemes.size(); ++s) {
    const std::string key = "vortex_" + vortex_scheme_key(study.schemes[s]);
    const auto& runs = study.runs[s];
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const std::string p = key + "_n" + std::to_string(runs[k].n);
      summary.set(p + "_l1_rho", runs[k].l1_rho);
      summary.set(p + "_linf_rho", runs[k].linf_rho);
      summary.set(p + "_steps", static_cast<long long>(runs[k].steps));
      summary.set(p + "_seconds", runs[k].seconds);
      if (have_ref && study.schemes[s] != reference && study.grids.size() >= 2) {
        const auto& ref = study.of(reference);
        summary.set(p + "_ratio_to_" + vortex_scheme_key(reference) + "_l1", ref[k].l1_rho / runs[k].l1_rho);
        summary.set(p + "_ratio_to_" + vortex_scheme_key(reference) + "_linf", ref[k].linf_rho / runs[k].linf_rho);
        bool ex = false;
        const std::string q = p + "_" + vortex_scheme_key(reference) + "_equivalent_n";
        summary.set(q, equivalent_grid(ref, runs[k].l1_rho, false, &ex));  // NaN -> null: not resolved
        summary.set(q + "_extrapolated", ex);
        if (ex) summary.set(q + "_at_order2", equivalent_grid(ref, runs[k].l1_rho, false, nullptr, 2.0));
      }
    }
    if (runs.size() >= 2) {
      summary.set(key + "_order_l1_finest", observed_orders(runs, false).back());
      summary.set(key + "_order_linf_finest", observed_orders(runs, true).back());
      summary.set(key + "_order_l1_coarsest", observed_orders(runs, false).front());
    }
  }
}

void write_vortex_csv(const std::string& dir, const VortexStudy& study) {
  auto open = [&](const std::string& name) {
    std::ofstream f(dir + "/" + name);
    if (!f) throw std::runtime_error("cannot open '" + dir + "/" + name + "' for writing (does the directory exist?)");
    return f;
  };
  {
    auto f = open("vortex_errors.csv");
    f << "scheme,n,h,steps,l1_rho,linf_rho,seconds\n";
    for (std::size_t s = 0; s < study.schemes.size(); ++s)
      for (const auto& r : study.runs[s])
        f << fmt::format("{},{},{:.17g},{},{:.17g},{:.17g},{:.3f}\n", vortex_scheme_key(r.scheme), r.n, r.h, r.steps,
                         r.l1_rho, r.linf_rho, r.seconds);
  }
  for (std::size_t s = 0; s < study.schemes.size(); ++s) {
    for (const auto& r : study.runs[s]) {
      if (r.rho.empty()) continue;
      auto f = open(fmt::format("vortex_{}_n{}.csv", vortex_scheme_key(r.scheme), r.n));
      f << "x,y,rho,rho_exact,error\n";
      for (std::size_t k = 0; k < r.rho.size(); ++k)
        f << fmt::format("{:.10g},{:.10g},{:.17g},{:.17g},{:.6e}\n", r.x[k], r.y[k], r.rho[k], r.rho_exact[k],
                         r.rho[k] - r.rho_exact[k]);
    }
  }
}

}  // namespace hilde::examples
