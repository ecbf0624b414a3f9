// lco2d's non-generic output (lco2d_output.hpp).
#include "lco2d/lib/lco2d_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>

#include "common/cli.hpp"
#include "hilde/gas/reference_state.hpp"

#ifndef HILDE_SOURCE_DIR
#define HILDE_SOURCE_DIR "."
#endif

namespace hilde::examples::lco2d_detail {

std::string fingerprint(const Lco2dConfig& c, Index cells) {
  return fmt::format("cells={} mach={:.17g} re={:.17g} tinf={:.17g} scheme={} structure={} dt={:.17g} "
                     "alpha0={:.17g} ea={:.17g} omega=({:.17g},{:.17g}) mu={:.17g} startup={}",
                     cells, c.airfoil.mach, c.airfoil.flow_reynolds, c.airfoil.t_inf, int(c.airfoil.scheme),
                     structure_kind_key(c.structure), c.dt, c.alpha0_deg, c.elastic_axis,
                     c.omega_alpha, c.omega_h, c.mu, c.startup_steps) +
         (c.steady_start ? fmt::format(" start=steady({},{:.17g},{:.17g},{})", c.steady_max_iterations,
                                       c.steady_drop_orders, c.steady_cfl, c.steady_cfl_ramp)
                         : std::string()) +
         // a fixed incidence enters only when set, so the checkpoints of earlier versions still match
         (c.aoa_deg != 0 ? fmt::format(" aoa={:.17g}", c.aoa_deg) : std::string()) +
         (c.airfoil.model != FlowModel::sa ? " model=" + flow_model_key(c.airfoil.model) : std::string()) +
         (c.vortex_correction ? std::string(" vortex=1") : std::string());
}

time::DualTimeOptions dual_time_options(const Lco2dConfig& c) {
  time::DualTimeOptions dto;
  dto.dt = c.dt;
  dto.max_inner = c.max_inner;
  dto.min_inner = c.min_inner;
  dto.criterion = c.criterion == "l2"    ? time::InnerCriterion::l2_drop
                  : c.criterion == "max" ? time::InnerCriterion::max_norm
                                         : time::InnerCriterion::either;
  dto.l2_drop_orders = c.drop_orders;
  dto.max_norm = c.max_norm;
  dto.extrapolate = c.extrapolate;
  return dto;
}

time::ImplicitOptions implicit_options(const Lco2dConfig& c) {
  time::ImplicitOptions io;
  io.cfl = c.cfl;
  io.cfl_start = c.cfl_start;
  io.cfl_ramp = c.cfl_ramp;
  io.sweeps = c.sweeps;
  io.cache_lines = c.cache_lines;
  io.lhs_every = c.lhs_every;
  io.lhs_refactor = c.lhs_refactor;
  io.lhs_single = c.lhs_single;
  return io;
}

structure::PitchPlungeParameters pitch_plunge_parameters(const Lco2dConfig& c) {
  return structure::PitchPlungeParameters{.x_alpha = c.x_alpha, .r_alpha = c.r_alpha, .delta_alpha = c.delta_alpha,
                                          .delta_h = c.delta_h, .mu = c.mu, .omega_alpha = c.omega_alpha,
                                          .omega_h = c.omega_h};
}

structure::PrescribedMotionParameters prescribed_motion_parameters(const Lco2dConfig& c) {
  structure::PrescribedMotionParameters mp;
  if (c.structure == StructureKind::prescribed) {
    mp.omega = c.motion_omega;
    mp.alpha_mean = c.pitch_mean_deg * deg;
    mp.alpha_amp = c.pitch_amplitude_deg * deg;
    mp.alpha_phase = c.pitch_phase_deg * deg;
    mp.h_mean = c.plunge_mean;
    mp.h_amp = c.plunge_amplitude;
    mp.h_phase = c.plunge_phase_deg * deg;
  } else {  // the forced start-up
    mp.omega = c.startup_omega;
    mp.alpha_mean = c.alpha0_deg * deg;
    mp.alpha_amp = c.startup_amplitude_deg * deg;
  }
  return mp;
}

namespace {
template <int D>
std::vector<std::vector<io::VtkArray>> field_arrays_of(const std::vector<solver::BlockField<D>>& state, Real gamma,
                                                       Real rho, Real u2, Real p) {
  std::vector<std::vector<io::VtkArray>> fields;
  const Real q_inf = 0.5 * rho * u2;
  for (const auto& q : state) {
    auto arrays = io::flow_cell_arrays<D>(q, gamma);
    io::VtkArray cp{"cp", 1, arrays[2].values};
    for (Real& v : cp.values) v = (v - p) / q_inf;
    arrays.push_back(std::move(cp));
    if (q.n_vars() > D + 2)  // RANS: the SA variable, in VTK's cell order as the other arrays
      arrays.push_back(io::make_cell_array<D>("nu_tilde", 1, q.cells(), [&](const std::array<Index, D>& i, Real* o) {
        o[0] = q.cell(i)[D + 2] / q.cell(i)[0];
      }));
    fields.push_back(std::move(arrays));
  }
  return fields;
}

template <int D>
std::vector<mesh::StructuredGrid<D>> moved_blocks_of(const mesh::MultiBlockGrid<D>& g, const mesh::RigidMotion<D>& m) {
  std::vector<mesh::StructuredGrid<D>> out = g.blocks;
  for (auto& b : out) {
    std::array<Index, D> nodes{};
    for (int d = 0; d < D; ++d) nodes[d] = b.nodes(d);
    solver::for_each_cell<D>(nodes, [&](const std::array<Index, D>& i) { b.set_node(i, m.position(b.node(i))); });
  }
  return out;
}
}  // namespace

std::vector<std::vector<io::VtkArray>> field_arrays(const std::vector<solver::BlockField<2>>& state, Real gamma,
                                                    Real rho, Real u2, Real p) {
  return field_arrays_of<2>(state, gamma, rho, u2, p);
}
std::vector<std::vector<io::VtkArray>> field_arrays(const std::vector<solver::BlockField<3>>& state, Real gamma,
                                                    Real rho, Real u2, Real p) {
  return field_arrays_of<3>(state, gamma, rho, u2, p);
}

std::string history_line(const LcoHistoryRow& x) {
  return fmt::format("{},{:.6f},{:.10e},{:.8e},{:.10e},{:.10g},{:.10g},{:.10g},{},{:.6e},{:.6e},{:.6e},{:.6e},{}\n", x.step,
                     x.t, x.h, x.h * chord_mm, x.alpha_deg, x.cl, x.cd, x.cm, x.inner, x.l2_first, x.l2_last,
                     x.max_last, x.structure_residual, x.converged ? 1 : 0);
}

Real u_inf_of(const Lco2dConfig& c) {
  return gas::ReferenceState(c.airfoil.mach, c.airfoil.flow_reynolds, c.airfoil.t_inf, c.airfoil.gamma).speed_si();
}

analysis::OscillationAnalysis analyse(const std::vector<LcoHistoryRow>& rows, const Lco2dConfig& c) {
  std::vector<Real> t, h, a, cl, cm;
  for (const auto& x : rows) {
    t.push_back(x.t);
    h.push_back(x.h);
    a.push_back(x.alpha_deg);
    cl.push_back(x.cl);
    cm.push_back(x.cm);
  }
  analysis::OscillationOptions o;
  o.converged_cycles = c.lco_cycles;
  o.tolerance = c.lco_tolerance;
  o.tolerance_h = c.lco_tolerance;
  o.reference = c.lco_reference_plunge ? analysis::ReferenceSignal::plunge : analysis::ReferenceSignal::pitch;
  o.min_amplitude = c.lco_reference_plunge ? 1e-9 : 1e-6;  // c or deg: below this a wiggle is no cycle
  return analysis::analyse_oscillation(t, h, a, cl, cm, o);
}

namespace {
LcoCycle cycle_of(const analysis::Cycle& y, Real u_inf) {
  LcoCycle z;
  z.t_start = y.t_start;
  z.period = y.period;
  z.frequency_hz = y.frequency * u_inf / chord_m;
  z.h_mm = y.h.amplitude * chord_mm;
  z.alpha_deg = y.alpha.amplitude;
  z.phase_deg = y.phase_deg;
  z.mean_alpha_deg = y.alpha.mean;
  z.mean_h_mm = y.h.mean * chord_mm;
  z.mean_cl = y.cl.mean;
  z.mean_cm = y.cm.mean;
  return z;
}
}  // namespace

std::string describe(const analysis::OscillationAnalysis& a, Real u_inf) {
  if (a.cycles.empty()) return "no complete cycle yet";
  const auto& y = a.cycles.back();
  return fmt::format("{} cycles, last: h {:.4f} mm, alpha {:.4f} deg, {:.2f} Hz, change {:+.2e}; {}", a.cycles.size(),
                     y.h.amplitude * chord_mm, y.alpha.amplitude, y.frequency * u_inf / chord_m,
                     a.last_relative_change, analysis::to_string(a.status));
}

std::vector<mesh::StructuredGrid<2>> moved_blocks(const mesh::MultiBlockGrid<2>& g, const mesh::RigidMotion<2>& m) {
  return moved_blocks_of<2>(g, m);
}
std::vector<mesh::StructuredGrid<3>> moved_blocks(const mesh::MultiBlockGrid<3>& g, const mesh::RigidMotion<3>& m) {
  return moved_blocks_of<3>(g, m);
}

void time_to_go(LcoProgress& p, const RunEnd& end, Index step, Real t, double seconds_per_step, double wall_used) {
  // the nearest known end: t_end, the last cycle of a converged LCO (snapshots) or the wall limit
  Index remaining = end.total_steps - step;
  p.eta_to = "t_end";
  if (end.snapshot_mode) {
    const auto left = static_cast<Index>(std::ceil((end.snapshot_end - t) / end.dt - 0.5));
    remaining = std::min(remaining, std::max<Index>(0, left));
    p.eta_to = "the snapshot cycle's end";
  }
  p.eta_seconds = seconds_per_step * static_cast<double>(remaining);
  if (end.wall_hours > 0) {
    const double wall_left = end.wall_hours * 3600.0 - wall_used;
    if (wall_left < p.eta_seconds) {
      p.eta_seconds = std::max(0.0, wall_left);
      p.eta_to = "stop.wall_hours";
    }
  }
}

void finish_record(Lco2dResult& r, const std::vector<LcoHistoryRow>& rows, const Lco2dConfig& cfg,
                   const std::string& history_path, const LcoHooks& hooks) {
  const std::filesystem::path dir(cfg.directory);
  // the analysis of the whole record, a restart's restored steps included (as r.steps): the
  // inner-iteration total, maximum and capped count are of the same steps, so a continued run
  // reports what one uninterrupted run would
  r.inner_total = 0;
  r.inner_max = 0;
  r.inner_capped = 0;
  for (const auto& x : rows) {
    r.inner_total += x.inner;
    r.inner_max = std::max(r.inner_max, x.inner);
    if (!x.converged) ++r.inner_capped;
  }
  if (!rows.empty()) {
    const auto an = analyse(rows, cfg);
    r.status = analysis::to_string(an.status);
    r.lco_converged = an.converged;
    r.last_relative_change = an.last_relative_change;
    for (const auto& y : an.cycles) r.cycles.push_back(cycle_of(y, r.u_inf));
    if (!an.cycles.empty()) r.converged = cycle_of(an.lco, r.u_inf);
    std::string t = "cycle,t_start,period,frequency_hz,h_mm,alpha_deg,phase_deg,mean_alpha_deg,mean_h_mm,mean_cl,mean_cm\n";
    for (std::size_t k = 0; k < r.cycles.size(); ++k) {
      const auto& y = r.cycles[k];
      t += fmt::format("{},{:.4f},{:.5f},{:.4f},{:.6f},{:.6f},{:.3f},{:.6f},{:.6f},{:.6f},{:.6f}\n", k, y.t_start, y.period,
                       y.frequency_hz, y.h_mm, y.alpha_deg, y.phase_deg, y.mean_alpha_deg, y.mean_h_mm, y.mean_cl,
                       y.mean_cm);
    }
    write_text_file((dir / "cycles.csv").string(), t);
    r.files.push_back((dir / "cycles.csv").string());
  }
  if (cfg.plots && !rows.empty()) {
    const std::string script = std::string(HILDE_SOURCE_DIR) + "/docs/plots/plot_lco.py";
    auto say = [&](const std::string& m) {
      if (hooks.message) hooks.message(m);
    };
    if (std::filesystem::exists(script)) {
      // Debian's python3 (with python3-matplotlib); another python3 on PATH may lack matplotlib
      const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
      const std::string cmd = fmt::format("{} '{}' '{}' --out '{}' --title '{}' --reference {} > '{}' 2>&1", python,
                                          script, history_path, (dir / "lco").string(), cfg.label,
                                          cfg.lco_reference_plunge ? "plunge" : "pitch", (dir / "plot.log").string());
      if (std::system(cmd.c_str()) == 0)
        r.files.push_back((dir / "lco_history.png").string());
      else
        say("warning: the plots were not made (python3 with matplotlib missing?): see " + (dir / "plot.log").string());
    } else {
      say("warning: no plots: " + script + " not found");
    }
  }
}

}  // namespace hilde::examples::lco2d_detail

namespace hilde::examples {

LcoHooks console_lco_hooks() {
  LcoHooks hooks;
  hooks.stop = install_stop_on_sigint();
  hooks.message = [](const std::string& s) {
    fmt::print("{}\n", s);
    std::fflush(stdout);
  };
  hooks.progress = [](const LcoProgress& p) {
    fmt::print("step {:7d}  t {:9.3f}  h {:+.4f} mm  alpha {:+.4f} deg  cl {:+.5f}  cm {:+.5f}  inner {:3d}  "
               "{:.2f} s/step  {:.0f} min to {}  | {}\n",
               p.step, p.t, p.h_mm, p.alpha_deg, p.cl, p.cm, p.inner, p.seconds_per_step, p.eta_seconds / 60, p.eta_to,
               p.lco);
    std::fflush(stdout);
  };
  return hooks;
}

void print_lco_result(const Lco2dResult& r) {
  fmt::print("stop: {} ({})\n", r.stop, r.stop_detail);
  fmt::print("{} steps to t = {:.2f}: {:.1f} s ({:.3f} s/step), inner iterations mean {:.2f}, max {}, cap hit {} "
             "times; checkpoint {:.1f} MB in {:.3f} s\n",
             r.steps, r.t, r.wall_seconds, r.seconds_per_step,
             r.steps ? double(r.inner_total) / double(r.steps) : 0.0, r.inner_max, r.inner_capped,
             double(r.checkpoint_bytes) / 1e6, r.checkpoint_seconds);
  fmt::print("wind-off coupled frequencies: {:.4f}, {:.4f} (U/c), U_inf = {:.1f} m/s\n", r.wind_off_frequency_1,
             r.wind_off_frequency_2, r.u_inf);
  fmt::print("oscillation: {} ({} complete cycles, last relative amplitude change {:+.2e})\n", r.status,
             r.cycles.size(), r.last_relative_change);
  if (!r.cycles.empty())
    fmt::print("{} cycles: h = {:.4f} mm, alpha = {:.4f} deg, f = {:.2f} Hz, phase alpha-h = {:.1f} deg, mean "
               "alpha = {:.4f} deg, mean h = {:.4f} mm, mean cl = {:.4f}, mean cm = {:.4f}\n",
               r.lco_converged ? "converged LCO over the last" : "NOT converged; means over the last", r.converged.h_mm,
               r.converged.alpha_deg, r.converged.frequency_hz, r.converged.phase_deg, r.converged.mean_alpha_deg,
               r.converged.mean_h_mm, r.converged.mean_cl, r.converged.mean_cm);
  for (const auto& f : r.files) fmt::print("wrote {}\n", f);
}

}  // namespace hilde::examples
