// The coupled time loop of lco2d and lco3d, checkpoints and snapshots, generic over the solver
// (2D or 3D). Included by lco2d_run.cpp (the 2D solvers, which steady_airfoil instantiates:
// solver_rans_weno5_*.cpp, declared extern in run_airfoil_impl.hpp) and lco3d_run.cpp (the 3D
// solver of examples/lco3d/lib/solver3d.hpp); each instantiates only the coupling around its
// solvers. The checkpoint's pieces are the library's (io/checkpoint.hpp), the retry of a
// non-physical step too (solver/step_retry.hpp); the non-generic output is in lco2d_output.cpp.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <stdexcept>

#include "common/cli.hpp"
#include "hilde/coupling/fluid_structure.hpp"
#include "hilde/io/checkpoint.hpp"
#include "hilde/io/vtk.hpp"
#include "hilde/solver/step_retry.hpp"
#include "hilde/structure/forced_then_free.hpp"
#include "hilde/structure/pitch_plunge_2dof.hpp"
#include "hilde/structure/prescribed_motion.hpp"
#include "lco2d/lco2d.hpp"
#include "lco2d/lib/lco2d_output.hpp"
#include "lco2d/lib/lco_run_3d.hpp"
#include "steady_airfoil/lib/run_airfoil_impl.hpp"

namespace hilde::examples::lco2d_detail {

/// The steady start: pseudo iterations of the steady equations at the pose `still` with the grid
/// at rest, to startup.steady_drop_orders or startup.steady_max_iterations; figures into r.
template <class Solver, class Say, class After>
void steady_start(Solver& s, const mesh::RigidMotion<Solver::dim>& still, const Lco2dConfig& cfg, const LcoHooks& hooks,
                  const detail::AirfoilProblem& pb, Lco2dResult& r, Say&& say, Real alpha, Real h,
                  After&& after_iteration) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  s.set_motion(still);
  time::ImplicitOptions so;
  so.cfl = cfg.steady_cfl;
  so.cfl_start = std::min<Real>(1, cfg.steady_cfl);
  so.cfl_ramp = cfg.steady_cfl_ramp;
  so.cache_lines = cfg.cache_lines;
  so.lhs_every = cfg.steady_lhs_every;
  Real first = 0, res = 0;
  Index it = 0;
  bool converged = false;
  say(fmt::format("steady start at alpha = {:.4f} deg, h = {:.5f} c: at most {} pseudo iterations, {} orders",
                  alpha / deg, h, cfg.steady_max_iterations, cfg.steady_drop_orders));
  while (it < cfg.steady_max_iterations) {
    if (hooks.stop != nullptr && *hooks.stop != 0)
      throw std::runtime_error(fmt::format("interrupted (SIGINT) in the steady start after {} iterations; no "
                                           "checkpoint written (a new run starts it again)",
                                           it));
    try {
      res = s.implicit_pseudo_step(so).l2;
    } catch (const solver::NonPhysicalState& e) {
      throw std::runtime_error(fmt::format("the steady start failed in iteration {} (try a lower "
                                           "startup.steady_cfl): {}",
                                           it + 1, e.what()));
    }
    ++it;
    after_iteration();
    if (it == 1) first = res;
    if (!std::isfinite(res))
      throw std::runtime_error(fmt::format("the steady start failed: residual not finite in iteration {}", it));
    if (res <= first * std::pow(10.0, -cfg.steady_drop_orders)) {
      converged = true;
      break;
    }
    if (cfg.every > 0 && it % (10 * cfg.every) == 0) {
      const auto f = s.forces(pb.chord, s.motion().pivot_position()[0], s.motion().pivot_position()[1]);
      say(fmt::format("steady start: iteration {:6d}  residual {:.3e} ({:.2f} orders)  cl {:+.5f}  cm {:+.5f}", it,
                      res, std::log10(first / res), f.cl, f.cm));
    }
  }
  r.steady_iterations = it;
  r.steady_drop = std::log10(first / res);
  const auto f = s.forces(pb.chord, s.motion().pivot_position()[0], s.motion().pivot_position()[1]);
  r.steady_cl = f.cl;
  r.steady_cm = f.cm;
  r.steady_seconds = std::chrono::duration<double>(clock::now() - t0).count();
  say(fmt::format("{} after {} iterations ({:.2f} orders, {:.1f} s): cl = {:.5f}, cm = {:.5f}",
                  converged ? "steady start converged"
                            : "warning: steady start NOT converged (startup.steady_max_iterations reached)",
                  r.steady_iterations, r.steady_drop, r.steady_seconds, r.steady_cl, r.steady_cm));
}

/// The coupled run of lco2d (D = 2: grid = pb.grid) and lco3d (D = 3: grid the section pb.grid
/// extruded; `fingerprint_extra` names the extrusion in the checkpoint's fingerprint; `section`
/// an optional start from an lco2d checkpoint).
template <class Solver>
Lco2dResult run_with(const Lco2dConfig& cfg, const LcoHooks& hooks, const std::string& restart,
                     const detail::AirfoilProblem& pb, const mesh::MultiBlockGrid<Solver::dim>& grid,
                     const std::string& fingerprint_extra, typename Solver::gas_type gas, auto recon, auto flux,
                     auto physics, const SectionStart& section = {}) {
  constexpr int D = Solver::dim;
  using clock = std::chrono::steady_clock;
  using structure::PitchPlunge2Dof;
  using structure::PrescribedMotion;
  auto say = [&](const std::string& m) {
    if (hooks.message) hooks.message(m);
  };
  typename Solver::Primitive fs;
  fs.rho = pb.free_stream.rho;
  fs.u.setZero();
  fs.u.template head<2>() = pb.free_stream.u;  // 3D: no spanwise velocity
  fs.p = pb.free_stream.p;
  if constexpr (decltype(physics)::turbulent) fs.phi = physics.model.far_field_values();
  Solver s(grid, fs, gas, recon, flux, solver::MultiBlockOptions{1.0, true}, {}, {}, physics);

  Lco2dResult r;
  r.cells = s.total_cells();
  r.u_inf = u_inf_of(cfg);
  const std::filesystem::path dir(cfg.directory);
  std::filesystem::create_directories(dir);

  // structure and coupling
  const structure::PitchPlungeParameters par = pitch_plunge_parameters(cfg);
  coupling::CouplingOptions co;
  co.mode = cfg.full_coupling ? coupling::Coupling::full : coupling::Coupling::loose;
  co.structure_tolerance = cfg.structure_tolerance;
  co.loads_tolerance = cfg.loads_tolerance;
  co.elastic_axis_x = pb.x_ref;
  co.elastic_axis_y = pb.y_ref;
  co.chord = pb.chord;
  co.incidence = cfg.aoa_deg * deg;
  const structure::Pose initial{.h = cfg.initial_h, .alpha = cfg.initial_pitch_deg * deg, .h_dot = 0, .alpha_dot = 0};
  // one structural model for every kind (structure/forced_then_free.hpp): the forced start-up, then
  // the free 2-DOF structure; a prescribed case never releases it, a rigid one holds a pose (a
  // prescribed motion of zero amplitude)
  structure::PrescribedMotionParameters held;
  held.alpha_mean = initial.alpha;
  held.h_mean = initial.h;
  using Structure = structure::ForcedThenFree<PrescribedMotion, PitchPlunge2Dof>;
  const Index forced_steps = cfg.structure == StructureKind::pitch_plunge ? cfg.startup_steps : Structure::never;
  Structure st(PrescribedMotion(cfg.structure == StructureKind::rigid ? held : prescribed_motion_parameters(cfg)),
               PitchPlunge2Dof(par, cfg.alpha0_deg * deg, initial), forced_steps);
  {
    const auto w = st.free().wind_off_frequencies();
    r.wind_off_frequency_1 = w[0];
    r.wind_off_frequency_2 = w[1];
  }
  coupling::FluidStructure<Solver, Structure> coupled(s, st, co);
  // the checkpoint's phase (as written since the first version): 0 forced, 1 free, 2 rigid
  auto phase_of = [&](bool released) { return released ? 1 : cfg.structure == StructureKind::rigid ? 2 : 0; };
  // the structure at a state between steps, the grid placed at its pose, the loads taken there
  auto resume = [&](const Structure::Checkpoint& ck) {
    st.restore(ck);
    coupled.attach(false);
  };
  // the far field's quasi-steady point vortex (flow.vortex_correction): the lift of the state as it
  // stands, at the quarter chord where the motion has taken it; a function of the state and the
  // motion only, so a restart sets it again exactly
  auto update_vortex = [&] {
    if constexpr (D == 2) {  // lco3d refuses flow.vortex_correction
      if (!cfg.vortex_correction) return;
      const auto f = s.forces(pb.chord, s.motion().pivot_position()[0], s.motion().pivot_position()[1]);
      const auto c = s.motion().position(pb.quarter_chord);
      s.set_far_field_vortex({{c[0], c[1]}, 0.5 * pb.free_stream.u.norm() * pb.chord * f.cl});
    }
  };
  std::vector<LcoHistoryRow> rows;
  const std::string fp = fingerprint(cfg, r.cells) + fingerprint_extra;
  if (!restart.empty()) {
    io::BinaryReader in(restart);
    io::expect_magic(in, ck_magic<D>, "magic", D == 2 ? "not an lco2d checkpoint (wrong magic)" : "not an lco3d checkpoint (wrong magic)");
    std::string f = in.get_string("fingerprint");
    // checkpoints of the first version recorded the coupling, which may now change on restart
    if (const auto at = f.find(" coupling="); at != std::string::npos) f.erase(at, f.find(' ', at + 1) - at);
    if (f != fp) in.fail("written for another case:\n  checkpoint: " + f + "\n  this case:  " + fp);
    const int phase = in.get<int>("phase");
    auto levels = s.time_levels();
    io::get_time_levels(in, levels);
    s.restore(std::move(levels));
    const auto ck = io::get_structure(in);
    rows = io::get_records<LcoHistoryRow>(in, "history");
    io::expect_magic(in, ck_magic<D>, "end marker", "no end marker: the file is damaged");
    resume({phase == 1, s.physical_steps(), s.physical_time(), ck});
    update_vortex();
    say(fmt::format("restarted from {} at step {}, t = {:.4f}", restart, s.physical_steps(), s.physical_time()));
  } else if (!section.checkpoint.empty()) {
    if constexpr (D == 3) {
      const auto sc = start_from_section<LcoHistoryRow>(s, section, pb, fingerprint(cfg, section_cells(pb)));
      rows = sc.history;
      resume({sc.phase == 1, s.physical_steps(), s.physical_time(), sc.structure});
      say(fmt::format("started from the lco2d checkpoint {} at step {}, t = {:.4f}, extruded over the span with w = "
                      "{:g} U sin(2 pi z / {:g})",
                      section.checkpoint, s.physical_steps(), s.physical_time(), section.amplitude, section.span));
    }
  } else {
    coupled.start(0);
  }

  auto write_checkpoint = [&]() {
    const auto t0 = clock::now();
    const std::string path = (dir / "checkpoint.bin").string();
    io::BinaryWriter w(path);
    io::put_magic(w, ck_magic<D>);
    w.put_string(fp);
    w.put(phase_of(st.released()));
    io::put_time_levels(w, s.time_levels());
    io::put_structure(w, st.free().checkpoint());
    io::put_records(w, rows);
    io::put_magic(w, ck_magic<D>);
    w.commit();
    r.checkpoint_seconds = std::max(r.checkpoint_seconds, std::chrono::duration<double>(clock::now() - t0).count());
    r.checkpoint_bytes = static_cast<long long>(std::filesystem::file_size(path));
  };

  // the steady start at the initial pose with the grid at rest (the pose's rates taken out), then
  // the physical time starts from the converged field; a checkpoint at step 0 keeps it (a restart
  // does not repeat it)
  if (restart.empty() && section.checkpoint.empty() && cfg.steady_start) {
    structure::Pose still = st.pose();
    still.h_dot = 0;
    still.alpha_dot = 0;
    steady_start(s, coupled.motion_of(still), cfg, hooks, pb, r, say, still.alpha, still.h, update_vortex);
    coupled.start(0);  // the physical time from here (the structure and the motion's rates from their start)
    update_vortex();  // at the motion the steps start from, as a restart from this checkpoint sets it
    write_checkpoint();
  }

  // history: rewritten from the rows so far, then one line per step (flushed: a crash keeps it)
  const std::string history_path = (dir / "history.csv").string();
  std::ofstream history(history_path, std::ios::trunc);
  if (!history) throw std::runtime_error("cannot open '" + history_path + "' for writing");
  history << lco_history_header << '\n';
  for (const auto& x : rows) history << history_line(x);
  history.flush();

  const time::DualTimeOptions dto = dual_time_options(cfg);
  time::ImplicitOptions io = implicit_options(cfg);
  io.block_line_axis = detail::line_axes_for(pb, grid.size());

  const auto t_run = clock::now();
  auto last_report = t_run;
  Index last_report_step = s.physical_steps();
  const Index steps_at_start = s.physical_steps();
  analysis::OscillationAnalysis an;
  std::string lco_text = "no complete cycle yet";
  // snapshot cycle: once the LCO has converged, one more period with 10 field snapshots
  RunEnd end{.total_steps = static_cast<Index>(std::llround(cfg.t_end / cfg.dt)), .dt = cfg.dt,
             .snapshot_mode = false, .snapshot_end = 0, .wall_hours = cfg.wall_hours};
  Real snap_t0 = 0, snap_period = 0;
  int snaps_done = 0;
  std::string pvd;
  r.stop = "t_end";
  r.stop_detail = fmt::format("reached stop.t_end = {}", cfg.t_end);
  try {
    while (s.physical_steps() < end.total_steps) {
      if (hooks.stop != nullptr && *hooks.stop != 0) {
        r.stop = "interrupted";
        r.stop_detail = fmt::format("interrupted (SIGINT) after step {}", s.physical_steps());
        break;
      }
      if (cfg.wall_hours > 0 &&
          std::chrono::duration<double>(clock::now() - t_run).count() > cfg.wall_hours * 3600.0) {
        r.stop = "wall_time";
        r.stop_detail = fmt::format("stop.wall_hours = {} reached after step {}", cfg.wall_hours, s.physical_steps());
        break;
      }
      // a non-physical inner iterate (typically in the impulsive start) does not end the run at
      // once: the step is taken again from its start at a lower pseudo CFL (solver/step_retry.hpp),
      // a warning each time; the history of the run is the same as without it
      const auto saved = st.checkpoint();
      const coupling::StepReport rep = solver::step_with_retry(
          io, [&](const time::ImplicitOptions& step_io) { return coupled.step(dto, step_io); },
          [&] {
            s.abandon_physical_step();
            resume(saved);
          },
          [&](const solver::NonPhysicalState& e, const time::ImplicitOptions& step_io, int) {
            ++r.retried_steps;
            say(fmt::format("warning: step {}: {}; taking the step again with pseudo CFL {}", s.physical_steps() + 1,
                            e.what(), step_io.cfl));
          });
      if (st.released() && !saved.released)
        say(fmt::format("step {}: forced start-up over, structure released at alpha = {:.4f} deg",
                        s.physical_steps() - 1, st.release_pose().alpha / deg));
      const structure::Pose pose = st.pose();
      const auto& f = coupled.forces();
      LcoHistoryRow row;
      row.step = s.physical_steps();
      row.t = s.physical_time();
      row.h = pose.h;
      row.alpha_deg = pose.alpha / deg;
      row.cl = f.cl;
      row.cd = f.cd;
      row.cm = f.cm;
      row.inner = rep.flow.inner;
      row.l2_first = rep.flow.first_l2;
      row.l2_last = rep.flow.last_l2;
      row.max_last = rep.flow.last_max;
      row.structure_residual = rep.structure_residual;
      row.converged = rep.flow.converged;
      rows.push_back(row);
      update_vortex();
      history << history_line(row);
      history.flush();
      if (!row.converged) {
        ++r.inner_capped;
        if (r.inner_capped <= 20 || r.inner_capped % 100 == 0)
          say(fmt::format("warning: step {}: inner iterations hit time.max_inner = {} (L2 residual at {:.2e} of its "
                          "first value, max-norm {:.2e}; structure {:.2e}){}",
                          row.step, cfg.max_inner, row.l2_last / row.l2_first, row.max_last, row.structure_residual,
                          r.inner_capped == 20 ? "; further warnings every 100" : ""));
      }
      if (cfg.checkpoint_every > 0 && row.step % cfg.checkpoint_every == 0) write_checkpoint();
      if (end.snapshot_mode) {
        const Real target = snap_t0 + snap_period * snaps_done / 10.0;
        if (row.t + 0.5 * cfg.dt >= target && snaps_done < 10) {
          const auto sub = dir / "snapshots";
          std::filesystem::create_directories(sub);
          const std::string name = fmt::format("phase_{:02d}.vtm", snaps_done);
          auto fields = field_arrays(s.state(), gas.gamma(), s.free_stream().rho, s.free_stream().u.squaredNorm(),
                                     s.free_stream().p);
          if constexpr (requires { s.des_switch(); }) add_des_switch(fields, s.state(), s.des_switch());
          (void)io::write_multiblock<D>((sub / name).string(), moved_blocks(grid, s.motion()), fields,
                                        io::VtkOptions{io::VtkEncoding::appended_raw, {}});
          pvd += fmt::format("    <DataSet timestep=\"{:.6f}\" part=\"0\" file=\"snapshots/{}\"/>\n", row.t, name);
          ++snaps_done;
        }
        if (snaps_done >= 10 && row.t + 0.5 * cfg.dt >= snap_t0 + snap_period) {
          r.stop = "converged";
          break;
        }
      } else if (st.released() || cfg.structure == StructureKind::prescribed) {
        if (row.step % 50 == 0) {
          an = analyse(rows, cfg);
          lco_text = describe(an, r.u_inf);
          if (an.converged) {
            r.stop = "converged";
            r.stop_detail = fmt::format("LCO converged: amplitude changes below {} over {} cycles at t = {:.2f}",
                                        cfg.lco_tolerance, cfg.lco_cycles, row.t);
            say(r.stop_detail);
            if (!cfg.snapshots) break;
            end.snapshot_mode = true;
            snap_t0 = row.t;
            snap_period = an.lco.period;
            end.snapshot_end = snap_t0 + snap_period;
            say(fmt::format("one more cycle (period {:.3f}) for 10 field snapshots", snap_period));
          }
        }
      }
      if (hooks.progress && cfg.every > 0 && row.step % cfg.every == 0) {
        const auto now = clock::now();
        LcoProgress p;
        p.step = row.step;
        p.t = row.t;
        p.h_mm = row.h * chord_mm;
        p.alpha_deg = row.alpha_deg;
        p.cl = row.cl;
        p.cm = row.cm;
        p.inner = row.inner;
        p.seconds_per_step = std::chrono::duration<double>(now - last_report).count() /
                             static_cast<double>(std::max<Index>(1, row.step - last_report_step));
        time_to_go(p, end, row.step, row.t, p.seconds_per_step, std::chrono::duration<double>(now - t_run).count());
        p.lco = lco_text;
        hooks.progress(p);
        last_report = now;
        last_report_step = row.step;
      }
    }
  } catch (const solver::NonPhysicalState& e) {
    r.stop = "non_physical";
    r.stop_detail = std::string("non-physical state (the last checkpoint is kept, not overwritten): ") + e.what();
  }
  r.wall_seconds = std::chrono::duration<double>(clock::now() - t_run).count();
  const Index run_steps = s.physical_steps() - steps_at_start;
  r.seconds_per_step = run_steps > 0 ? r.wall_seconds / static_cast<double>(run_steps) : 0.0;
  r.steps = s.physical_steps();
  r.t = s.physical_time();
  if (r.stop != "non_physical") {
    write_checkpoint();
    r.files.push_back((dir / "checkpoint.bin").string());
  }
  r.files.push_back(history_path);
  if (!pvd.empty()) {
    write_text_file((dir / "snapshots.pvd").string(),
                    "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n" + pvd +
                        "  </Collection>\n</VTKFile>\n");
    r.files.push_back((dir / "snapshots.pvd").string());
  }
  finish_record(r, rows, cfg, history_path, hooks);
  return r;
}

}  // namespace hilde::examples::lco2d_detail
