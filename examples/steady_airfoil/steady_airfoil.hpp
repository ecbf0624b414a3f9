// Steady inviscid flow past an airfoil: an O-grid (generated from Selig/Lednicer coordinates or
// read from a Plot3D file) split into blocks, the explicit multi-block Euler solver with local
// time stepping to a steady state, forces, surface Cp, fields. Non-template facade
// (docs/contributing.md): each solver configuration is instantiated once, in its own TU under lib/; the case
// file is read here into a plain struct. Keys and defaults: docs/cases.md (`steady_airfoil`).
#pragma once

#include <array>
#include <csignal>
#include <functional>
#include <string>
#include <vector>

#include "hilde/core/types.hpp"

namespace hilde::io {
class CaseFile;
class Summary;
}  // namespace hilde::io

namespace hilde::examples {

/// Solver configurations of the steady airfoil driver (one TU each under lib/).
enum class AirfoilScheme { weno5_lde, weno5_roe, muscl_roe };
/// "WENO5+LDE", "WENO5+Roe", "MUSCL(vanLeer)+Roe".
[[nodiscard]] std::string airfoil_scheme_label(AirfoilScheme s);

/// Equations of the run (flow.model): Euler (slip wall), laminar Navier-Stokes or RANS with
/// Spalart-Allmaras (no-slip adiabatic wall, Shen-Zha 4th-order viscous terms, WENO5 only).
enum class FlowModel { euler, laminar, sa };
/// "euler", "laminar", "sa" (the case-file and summary spelling).
[[nodiscard]] std::string flow_model_key(FlowModel m);

/// Everything a run needs; read_steady_airfoil_case() fills it from a case file (the defaults of
/// the members below are those of the built-in case: NLR 7301, M = 0.768, alpha = -0.2 deg).
struct SteadyAirfoilConfig {
  // geometry: exactly one of coordinates / grid_file (both empty: the default NLR 7301 file)
  std::string coordinates;  ///< airfoil coordinates (Selig or Lednicer)
  std::string grid_file;    ///< Plot3D O-grid (one block, wall at j = 0, seam i = 0 == i = ni-1)
  Real chord = 1;           ///< reference chord of a Plot3D grid (coordinates: measured)
  Real moment_x = 0.25;     ///< moment reference along the chord [x/c from the leading edge]
  // grid (coordinates only)
  Index ni = 193, nj = 97;  ///< nodes; the O-cut node is counted twice
  Real y_plus = 10, reynolds = 1.727e6, first_spacing = 0, farfield = 20;
  Real le_spacing = 0.002, te_spacing = 0.0005;  ///< surface intervals at the leading and trailing edge
  std::array<int, 2> blocks{8, 2};  ///< blocks around x off the wall (one O-grid block)
  bool blocks_given = false;        ///< grid.blocks was in the case file
  // flow (non-dimensional: rho = 1, |u| = 1, p = 1 / (gamma M^2))
  Real mach = 0.768, alpha_deg = -0.2, gamma = 1.4;
  FlowModel model = FlowModel::euler;  ///< flow.model
  /// flow.vortex_correction: the far field carries the point vortex of the lift (2D, M < 1, steady
  /// iterations; docs/numerics.md "Far field"). Not given: on where it applies.
  enum class Vortex { automatic, on, off } vortex = Vortex::automatic;
  Real flow_reynolds = 1.727e6; ///< chord Reynolds number of a viscous run
  Real t_inf = 273.0;           ///< K, for Sutherland's law
  // scheme
  AirfoilScheme scheme = AirfoilScheme::weno5_lde;
  Real weno_epsilon = 1e-2;
  // solver
  bool implicit = true;   ///< solver.method: implicit Euler + line Gauss-Seidel, else explicit SSP-RK3
  Real cfl = 100.0;
  Real cfl_start = 1.0;  ///< implicit: CFL of the first iteration
  Index cfl_ramp = 100;  ///< implicit: iterations of the geometric ramp
  int sweeps = 1;        ///< implicit: symmetric sweeps per iteration
  bool roe_lhs = true;   ///< implicit: Roe-type |A| in the left-hand side (solver.lhs = "roe")
  bool cache_lines = false;  ///< implicit: keep the line systems for the backward half sweep (same result, faster)
  Index lhs_every = 1;  ///< implicit: rebuild the left-hand side every this many iterations (and when the CFL changes)
  Index max_iterations = 50000;
  Real residual_drop_orders = 8;
  Index stall_iterations = 5000;  ///< stop when the residual has no new minimum for this many iterations (0: never)
  // unsteady (dual time) phase after the steady iterations
  Index unsteady_steps = 0;
  Real unsteady_dt = 0.01;
  Index unsteady_max_inner = 50;
  Index unsteady_cfl_ramp = 10;
  Real unsteady_drop_orders = 4;
  // output
  std::string directory = "steady_airfoil_out";  ///< empty: write nothing
  Index every = 100;                             ///< progress line interval (0: none)
  bool write_fields = true, write_surface = true, write_history = true;
  std::string source = "<built-in default case>";  ///< where the configuration came from

  [[nodiscard]] bool viscous() const { return model != FlowModel::euler; }
  [[nodiscard]] bool rans() const { return model == FlowModel::sa; }
};

/// The smallest far-field distance, from the quarter chord, at which the point-vortex correction is
/// applied (flow.vortex_correction): closer, the vortex is no longer the leading term of the
/// disturbance (the airfoil's thickness and lift distribution are) [chord].
inline constexpr Real vortex_min_farfield = 5.0;

/// Reads the [geometry] (but geometry.moment_x) and [grid] keys into c; the grid defaults follow
/// c.rans and c.flow_reynolds (read those first). Shared with lco2d.
void read_airfoil_grid_keys(io::CaseFile& cf, SteadyAirfoilConfig& c);
/// Reads every key of the driver (docs/cases.md) from `cf`; does not call cf.finish().
[[nodiscard]] SteadyAirfoilConfig read_steady_airfoil_case(io::CaseFile& cf);
/// Markdown table of the keys (what `steady_airfoil --list-keys` prints and docs/cases.md holds).
[[nodiscard]] std::string steady_airfoil_key_table();
/// The built-in default case (NLR 7301, M = 0.768, alpha = -0.2 deg, 193 x 97, slip wall).
[[nodiscard]] SteadyAirfoilConfig default_steady_airfoil_config();
/// Opens, reads and finishes a case file (throws io::CaseError for any problem of it).
[[nodiscard]] SteadyAirfoilConfig load_steady_airfoil_case(const std::string& path);

/// Why the iteration stopped.
enum class StopReason { converged, stalled, max_iterations, interrupted, non_physical };
[[nodiscard]] std::string stop_reason_key(StopReason r);  ///< "converged", "stalled", ...

/// One progress report (every `every` iterations and at the end).
struct AirfoilProgress {
  Index iteration = 0;
  Real residual = 0;       ///< RMS density residual of this iteration
  Real drop_orders = 0;    ///< log10(first residual / residual)
  Real cl = 0, cd = 0, cm = 0;
  double seconds_per_iteration = 0;  ///< mean over the last interval
  double eta_seconds = 0;            ///< estimated time to go (convergence rate or max_iterations, the nearer)
};

/// Hooks of a run: a progress callback and a stop flag (set by a SIGINT handler).
struct AirfoilHooks {
  std::function<void(const AirfoilProgress&)> progress;
  std::function<void(const std::string&)> message;  ///< grid report and other lines
  const volatile std::sig_atomic_t* stop = nullptr;
};

/// One sample of the iteration history.
struct AirfoilHistoryRow {
  Index iteration = 0;
  Real residual = 0, cl = 0, cd = 0, cm = 0;
};

/// Outcome of a run.
struct SteadyAirfoilResult {
  AirfoilScheme scheme{};
  Real cl = 0, cd = 0, cm = 0;
  Index iterations = 0;
  Real first_residual = 0, last_residual = 0, min_residual = 0;
  Real drop_orders = 0;  ///< log10(first / last)
  StopReason stop = StopReason::max_iterations;
  std::string stop_detail;  ///< the stated reason in words
  double wall_seconds = 0;  ///< iterations only
  double setup_seconds = 0;
  Index cells = 0, ni = 0, nj = 0;
  int blocks = 0;
  Real chord = 1, x_ref = 0.25, y_ref = 0;
  std::vector<AirfoilHistoryRow> history;
  std::vector<std::array<Real, 4>> surface;  ///< x, y, cp, cf of every wall face, clockwise from the seam
  Real y_plus_max = 0, y_plus_mean = 0;      ///< viscous: first-cell-centre y+ over the wall faces
  bool vortex_correction = false;            ///< whether the far field carried the point vortex
  std::string vortex_detail;                 ///< why not, when automatic and not applied
  Real farfield_distance = 0;                ///< smallest distance of the outer boundary from the quarter chord [chord]
  // dual-time phase (unsteady.steps > 0)
  Index unsteady_steps = 0, inner_max = 0, inner_not_converged = 0;
  Real inner_mean = 0;
  double unsteady_seconds = 0;
  std::vector<Index> inner_iterations;  ///< per physical step
  /// t, c_l, c_d, c_m after every physical step (t from the start of the dual-time phase, in
  /// chords / U_inf of the chord the forces use)
  std::vector<std::array<Real, 4>> unsteady_history;
  /// The force oscillation of the dual-time phase (fixed body: vortex shedding), over its second
  /// half (the first carries the start-up transient): Strouhal number on the chord (the diameter of
  /// a circle), mean and amplitude of c_l, c_d, c_m (analysis/force_oscillation.hpp).
  struct Shedding {
    bool analysed = false;
    std::string status;  ///< "converged", "growing", "decaying", "not converged yet", "too few cycles"
    Index cycles = 0, cycles_used = 0;
    Real strouhal = 0, period = 0;
    Real cl_mean = 0, cl_amplitude = 0, cd_mean = 0, cd_amplitude = 0, cm_mean = 0, cm_amplitude = 0;
  } shedding;
  std::vector<std::string> files;            ///< files written
};

/// Builds the grid, runs to a steady state and writes the outputs of cfg (fields .vtm,
/// surface.csv, history.csv) to cfg.directory. Throws std::invalid_argument for a bad input
/// (grid file, coordinates), mesh::FoldedGrid for a grid that folds.
[[nodiscard]] SteadyAirfoilResult run_steady_airfoil(const SteadyAirfoilConfig& cfg, const AirfoilHooks& hooks = {});

/// Flat summary keys: cl, cd, cm, iterations, residual drop, stop reason, wall time, cells, ...
void add_steady_airfoil_summary(io::Summary& summary, const SteadyAirfoilConfig& cfg, const SteadyAirfoilResult& r);

}  // namespace hilde::examples
