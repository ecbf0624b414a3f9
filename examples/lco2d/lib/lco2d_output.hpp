// lco2d's non-generic output: the history CSV line, the oscillation analysis of the record in
// dimensional units, cycles.csv, the plots, the record's totals, and the progress line's time to go.
// Plain values in and out, compiled once (docs/contributing.md, "Edges stay non-generic").
#pragma once

#include <string>
#include <vector>

#include "hilde/analysis/oscillation.hpp"
#include "hilde/mesh/block_topology.hpp"
#include "hilde/mesh/rigid_motion.hpp"
#include "hilde/mesh/structured_grid.hpp"
#include "hilde/io/vtk.hpp"
#include "hilde/solver/block_field.hpp"
#include "hilde/time/implicit_options.hpp"
#include "hilde/structure/pitch_plunge_2dof.hpp"
#include "hilde/structure/prescribed_motion.hpp"
#include "lco2d/lco2d.hpp"

namespace hilde::examples::lco2d_detail {

inline constexpr Real pi = 3.14159265358979323846;
inline constexpr Real deg = pi / 180;
inline constexpr Real chord_mm = 300;  ///< test case 77: c = 0.3 m (dimensional output only)
inline constexpr Real chord_m = 0.3;

/// What must agree between a checkpoint and the case that continues it.
[[nodiscard]] std::string fingerprint(const Lco2dConfig& c, Index cells);

/// The case's options of the library: the physical step, its inner iterations, the structure's
/// parameters, and the prescribed motion (structure.model = "prescribed", or the forced start-up).
[[nodiscard]] time::DualTimeOptions dual_time_options(const Lco2dConfig& c);
[[nodiscard]] time::ImplicitOptions implicit_options(const Lco2dConfig& c);
[[nodiscard]] structure::PitchPlungeParameters pitch_plunge_parameters(const Lco2dConfig& c);
[[nodiscard]] structure::PrescribedMotionParameters prescribed_motion_parameters(const Lco2dConfig& c);

/// The snapshot arrays of the local blocks' fields (density, velocity, pressure, ... as
/// io::flow_cell_arrays, then c_p and nu_tilde) for a free stream of density rho, speed^2 u2, pressure p.
[[nodiscard]] std::vector<std::vector<io::VtkArray>> field_arrays(const std::vector<solver::BlockField<2>>& state,
                                                                 Real gamma, Real rho, Real u2, Real p);
[[nodiscard]] std::vector<std::vector<io::VtkArray>> field_arrays(const std::vector<solver::BlockField<3>>& state,
                                                                 Real gamma, Real rho, Real u2, Real p);

/// One history.csv line (with its newline) of a step.
[[nodiscard]] std::string history_line(const LcoHistoryRow& x);

/// The free-stream speed in m/s of the case (gas::ReferenceState from M and T_inf).
[[nodiscard]] Real u_inf_of(const Lco2dConfig& c);

/// The oscillation analysis of the history (cycles delimited by pitch or plunge: stop.lco_reference).
[[nodiscard]] analysis::OscillationAnalysis analyse(const std::vector<LcoHistoryRow>& rows, const Lco2dConfig& c);

/// The analysis in words for the progress line.
[[nodiscard]] std::string describe(const analysis::OscillationAnalysis& a, Real u_inf);

/// The grid blocks at the current position of the motion (for the field snapshots).
[[nodiscard]] std::vector<mesh::StructuredGrid<2>> moved_blocks(const mesh::MultiBlockGrid<2>& g,
                                                               const mesh::RigidMotion<2>& m);
[[nodiscard]] std::vector<mesh::StructuredGrid<3>> moved_blocks(const mesh::MultiBlockGrid<3>& g,
                                                               const mesh::RigidMotion<3>& m);

/// Where the run ends, for the time to go: the step count of stop.t_end, and when the LCO has
/// converged the end of the snapshot cycle; the wall-time limit if it comes first.
struct RunEnd {
  Index total_steps = 0;
  Real dt = 0;
  bool snapshot_mode = false;
  Real snapshot_end = 0;  ///< t at the end of the snapshot cycle
  double wall_hours = 0;
};
/// Fills p.eta_seconds and p.eta_to at step `step`, time `t`, `seconds_per_step` and the wall time
/// used so far.
void time_to_go(LcoProgress& p, const RunEnd& end, Index step, Real t, double seconds_per_step, double wall_used);

/// At the end of a run: the whole record's inner-iteration totals, the analysis, cycles.csv and
/// the plots (docs/plots/plot_lco.py through python3 with matplotlib) into r, cfg.directory.
void finish_record(Lco2dResult& r, const std::vector<LcoHistoryRow>& rows, const Lco2dConfig& cfg,
                   const std::string& history_path, const LcoHooks& hooks);

}  // namespace hilde::examples::lco2d_detail
