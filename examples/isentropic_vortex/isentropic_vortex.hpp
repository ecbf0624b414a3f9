// Shu's isentropic vortex (C.-W. Shu, Lecture Notes in Mathematics 1697, Springer 1998, 325-432):
// a vortex of strength beta convected by a uniform stream across a periodic box. The exact
// solution is the initial field translated, so after one period it equals the initial cell
// averages; the error measures the scheme alone. Non-template facade (docs/contributing.md): each
// solver configuration is instantiated once, in its own TU under lib/.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "hilde/core/types.hpp"

namespace hilde::io {
class Summary;
}

namespace hilde::examples {

/// Solver configurations of the vortex study.
/// weno5_lde_tc: WENO5 + LDE with the TransverseCorrected residual form (high order in 2D).
enum class VortexScheme { weno5_lde, weno5_roe, muscl_roe, weno5_lde_tc };
inline constexpr std::array<VortexScheme, 4> all_vortex_schemes{VortexScheme::weno5_lde, VortexScheme::weno5_roe,
                                                                VortexScheme::muscl_roe, VortexScheme::weno5_lde_tc};
/// "weno5_lde", "weno5_roe", "muscl_roe", "weno5_lde_tc" (used in summary keys and file names).
[[nodiscard]] std::string vortex_scheme_key(VortexScheme s);
/// "WENO5+LDE", "WENO5+Roe", "MUSCL(vanLeer)+Roe".
[[nodiscard]] std::string vortex_scheme_label(VortexScheme s);

/// One run of the vortex problem.
struct VortexConfig {
  Index n = 40;          ///< cells per axis
  Real half_width = 10;  ///< box [-L, L]^2; the perturbation decays like exp(-r^2/2): L = 10 is periodic to round-off
  Real beta = 5;         ///< vortex strength
  Real gamma = 1.4;
  Real u_inf = 1, v_inf = 1;  ///< free stream (density, pressure 1)
  Real periods = 1;           ///< t_end = periods * period(); period = 2L / |u| along each axis
  Real cfl = 0.5;
  /// Cap of the step: > 0: dt <= dt_coefficient * h^(5/3) (so RK3's dt^3 is O(h^5)); 0: CFL step
  /// only; < 0 (default): calibrated, the cap equals the free-stream CFL step on the coarsest grid
  /// of a study (on the run's own grid for a single run).
  Real dt_coefficient = -1;
  Real weno_epsilon = 1e-2;  ///< WENO5 eps (absolute; the paper's value)
  int weno_exponent = 2;
  int n_gauss = 5;           ///< Gauss points per axis for the cell averages
  bool keep_fields = false;  ///< return final density and its error per cell
  void validate() const;
};

/// Time of one period: the smallest t with u_inf t and v_inf t both multiples of 2L.
[[nodiscard]] Real vortex_period(const VortexConfig& cfg);
/// Exact primitive state (rho, u, v, p) of the vortex at x, y and t = 0.
[[nodiscard]] std::array<Real, 4> vortex_state(const VortexConfig& cfg, Real x, Real y);
/// The CFL step of the free stream on cell size h, a guide for choosing dt_coefficient.
[[nodiscard]] Real vortex_free_stream_dt(const VortexConfig& cfg, Real h);

/// Result of one run: density errors against the exact cell averages at t_end.
struct VortexRun {
  VortexScheme scheme{};
  Index n = 0;
  Real h = 0, t_end = 0, max_dt = 0;
  Index steps = 0;
  Real l1_rho = 0;    ///< (1/area) sum |rho - rho_exact| h^2
  Real linf_rho = 0;  ///< max |rho - rho_exact|
  double seconds = 0;
  std::vector<Real> x, y, rho, rho_exact;  ///< cell centres and fields, row-major (i along x), if keep_fields
};

/// Runs one configuration; throws solver::NonPhysicalState if the run blows up.
[[nodiscard]] VortexRun run_vortex(VortexScheme scheme, const VortexConfig& cfg);

/// A grid study: every scheme on every grid, with a common dt_coefficient.
struct VortexStudy {
  VortexConfig config;  ///< the base configuration (n unused), with the dt_coefficient used
  std::vector<VortexScheme> schemes;
  std::vector<Index> grids;
  Real dt_coefficient = 0;
  std::vector<std::vector<VortexRun>> runs;  ///< runs[scheme][grid]
  [[nodiscard]] const std::vector<VortexRun>& of(VortexScheme s) const;
};

/// Runs the study. With base.dt_coefficient < 0 the step cap C h^(5/3) is calibrated to equal the
/// free-stream CFL step on the coarsest grid, so it binds on every finer grid; otherwise C is used
/// as given (0: CFL only). `progress` (may be null) is called after each run.
[[nodiscard]] VortexStudy run_vortex_study(const std::vector<VortexScheme>& schemes, const std::vector<Index>& grids,
                                           VortexConfig base, void (*progress)(const VortexRun&) = nullptr);

/// Observed orders log(e_{k-1}/e_k)/log(h_{k-1}/h_k), one fewer than the runs.
[[nodiscard]] std::vector<Real> observed_orders(const std::vector<VortexRun>& runs, bool linf = false);
/// Cells per axis the runs `ref` would need to reach error `target`, piecewise-linear in
/// log(n)-log(error) over the tail of `ref` where the error falls monotonically. Below the finest
/// error it extrapolates with `tail_order` if > 0, else with the slope of the last pair, and sets
/// *extrapolated. Returns NaN when target is above the tail's coarsest error (not resolved).
[[nodiscard]] Real equivalent_grid(const std::vector<VortexRun>& ref, Real target, bool linf, bool* extrapolated,
                                   Real tail_order = 0);
/// The study's tables as plain text (the output that docs/validation.md, section 3 quotes).
[[nodiscard]] std::string format_vortex_study(const VortexStudy& study, VortexScheme reference);
/// Flat summary keys: vortex_<scheme>_n<N>_{l1,linf}_rho, ..._order_{l1,linf}_finest, ratios.
void add_vortex_summary(io::Summary& summary, const VortexStudy& study, VortexScheme reference);
/// Writes <dir>/vortex_errors.csv and <dir>/vortex_<scheme>_n<N>.csv (runs with fields kept).
void write_vortex_csv(const std::string& dir, const VortexStudy& study);

}  // namespace hilde::examples
