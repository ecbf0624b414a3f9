// Non-template part of the shock-tube facade: problem definitions, error norms against the exact
// Riemann solution or a fine-grid reference, CSV output. Instantiates no solver.
#include "shock_tube/shock_tube.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

#include "shock_tube/lib/configurations.hpp"

namespace hilde::examples::shock_tube {

namespace {
constexpr double sod_x0 = 0.5;
constexpr RiemannState sod_left{1.0, 0.0, 1.0};
constexpr RiemannState sod_right{0.125, 0.0, 0.1};

RiemannState sod_initial(double x) { return x < sod_x0 ? sod_left : sod_right; }

RiemannState shu_osher_initial(double x) {
  if (x < -4.0) return {3.857143, 2.629369, 10.33333};
  return {1.0 + 0.2 * std::sin(5.0 * x), 0.0, 1.0};
}

void check_cells(long n, const char* what) {
  if (n < 4) throw std::invalid_argument(std::string(what) + ": need at least 4 cells, got " + std::to_string(n));
}
void check_cfl(double cfl) {
  // SSP-RK3 with these schemes is stable to about CFL 1 in 1D; beyond that the run would just blow up.
  if (!(std::isfinite(cfl) && cfl > 0 && cfl <= 1.0))
    throw std::invalid_argument("shock_tube: CFL must be in (0, 1], got " + std::to_string(cfl));
}
}  // namespace

std::string_view key(Scheme s) {
  switch (s) {
    case Scheme::weno5_lde: return "weno5_lde";
    case Scheme::weno5_roe: return "weno5_roe";
    case Scheme::muscl_roe: return "muscl_roe";
  }
  return "?";
}

std::string_view label(Scheme s) {
  switch (s) {
    case Scheme::weno5_lde: return "WENO5 + LDE";
    case Scheme::weno5_roe: return "WENO5 + Roe";
    case Scheme::muscl_roe: return "MUSCL(van Leer) + Roe";
  }
  return "?";
}

Run simulate(Scheme scheme, const Problem& problem, long n_cells, double cfl) {
  check_cells(n_cells, "simulate");
  check_cfl(cfl);
  switch (scheme) {
    case Scheme::weno5_lde: return detail::simulate_weno5_lde(problem, n_cells, cfl);
    case Scheme::weno5_roe: return detail::simulate_weno5_roe(problem, n_cells, cfl);
    case Scheme::muscl_roe: return detail::simulate_muscl_roe(problem, n_cells, cfl);
  }
  throw std::invalid_argument("simulate: unknown scheme");
}

Problem sod_problem() {
  Problem p;
  p.x_min = 0;
  p.x_max = 1;
  p.t_end = 0.2;
  p.gamma = 1.4;
  p.initial = &sod_initial;
  return p;
}

ExactRiemann sod_exact() { return ExactRiemann(sod_left, sod_right, 1.4); }

SodResult run_sod(Scheme scheme, long n_cells, double cfl) {
  check_cells(n_cells, "run_sod");
  const Problem problem = sod_problem();
  const ExactRiemann exact = sod_exact();
  SodResult r;
  r.scheme = scheme;
  r.n_cells = n_cells;
  r.cfl = cfl;
  Run run = simulate(scheme, problem, n_cells, cfl);
  r.steps = run.steps;
  r.profile = std::move(run.profile);
  const auto n = static_cast<std::size_t>(n_cells);
  const double h = (problem.x_max - problem.x_min) / static_cast<double>(n_cells);
  auto& ex = r.exact;
  ex.x = r.profile.x;
  ex.rho.resize(n);
  ex.u.resize(n);
  ex.p.resize(n);
  double l1 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double xa = problem.x_min + h * static_cast<double>(i);
    const RiemannAverage a = exact.average(xa, xa + h, problem.t_end, sod_x0);
    ex.rho[i] = a.rho;
    ex.u[i] = a.mom / a.rho;
    ex.p[i] = (problem.gamma - 1) * (a.energy - 0.5 * a.mom * a.mom / a.rho);
    l1 += std::abs(r.profile.rho[i] - a.rho);
  }
  r.l1_rho = l1 / static_cast<double>(n);
  return r;
}

Problem shu_osher_problem() {
  Problem p;
  p.x_min = -5;
  p.x_max = 5;
  p.t_end = 1.8;
  p.gamma = 1.4;
  p.initial = &shu_osher_initial;
  return p;
}

Run shu_osher_reference(Scheme scheme, long n_reference, double cfl) {
  check_cells(n_reference, "shu_osher_reference");
  return simulate(scheme, shu_osher_problem(), n_reference, cfl);
}

ShuOsherResult run_shu_osher(Scheme scheme, long n_cells, const Run& reference, Scheme reference_scheme, double cfl) {
  check_cells(n_cells, "run_shu_osher");
  const auto n_reference = static_cast<long>(reference.profile.rho.size());
  if (n_reference <= n_cells || n_reference % n_cells != 0)
    throw std::invalid_argument("run_shu_osher: the reference grid (" + std::to_string(n_reference) +
                                " cells) must be a multiple of, and finer than, the coarse grid (" +
                                std::to_string(n_cells) + " cells)");
  const Problem problem = shu_osher_problem();
  ShuOsherResult r;
  r.scheme = scheme;
  r.reference_scheme = reference_scheme;
  r.n_cells = n_cells;
  r.n_reference = n_reference;
  r.cfl = cfl;
  Run coarse = simulate(scheme, problem, n_cells, cfl);
  r.steps = coarse.steps;
  r.profile = std::move(coarse.profile);
  // Average the reference onto the coarse cells: each coarse cell holds `ratio` fine cells exactly;
  // the conserved variables are averaged, then converted back.
  const auto n = static_cast<std::size_t>(n_cells);
  const auto ratio = static_cast<std::size_t>(n_reference / n_cells);
  const auto& fine = reference.profile;
  auto& rc = r.reference_on_coarse;
  rc.x = r.profile.x;
  rc.rho.assign(n, 0.0);
  rc.u.assign(n, 0.0);
  rc.p.assign(n, 0.0);
  double l1 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double rho = 0, mom = 0, energy = 0;
    for (std::size_t k = i * ratio; k < (i + 1) * ratio; ++k) {
      const double d = fine.rho[k], u = fine.u[k], p = fine.p[k];
      rho += d;
      mom += d * u;
      energy += p / (problem.gamma - 1) + 0.5 * d * u * u;
    }
    rho /= static_cast<double>(ratio);
    mom /= static_cast<double>(ratio);
    energy /= static_cast<double>(ratio);
    rc.rho[i] = rho;
    rc.u[i] = mom / rho;
    rc.p[i] = (problem.gamma - 1) * (energy - 0.5 * mom * mom / rho);
    l1 += std::abs(r.profile.rho[i] - rho);
  }
  r.l1_rho = l1 / static_cast<double>(n);
  return r;
}

double observed_order(double e_coarse, double e_fine, long n_coarse, long n_fine) {
  return std::log(e_coarse / e_fine) / std::log(static_cast<double>(n_fine) / static_cast<double>(n_coarse));
}

void write_csv(const std::string& path, const std::vector<std::string>& columns,
               const std::vector<const std::vector<double>*>& data) {
  if (columns.size() != data.size() || data.empty())
    throw std::invalid_argument("write_csv: need one data vector per column");
  const std::size_t rows = data.front()->size();
  for (const auto* d : data)
    if (d->size() != rows) throw std::invalid_argument("write_csv: columns of '" + path + "' differ in length");
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot open CSV file '" + path + "' for writing");
  f.precision(12);
  for (std::size_t c = 0; c < columns.size(); ++c) f << (c ? "," : "") << columns[c];
  f << '\n';
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t c = 0; c < data.size(); ++c) f << (c ? "," : "") << (*data[c])[i];
    f << '\n';
  }
  if (!f) throw std::runtime_error("error while writing CSV file '" + path + "'");
}

}  // namespace hilde::examples::shock_tube
