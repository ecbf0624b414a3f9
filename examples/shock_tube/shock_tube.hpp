// Shock-tube verification of the 1D Euler solver: Sod's problem against the exact Riemann solution
// and the Shu-Osher shock/entropy-wave interaction against a fine-grid solution.
// Non-template facade (docs/contributing.md): every solver configuration is instantiated once, in its
// own TU under lib/; the driver main.cpp and tests/regression link the result.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "common/exact_riemann.hpp"

namespace hilde::examples::shock_tube {

/// Reconstruction + flux combinations that are instantiated (all with SSP-RK3 in time).
enum class Scheme {
  weno5_lde,  ///< Weno5 (eps = 1e-2, exponent 2) + LowDiffusionECusp
  weno5_roe,  ///< Weno5 (eps = 1e-2, exponent 2) + Roe (Harten fix 0.1)
  muscl_roe,  ///< Muscl<VanLeer> + Roe (Harten fix 0.1)
};

inline constexpr Scheme all_schemes[] = {Scheme::weno5_lde, Scheme::weno5_roe, Scheme::muscl_roe};

/// Key used in summaries and file names, e.g. "weno5_lde".
[[nodiscard]] std::string_view key(Scheme s);
/// Human-readable name, e.g. "WENO5 + LDE".
[[nodiscard]] std::string_view label(Scheme s);

/// Cell-centred primitive profile of a 1D solution.
struct Profile {
  std::vector<double> x, rho, u, p;
};

/// Initial value problem on [x_min, x_max] with transmissive ends.
struct Problem {
  double x_min = 0, x_max = 1;
  double t_end = 0.2;
  double gamma = 1.4;
  /// Initial primitive state at x (plain function pointer: the edges stay non-generic).
  RiemannState (*initial)(double x) = nullptr;
};

/// Result of one solver run. Error norms in this example are domain means,
/// L1 = (1/|domain|) integral |e| dx = (1/N) sum_i |e_i| on N equal cells.
struct Run {
  Profile profile;
  long steps = 0;
  double t_end = 0;
};

/// Solves `problem` on n_cells cells with the scheme and CFL number. Initial cell averages use a
/// 4-point Gauss rule. Throws std::invalid_argument for bad input, solver::NonPhysicalState (a
/// std::runtime_error) when the solution breaks down.
[[nodiscard]] Run simulate(Scheme scheme, const Problem& problem, long n_cells, double cfl);

// --- Sod ---------------------------------------------------------------------------------------
/// Sod's problem: [0, 1], diaphragm at 0.5, (rho, u, p) = (1, 0, 1) | (0.125, 0, 0.1), t = 0.2.
[[nodiscard]] Problem sod_problem();
/// The exact solution of Sod's problem.
[[nodiscard]] ExactRiemann sod_exact();

struct SodResult {
  Scheme scheme{};
  long n_cells = 0;
  double cfl = 0;
  long steps = 0;
  double l1_rho = 0;       ///< (1/N) sum |rho_i - exact cell average of rho| (= h sum |...| on [0, 1])
  Profile profile;         ///< numerical solution at t = 0.2
  Profile exact;           ///< exact cell averages (rho, and u, p from the averaged conserved variables)
};

[[nodiscard]] SodResult run_sod(Scheme scheme, long n_cells, double cfl = 0.5);

// --- Shu-Osher ---------------------------------------------------------------------------------
/// Shu & Osher (1989), doi:10.1016/0021-9991(89)90222-2: [-5, 5], a Mach 3 shock at
/// x = -4 running into rho = 1 + 0.2 sin(5x); t = 1.8.
[[nodiscard]] Problem shu_osher_problem();

struct ShuOsherResult {
  Scheme scheme{};
  Scheme reference_scheme{};
  long n_cells = 0;
  long n_reference = 0;
  double cfl = 0;
  long steps = 0;
  double l1_rho = 0;            ///< (1/N) sum |rho_i - reference averaged onto cell i|
  Profile profile;              ///< the n_cells solution
  Profile reference_on_coarse;  ///< the reference averaged onto the n_cells grid (conserved averages)
};

/// Fine-grid reference for the Shu-Osher problem: `simulate(scheme, shu_osher_problem(), n, cfl)`.
[[nodiscard]] Run shu_osher_reference(Scheme scheme, long n_reference, double cfl = 0.5);

/// Runs the Shu-Osher problem on n_cells with `scheme` and measures the L1 density difference to
/// `reference` (a run on a multiple of n_cells, e.g. from shu_osher_reference) on the coarse grid.
[[nodiscard]] ShuOsherResult run_shu_osher(Scheme scheme, long n_cells, const Run& reference,
                                           Scheme reference_scheme, double cfl = 0.5);

// --- helpers -------------------------------------------------------------------------------------
/// Observed order log(e_coarse / e_fine) / log(n_fine / n_coarse).
[[nodiscard]] double observed_order(double e_coarse, double e_fine, long n_coarse, long n_fine);
/// Writes a CSV with header `columns` and one row per index of the equally long `data` vectors.
void write_csv(const std::string& path, const std::vector<std::string>& columns,
               const std::vector<const std::vector<double>*>& data);

}  // namespace hilde::examples::shock_tube
