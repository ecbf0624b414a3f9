// lco2d: the 2D aeroelastic limit-cycle-oscillation driver (paper sections 5-6, test case 77).
// 2D RANS (WENO5 + LDE + Shen-Zha 4th-order viscous terms + SA) with dual time stepping and line
// Gauss-Seidel on the NLR 7301 O-grid moving rigidly with the airfoil, coupled fully (inside every
// pseudo iteration) or loosely with a 2-DOF pitch/plunge structure, a prescribed harmonic motion
// or a rigid airfoil. Non-template facade (docs/contributing.md): the solver is the one steady_airfoil
// instantiates for RANS (its TU), the case file is read here into a plain struct.
// Keys and defaults: docs/cases.md (`lco2d`), or `lco2d --list-keys`.
#pragma once

#include <array>
#include <csignal>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "hilde/core/types.hpp"
#include "steady_airfoil/steady_airfoil.hpp"

namespace hilde::io {
class CaseFile;
class Summary;
}  // namespace hilde::io

namespace hilde::examples {

enum class StructureKind { pitch_plunge, prescribed, rigid };
[[nodiscard]] std::string structure_kind_key(StructureKind k);  ///< "2dof", "prescribed", "rigid"

/// Everything an LCO run needs (defaults: Table 3 Case E on the 193 x 97 grid).
struct Lco2dConfig {
  SteadyAirfoilConfig airfoil;  ///< geometry, grid, flow, scheme (RANS; the free stream along +x)
  StructureKind structure = StructureKind::pitch_plunge;
  // 2-DOF parameters (paper Table 1; defaults from flow.mach 0.768 or 0.753)
  Real x_alpha = 0.0484, r_alpha = 0.197, delta_alpha = 0.0041, delta_h = 0.0073, mu = 942;
  Real omega_alpha = 0.31988, omega_h = 0.24306;
  Real elastic_axis = 0.25;      ///< x/c of the elastic axis (rotation point, moment reference)
  Real alpha0_deg = 0.75;        ///< wind-off pitch angle alpha_0
  Real initial_pitch_deg = 0.05;   ///< pitch angle at t = 0 (the grid starts rotated by it)
  Real aoa_deg = 0;                ///< free-stream angle of attack: a fixed incidence on top of the pitch
  bool vortex_correction = false;  ///< flow.vortex_correction: quasi-steady point vortex in the far field
  Real initial_h = 0;            ///< plunge at t = 0 [chord]
  // optional forced start-up (FASIP): alpha = alpha_0 + A sin(k t), h = 0 for that many steps
  Index startup_steps = 0;
  Real startup_amplitude_deg = 1, startup_omega = 0.2;
  // initial field: the uniform free stream (the paper's Tables 2-4) or a converged steady state at
  // the initial pose (grid at rest), iterated in pseudo time before the physical time starts
  bool steady_start = false;
  Index steady_max_iterations = 5000;
  Real steady_drop_orders = 8, steady_cfl = 50;
  Index steady_cfl_ramp = 100;
  // prescribed harmonic motion (structure.model = "prescribed")
  Real pitch_mean_deg = 0, pitch_amplitude_deg = 0, pitch_phase_deg = 0;
  Real plunge_mean = 0, plunge_amplitude = 0, plunge_phase_deg = 0;
  Real motion_omega = 0.2;  ///< circular frequency of the prescribed motion [U/c]
  // time stepping
  Real dt = 0.01;
  Index max_inner = 50, min_inner = 1;
  std::string criterion = "l2";  ///< "l2" (4 orders), "max" (max-norm), "either"
  Real drop_orders = 4, max_norm = 1e-6;
  Real cfl = 1000, cfl_start = 1;
  Index cfl_ramp = 6;
  int sweeps = 1;
  bool cache_lines = true;  ///< keep the line systems for the backward half sweep (same result, faster)
  Index lhs_every = 100;    ///< rebuild the implicit left-hand side every this many inner iterations (and when the CFL changes)
  Index steady_lhs_every = 1;  ///< the same in the steady start
  bool lhs_refactor = false;   ///< in the CFL ramp, refactor the kept blocks instead of rebuilding
  bool lhs_single = false;     ///< the kept line systems in single precision
  bool full_coupling = true;
  Real structure_tolerance = 1e-6;
  Real loads_tolerance = 0;  ///< full coupling: end a step also when c_l, c_m settled to this (0: off)
  bool extrapolate = false;  ///< start each BDF2 step from 2 Q^n - Q^{n-1} (flow and structure)
  // stop
  Real t_end = 2000;           ///< [c/U_inf]
  Real lco_tolerance = 1e-3;   ///< cycle-to-cycle relative amplitude change of a converged LCO
  Index lco_cycles = 3;        ///< over this many cycles
  /// The signal whose up-crossings delimit the cycles of the LCO analysis (docs/lco_analysis.md):
  /// pitch (the default) or plunge (when a decaying pitch-like mode still dominates alpha).
  bool lco_reference_plunge = false;
  Real wall_hours = 0;         ///< stop (with a checkpoint) after this wall time; 0: no limit
  // output
  std::string directory = "lco2d_out";
  Index every = 100;             ///< progress line interval [steps]
  Index checkpoint_every = 2000; ///< [steps]; 0: only at the end and on Ctrl-C
  bool snapshots = true;         ///< fields at 10 phases of one more cycle once the LCO has converged
  bool plots = true;             ///< run docs/plots/plot_lco.py on the history (needs python3 + matplotlib)
  std::string source = "<built-in default case>";
  std::string label = "Case E (M = 0.768, initial pitch 0.05 deg, alpha_0 = 0.75 deg)";
};

[[nodiscard]] Lco2dConfig read_lco2d_case(io::CaseFile& cf, std::string_view default_directory = "lco2d_out");
[[nodiscard]] std::string lco2d_key_table();
[[nodiscard]] Lco2dConfig default_lco2d_config();  ///< the built-in full Case E (lco2d --full)
/// The README's main job (lco2d without --case): Case E on 193 x 97 from its steady start at
/// h = 6 mm with the fast inner iteration, to the converged LCO (= cases/case_e_193_fast.toml).
[[nodiscard]] Lco2dConfig main_lco2d_config();
/// The quick case: Case E on a coarse grid for a short record (lco2d --quick).
[[nodiscard]] Lco2dConfig quick_lco2d_config();
[[nodiscard]] Lco2dConfig load_lco2d_case(const std::string& path);

/// One row of the history (one physical step).
struct LcoHistoryRow {
  Index step = 0;
  Real t = 0, h = 0, alpha_deg = 0, cl = 0, cd = 0, cm = 0;
  Index inner = 0;
  Real l2_first = 0, l2_last = 0, max_last = 0, structure_residual = 0;
  bool converged = false;
};

struct LcoProgress {
  Index step = 0;
  Real t = 0, h_mm = 0, alpha_deg = 0, cl = 0, cm = 0;
  Index inner = 0;
  double seconds_per_step = 0, eta_seconds = 0;
  std::string eta_to;  ///< the end eta_seconds estimates: "t_end", "stop.wall_hours" or "the snapshot cycle's end"
  std::string lco;     ///< the state of the oscillation analysis in words
};

struct LcoHooks {
  std::function<void(const LcoProgress&)> progress;
  std::function<void(const std::string&)> message;
  const volatile std::sig_atomic_t* stop = nullptr;
};

/// Per-cycle and converged LCO figures (analysis/oscillation.hpp), dimensional where stated.
struct LcoCycle {
  Real t_start = 0, period = 0, frequency_hz = 0, h_mm = 0, alpha_deg = 0, phase_deg = 0;
  Real mean_alpha_deg = 0, mean_h_mm = 0, mean_cl = 0, mean_cm = 0;
};

struct Lco2dResult {
  Index steps = 0, cells = 0;
  Real t = 0;
  std::string stop;  ///< "converged", "t_end", "wall_time", "interrupted", "non_physical"
  std::string stop_detail;
  std::string status;  ///< the oscillation analysis' state ("converged", "growing", ...)
  bool lco_converged = false;
  LcoCycle converged;              ///< mean over the converged cycles (or the last cycles)
  std::vector<LcoCycle> cycles;
  Real last_relative_change = 0;
  Index inner_total = 0, inner_max = 0, inner_capped = 0;
  Index retried_steps = 0;  ///< steps taken again at a lower pseudo CFL after a non-physical iterate
  // the steady start (startup.field = "steady"; zero otherwise and on a restart)
  Index steady_iterations = 0;
  Real steady_drop = 0, steady_cl = 0, steady_cm = 0;
  double steady_seconds = 0;
  double wall_seconds = 0, seconds_per_step = 0;
  double checkpoint_seconds = 0;  ///< longest checkpoint write
  long long checkpoint_bytes = 0;
  Real u_inf = 0;  ///< m/s, from M and T_inf
  Real wind_off_frequency_1 = 0, wind_off_frequency_2 = 0;  ///< [U/c]
  std::vector<std::string> files;
};

/// Runs (or, with `restart` a checkpoint file, continues) the case; writes history.csv,
/// checkpoints, snapshots and plots to cfg.directory. Throws std::invalid_argument for bad input.
[[nodiscard]] Lco2dResult run_lco2d(const Lco2dConfig& cfg, const LcoHooks& hooks = {}, const std::string& restart = "");

void add_lco2d_summary(io::Summary& s, const Lco2dConfig& cfg, const Lco2dResult& r);
/// The drivers' console (lco2d, lco3d): messages and progress lines on stdout, flushed; Ctrl-C
/// stops after the current step.
[[nodiscard]] LcoHooks console_lco_hooks();
/// The end-of-run report of lco2d and lco3d on stdout.
void print_lco_result(const Lco2dResult& r);

/// The history CSV header (docs/plots/plot_lco.py reads it).
inline constexpr const char* lco_history_header =
    "step,t,h,h_mm,alpha_deg,cl,cd,cm,inner,l2_first,l2_last,max_last,structure_residual,converged";

}  // namespace hilde::examples
