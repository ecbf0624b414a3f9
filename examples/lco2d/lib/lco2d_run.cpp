// lco2d: the coupled time loop, checkpoints, snapshots and the LCO analysis. The RANS solvers are
// those steady_airfoil instantiates (solver_rans_weno5_*.cpp, declared extern in
// run_airfoil_impl.hpp): this TU instantiates only the coupling around them.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <limits>
#include <optional>
#include <stdexcept>

#include "common/cli.hpp"
#include "hilde/analysis/oscillation.hpp"
#include "hilde/coupling/fluid_structure.hpp"
#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/flux/roe.hpp"
#include "hilde/io/vtk.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/structure/pitch_plunge_2dof.hpp"
#include "hilde/structure/prescribed_motion.hpp"
#include "hilde/structure/rigid.hpp"
#include "lco2d/lco2d.hpp"
#include "steady_airfoil/lib/run_airfoil_impl.hpp"

#ifndef HILDE_SOURCE_DIR
#define HILDE_SOURCE_DIR "."
#endif

namespace hilde::examples {
namespace {

constexpr Real pi = 3.14159265358979323846;
constexpr Real deg = pi / 180;
constexpr Real chord_mm = 300;  ///< test case 77: c = 0.3 m (dimensional output only)
constexpr Real chord_m = 0.3;

// --- checkpoint file ------------------------------------------------------------------------------
// Binary, native byte order: magic, version, the case fingerprint, the phase, the flow's time
// levels (every block's raw field, ghosts included), the structure's checkpoint, the coupler's
// loads and the history so far; then the magic again. Written to <file>.tmp and renamed, so a
// crash or Ctrl-C during the write leaves the previous checkpoint intact.
constexpr char ck_magic[16] = "hilde-lco2d-ck1";

class Writer {
 public:
  explicit Writer(const std::string& path) : m_out(path, std::ios::binary | std::ios::trunc) {
    if (!m_out) throw std::runtime_error("cannot open '" + path + "' for writing");
  }
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    m_out.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void put_reals(const Real* p, std::size_t n) {
    put<std::uint64_t>(n);
    m_out.write(reinterpret_cast<const char*>(p), static_cast<std::streamsize>(n * sizeof(Real)));
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    m_out.write(s.data(), static_cast<std::streamsize>(s.size()));
  }
  void close(const std::string& path) {
    m_out.flush();
    if (!m_out) throw std::runtime_error("writing '" + path + "' failed (disk full?)");
    m_out.close();
  }

 private:
  std::ofstream m_out;
};

class Reader {
 public:
  explicit Reader(const std::string& path) : m_path(path), m_in(path, std::ios::binary) {
    if (!m_in) throw std::invalid_argument("cannot open the checkpoint '" + path + "'");
  }
  template <class T>
  T get(const char* what) {
    T v{};
    m_in.read(reinterpret_cast<char*>(&v), sizeof(T));
    if (!m_in) fail(std::string("truncated at ") + what);
    return v;
  }
  void get_reals(Real* p, std::size_t n, const char* what) {
    const auto m = get<std::uint64_t>(what);
    if (m != n) fail(fmt::format("{}: {} values, this case needs {}", what, m, n));
    m_in.read(reinterpret_cast<char*>(p), static_cast<std::streamsize>(n * sizeof(Real)));
    if (!m_in) fail(std::string("truncated in ") + what);
  }
  std::string get_string(const char* what) {
    const auto n = get<std::uint64_t>(what);
    if (n > (1u << 20)) fail(std::string("implausible length of ") + what);
    std::string s(n, '\0');
    m_in.read(s.data(), static_cast<std::streamsize>(n));
    if (!m_in) fail(std::string("truncated in ") + what);
    return s;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw std::invalid_argument("checkpoint '" + m_path + "': " + why);
  }

 private:
  std::string m_path;
  std::ifstream m_in;
};

/// What must agree between a checkpoint and the case that continues it.
std::string fingerprint(const Lco2dConfig& c, Index cells) {
  return fmt::format("cells={} mach={:.17g} re={:.17g} tinf={:.17g} scheme={} structure={} dt={:.17g} "
                     "alpha0={:.17g} ea={:.17g} omega=({:.17g},{:.17g}) mu={:.17g} startup={}",
                     cells, c.airfoil.mach, c.airfoil.flow_reynolds, c.airfoil.t_inf, int(c.airfoil.scheme),
                     structure_kind_key(c.structure), c.dt, c.alpha0_deg, c.elastic_axis,
                     c.omega_alpha, c.omega_h, c.mu, c.startup_steps) +
         (c.steady_start ? fmt::format(" start=steady({},{:.17g},{:.17g},{})", c.steady_max_iterations,
                                       c.steady_drop_orders, c.steady_cfl, c.steady_cfl_ramp)
                         : std::string());
}

void put_state(Writer& w, const std::vector<solver::BlockField<2>>& st) {
  w.put<std::uint64_t>(st.size());
  for (const auto& f : st) w.put_reals(f.raw(), f.size());
}
void get_state(Reader& r, std::vector<solver::BlockField<2>>& st, const std::vector<solver::BlockField<2>>& shape,
               const char* what) {
  const auto n = r.get<std::uint64_t>(what);
  if (n == 0) {
    st.clear();
    return;
  }
  if (n != shape.size()) r.fail(fmt::format("{}: {} blocks, this case has {}", what, n, shape.size()));
  st = shape;
  for (auto& f : st) r.get_reals(f.raw(), f.size(), what);
}

void put_rows(Writer& w, const std::vector<LcoHistoryRow>& rows) {
  w.put<std::uint64_t>(rows.size());
  for (const auto& x : rows) w.put(x);
}
std::vector<LcoHistoryRow> get_rows(Reader& r) {
  const auto n = r.get<std::uint64_t>("history length");
  std::vector<LcoHistoryRow> rows(n);
  for (auto& x : rows) x = r.get<LcoHistoryRow>("history");
  return rows;
}

std::string history_line(const LcoHistoryRow& x) {
  return fmt::format("{},{:.6f},{:.10e},{:.8e},{:.10e},{:.10g},{:.10g},{:.10g},{},{:.6e},{:.6e},{:.6e},{:.6e},{}\n", x.step,
                     x.t, x.h, x.h * chord_mm, x.alpha_deg, x.cl, x.cd, x.cm, x.inner, x.l2_first, x.l2_last,
                     x.max_last, x.structure_residual, x.converged ? 1 : 0);
}

Real u_inf_of(const Lco2dConfig& c) {
  constexpr Real r_air = 287.05;  // J/(kg K)
  return c.airfoil.mach * std::sqrt(c.airfoil.gamma * r_air * c.airfoil.t_inf);
}

/// The oscillation analysis of the history (cycles delimited by pitch or plunge: stop.lco_reference).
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

std::string describe(const analysis::OscillationAnalysis& a, Real u_inf) {
  if (a.cycles.empty()) return "no complete cycle yet";
  const auto& y = a.cycles.back();
  return fmt::format("{} cycles, last: h {:.4f} mm, alpha {:.4f} deg, {:.2f} Hz, change {:+.2e}; {}", a.cycles.size(),
                     y.h.amplitude * chord_mm, y.alpha.amplitude, y.frequency * u_inf / chord_m,
                     a.last_relative_change, analysis::to_string(a.status));
}

/// The grid blocks at the current position of the motion (for the field snapshots).
std::vector<mesh::StructuredGrid<2>> moved_blocks(const mesh::MultiBlockGrid<2>& g, const mesh::RigidMotion<2>& m) {
  std::vector<mesh::StructuredGrid<2>> out = g.blocks;
  for (auto& b : out)
    for (Index i = 0; i < b.nodes(0); ++i)
      for (Index j = 0; j < b.nodes(1); ++j) b.set_node({i, j}, m.position(b.node({i, j})));
  return out;
}

template <class Solver>
std::vector<std::vector<io::VtkArray>> field_arrays(const Solver& s, Real gamma) {
  std::vector<std::vector<io::VtkArray>> fields;
  const auto& fs = s.free_stream();
  const Real q_inf = 0.5 * fs.rho * fs.u.squaredNorm();
  for (int l = 0; l < s.local_blocks(); ++l) {
    const auto& q = s.state()[std::size_t(l)];
    auto arrays = io::flow_cell_arrays<2>(q, gamma);
    io::VtkArray cp{"cp", 1, arrays[2].values};
    for (Real& v : cp.values) v = (v - fs.p) / q_inf;
    arrays.push_back(std::move(cp));
    io::VtkArray nt{"nu_tilde", 1, {}};
    solver::for_each_cell<2>(q.cells(), [&](const std::array<Index, 2>& i) { nt.values.push_back(q.cell(i)[4] / q.cell(i)[0]); });
    arrays.push_back(std::move(nt));
    fields.push_back(std::move(arrays));
  }
  return fields;
}

template <class Solver>
Lco2dResult run_with(const Lco2dConfig& cfg, const LcoHooks& hooks, const std::string& restart,
                     const detail::AirfoilProblem& pb, typename Solver::gas_type gas, auto recon, auto flux) {
  using clock = std::chrono::steady_clock;
  using structure::PitchPlunge2Dof;
  using structure::PrescribedMotion;
  using structure::Rigid;
  auto say = [&](const std::string& m) {
    if (hooks.message) hooks.message(m);
  };
  const auto physics = detail::airfoil_rans(cfg.airfoil);
  typename Solver::Primitive fs;
  fs.rho = pb.free_stream.rho;
  fs.u = pb.free_stream.u;
  fs.p = pb.free_stream.p;
  fs.phi = physics.model.far_field_values();
  Solver s(pb.grid, fs, gas, recon, flux, solver::MultiBlockOptions{1.0, true}, {}, {}, physics);

  Lco2dResult r;
  r.cells = s.total_cells();
  r.u_inf = u_inf_of(cfg);
  const std::filesystem::path dir(cfg.directory);
  std::filesystem::create_directories(dir);

  // structure and coupling
  structure::PitchPlungeParameters par{.x_alpha = cfg.x_alpha, .r_alpha = cfg.r_alpha, .delta_alpha = cfg.delta_alpha,
                                       .delta_h = cfg.delta_h, .mu = cfg.mu, .omega_alpha = cfg.omega_alpha,
                                       .omega_h = cfg.omega_h};
  coupling::CouplingOptions co;
  co.mode = cfg.full_coupling ? coupling::Coupling::full : coupling::Coupling::loose;
  co.structure_tolerance = cfg.structure_tolerance;
  co.elastic_axis_x = pb.x_ref;
  co.elastic_axis_y = pb.y_ref;
  co.chord = pb.chord;
  const structure::Pose initial{.h = cfg.initial_h, .alpha = cfg.initial_aoa_deg * deg, .h_dot = 0, .alpha_dot = 0};
  PitchPlunge2Dof elastic(par, cfg.alpha0_deg * deg, initial);
  {
    const auto w = elastic.wind_off_frequencies();
    r.wind_off_frequency_1 = w[0];
    r.wind_off_frequency_2 = w[1];
  }
  structure::PrescribedMotionParameters mp;
  if (cfg.structure == StructureKind::prescribed) {
    mp.omega = cfg.motion_omega;
    mp.alpha_mean = cfg.pitch_mean_deg * deg;
    mp.alpha_amp = cfg.pitch_amplitude_deg * deg;
    mp.alpha_phase = cfg.pitch_phase_deg * deg;
    mp.h_mean = cfg.plunge_mean;
    mp.h_amp = cfg.plunge_amplitude;
    mp.h_phase = cfg.plunge_phase_deg * deg;
  } else {  // the forced start-up
    mp.omega = cfg.startup_omega;
    mp.alpha_mean = cfg.alpha0_deg * deg;
    mp.alpha_amp = cfg.startup_amplitude_deg * deg;
  }
  PrescribedMotion forced(mp);
  Rigid rigid(cfg.initial_h, cfg.initial_aoa_deg * deg);
  coupling::FluidStructure<Solver, PitchPlunge2Dof> c_elastic(s, elastic, co);
  coupling::FluidStructure<Solver, PrescribedMotion> c_forced(s, forced, co);
  coupling::FluidStructure<Solver, Rigid> c_rigid(s, rigid, co);
  // phase 0: forced (start-up or prescribed case), 1: elastic, 2: rigid
  int phase = cfg.structure == StructureKind::rigid       ? 2
              : cfg.structure == StructureKind::prescribed ? 0
              : cfg.startup_steps > 0                      ? 0
                                                           : 1;

  // the structure of the current phase at a state between steps (the elastic one from `ck`, the
  // others from the flow's time), the grid placed at its pose, the loads taken there
  auto resume = [&](const PitchPlunge2Dof::Checkpoint& ck) {
    if (phase == 1) {
      elastic.restore(ck);
      c_elastic.attach(false);
    } else if (phase == 0) {
      forced.start(s.physical_time());
      c_forced.attach(false);
    } else {
      c_rigid.attach(false);
    }
  };
  std::vector<LcoHistoryRow> rows;
  const std::string fp = fingerprint(cfg, r.cells);
  if (!restart.empty()) {
    Reader in(restart);
    char magic[16];
    for (char& ch : magic) ch = in.get<char>("magic");
    if (std::memcmp(magic, ck_magic, 16) != 0) in.fail("not an lco2d checkpoint (wrong magic)");
    std::string f = in.get_string("fingerprint");
    // checkpoints of the first version recorded the coupling, which may now change on restart
    if (const auto at = f.find(" coupling="); at != std::string::npos) f.erase(at, f.find(' ', at + 1) - at);
    if (f != fp) in.fail("written for another case:\n  checkpoint: " + f + "\n  this case:  " + fp);
    phase = in.get<int>("phase");
    auto levels = s.time_levels();
    const auto shape = levels.u;
    get_state(in, levels.u, shape, "state");
    get_state(in, levels.qn, shape, "level n");
    get_state(in, levels.qnm1, shape, "level n-1");
    levels.time = in.get<Real>("time");
    levels.steps = in.get<Index>("steps");
    levels.iterations = in.get<Index>("iterations");
    s.restore(std::move(levels));
    PitchPlunge2Dof::Checkpoint ck;
    for (int k = 0; k < 4; ++k) ck.state[k] = in.get<Real>("structure");
    for (int k = 0; k < 4; ++k) ck.state_n[k] = in.get<Real>("structure");
    for (int k = 0; k < 4; ++k) ck.state_nm1[k] = in.get<Real>("structure");
    ck.bdf2_available = in.get<bool>("structure");
    ck.steps = in.get<Index>("structure");
    ck.time = in.get<Real>("structure");
    ck.dt = in.get<Real>("structure");
    rows = get_rows(in);
    for (char& ch : magic) ch = in.get<char>("end marker");
    if (std::memcmp(magic, ck_magic, 16) != 0) in.fail("no end marker: the file is damaged");
    resume(ck);
    say(fmt::format("restarted from {} at step {}, t = {:.4f}", restart, s.physical_steps(), s.physical_time()));
  } else {
    if (phase == 1) c_elastic.start(0);
    if (phase == 0) c_forced.start(0);
    if (phase == 2) c_rigid.start(0);
  }

  auto write_checkpoint = [&]() {
    const auto t0 = clock::now();
    const std::string path = (dir / "checkpoint.bin").string(), tmp = path + ".tmp";
    {
      Writer w(tmp);
      for (char ch : ck_magic) w.put(ch);
      w.put_string(fp);
      w.put(phase);
      const auto lv = s.time_levels();
      put_state(w, lv.u);
      put_state(w, lv.qn);
      put_state(w, lv.qnm1);
      w.put(lv.time);
      w.put(lv.steps);
      w.put(lv.iterations);
      const auto ck = elastic.checkpoint();
      for (int k = 0; k < 4; ++k) w.put(ck.state[k]);
      for (int k = 0; k < 4; ++k) w.put(ck.state_n[k]);
      for (int k = 0; k < 4; ++k) w.put(ck.state_nm1[k]);
      w.put(ck.bdf2_available);
      w.put(ck.steps);
      w.put(ck.time);
      w.put(ck.dt);
      put_rows(w, rows);
      for (char ch : ck_magic) w.put(ch);
      w.close(tmp);
    }
    std::filesystem::rename(tmp, path);
    r.checkpoint_seconds = std::max(r.checkpoint_seconds, std::chrono::duration<double>(clock::now() - t0).count());
    r.checkpoint_bytes = static_cast<long long>(std::filesystem::file_size(path));
  };

  // the steady start: pseudo iterations of the steady equations at the initial pose with the grid
  // at rest (the pose's rates taken out), then the physical time starts from the converged field;
  // a checkpoint at step 0 keeps it (a restart does not repeat it)
  if (restart.empty() && cfg.steady_start) {
    const auto t0 = clock::now();
    structure::Pose still = phase == 1 ? elastic.pose() : phase == 0 ? forced.pose() : rigid.pose();
    still.h_dot = 0;
    still.alpha_dot = 0;
    s.set_motion(c_rigid.motion_of(still));
    solver::ImplicitOptions so;
    so.cfl = cfg.steady_cfl;
    so.cfl_start = std::min<Real>(1, cfg.steady_cfl);
    so.cfl_ramp = cfg.steady_cfl_ramp;
    so.cache_lines = cfg.cache_lines;
    Real first = 0, res = 0;
    Index it = 0;
    bool converged = false;
    say(fmt::format("steady start at alpha = {:.4f} deg, h = {:.5f} c: at most {} pseudo iterations, {} orders",
                    still.alpha / deg, still.h, cfg.steady_max_iterations, cfg.steady_drop_orders));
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
    {
      const auto f = s.forces(pb.chord, s.motion().pivot_position()[0], s.motion().pivot_position()[1]);
      r.steady_cl = f.cl;
      r.steady_cm = f.cm;
    }
    r.steady_seconds = std::chrono::duration<double>(clock::now() - t0).count();
    say(fmt::format("{} after {} iterations ({:.2f} orders, {:.1f} s): cl = {:.5f}, cm = {:.5f}",
                    converged ? "steady start converged"
                        : "warning: steady start NOT converged (startup.steady_max_iterations reached)",
                    r.steady_iterations, r.steady_drop, r.steady_seconds, r.steady_cl, r.steady_cm));
    // the physical time from here (the structure and the motion's rates from their start)
    if (phase == 1) c_elastic.start(0);
    if (phase == 0) c_forced.start(0);
    if (phase == 2) c_rigid.start(0);
    write_checkpoint();
  }

  // history: rewritten from the rows so far, then one line per step (flushed: a crash keeps it)
  const std::string history_path = (dir / "history.csv").string();
  std::ofstream history(history_path, std::ios::trunc);
  if (!history) throw std::runtime_error("cannot open '" + history_path + "' for writing");
  history << lco_history_header << '\n';
  for (const auto& x : rows) history << history_line(x);
  history.flush();

  solver::DualTimeOptions dto;
  dto.dt = cfg.dt;
  dto.max_inner = cfg.max_inner;
  dto.min_inner = cfg.min_inner;
  dto.criterion = cfg.criterion == "l2"    ? solver::InnerCriterion::l2_drop
                  : cfg.criterion == "max" ? solver::InnerCriterion::max_norm
                                           : solver::InnerCriterion::either;
  dto.l2_drop_orders = cfg.drop_orders;
  dto.max_norm = cfg.max_norm;
  solver::ImplicitOptions io;
  io.cfl = cfg.cfl;
  io.cfl_start = cfg.cfl_start;
  io.cfl_ramp = cfg.cfl_ramp;
  io.sweeps = cfg.sweeps;
  io.cache_lines = cfg.cache_lines;

  const auto t_run = clock::now();
  auto last_report = t_run;
  Index last_report_step = s.physical_steps();
  const Index steps_at_start = s.physical_steps();
  analysis::OscillationAnalysis an;
  std::string lco_text = "no complete cycle yet";
  // snapshot cycle: once the LCO has converged, one more period with 10 field snapshots
  bool snapshot_mode = false;
  Real snap_t0 = 0, snap_period = 0;
  int snaps_done = 0;
  std::string pvd;
  r.stop = "t_end";
  r.stop_detail = fmt::format("reached stop.t_end = {}", cfg.t_end);
  const Index total_steps = static_cast<Index>(std::llround(cfg.t_end / cfg.dt));
  try {
    while (s.physical_steps() < total_steps) {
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
      if (phase == 0 && cfg.structure == StructureKind::pitch_plunge && s.physical_steps() >= cfg.startup_steps) {
        // release the structure at the forced motion's pose (h = 0) and rates
        const structure::Pose p = forced.pose();
        elastic = PitchPlunge2Dof(par, cfg.alpha0_deg * deg, structure::Pose{.h = 0, .alpha = p.alpha, .h_dot = 0,
                                                                              .alpha_dot = p.alpha_dot});
        c_elastic.attach(true);
        phase = 1;
        say(fmt::format("step {}: forced start-up over, structure released at alpha = {:.4f} deg", s.physical_steps(),
                        p.alpha / deg));
      }
      coupling::StepReport rep;
      structure::Pose pose;
      solver::ForceCoefficients f;
      // a non-physical inner iterate (typically in the impulsive start) does not end the run at
      // once: the step is taken again from its start with the pseudo CFL divided by 10, up to
      // three times (a warning each time); the history of the run is the same as without it
      const auto saved_elastic = elastic.checkpoint();
      solver::ImplicitOptions step_io = io;
      for (int attempt = 0;; ++attempt) {
        try {
          if (phase == 1) {
            rep = c_elastic.step(dto, step_io);
            pose = elastic.pose();
            f = c_elastic.forces();
          } else if (phase == 0) {
            rep = c_forced.step(dto, step_io);
            pose = forced.pose();
            f = c_forced.forces();
          } else {
            rep = c_rigid.step(dto, step_io);
            pose = rigid.pose();
            f = c_rigid.forces();
          }
          break;
        } catch (const solver::NonPhysicalState& e) {
          if (attempt == 3) throw;
          s.abandon_physical_step();
          resume(saved_elastic);
          step_io.cfl = std::max(step_io.cfl / 10, 1e-3);
          step_io.cfl_start = std::min(step_io.cfl_start, step_io.cfl);
          ++r.retried_steps;
          say(fmt::format("warning: step {}: {}; taking the step again with pseudo CFL {}", s.physical_steps() + 1,
                          e.what(), step_io.cfl));
        }
      }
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
      history << history_line(row);
      history.flush();
      r.inner_total += row.inner;
      r.inner_max = std::max(r.inner_max, row.inner);
      if (!row.converged) {
        ++r.inner_capped;
        if (r.inner_capped <= 20 || r.inner_capped % 100 == 0)
          say(fmt::format("warning: step {}: inner iterations hit time.max_inner = {} (L2 residual at {:.2e} of its "
                          "first value, max-norm {:.2e}; structure {:.2e}){}",
                          row.step, cfg.max_inner, row.l2_last / row.l2_first, row.max_last, row.structure_residual,
                          r.inner_capped == 20 ? "; further warnings every 100" : ""));
      }
      if (cfg.checkpoint_every > 0 && row.step % cfg.checkpoint_every == 0) write_checkpoint();
      if (snapshot_mode) {
        const Real target = snap_t0 + snap_period * snaps_done / 10.0;
        if (row.t + 0.5 * cfg.dt >= target && snaps_done < 10) {
          const auto sub = dir / "snapshots";
          std::filesystem::create_directories(sub);
          const std::string name = fmt::format("phase_{:02d}.vtm", snaps_done);
          (void)io::write_multiblock<2>((sub / name).string(), moved_blocks(pb.grid, s.motion()),
                                        field_arrays(s, gas.gamma()),
                                        io::VtkOptions{io::VtkEncoding::appended_raw, {}});
          pvd += fmt::format("    <DataSet timestep=\"{:.6f}\" part=\"0\" file=\"snapshots/{}\"/>\n", row.t, name);
          ++snaps_done;
        }
        if (snaps_done >= 10 && row.t + 0.5 * cfg.dt >= snap_t0 + snap_period) {
          r.stop = "converged";
          break;
        }
      } else if (phase != 0 || cfg.structure == StructureKind::prescribed) {
        if (row.step % 50 == 0) {
          an = analyse(rows, cfg);
          lco_text = describe(an, r.u_inf);
          if (an.converged) {
            r.stop = "converged";
            r.stop_detail = fmt::format("LCO converged: amplitude changes below {} over {} cycles at t = {:.2f}",
                                        cfg.lco_tolerance, cfg.lco_cycles, row.t);
            say(r.stop_detail);
            if (!cfg.snapshots) break;
            snapshot_mode = true;
            snap_t0 = row.t;
            snap_period = an.lco.period;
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
        // the nearest known end: t_end, the last cycle of a converged LCO (snapshots) or the wall limit
        Index remaining = total_steps - row.step;
        p.eta_to = "t_end";
        if (snapshot_mode) {
          const auto left = static_cast<Index>(std::ceil((snap_t0 + snap_period - row.t) / cfg.dt - 0.5));
          remaining = std::min(remaining, std::max<Index>(0, left));
          p.eta_to = "the snapshot cycle's end";
        }
        p.eta_seconds = p.seconds_per_step * static_cast<double>(remaining);
        if (cfg.wall_hours > 0) {
          const double wall_left =
              cfg.wall_hours * 3600.0 - std::chrono::duration<double>(now - t_run).count();
          if (wall_left < p.eta_seconds) {
            p.eta_seconds = std::max(0.0, wall_left);
            p.eta_to = "stop.wall_hours";
          }
        }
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
    an = analyse(rows, cfg);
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
  return r;
}

}  // namespace

Lco2dResult run_lco2d(const Lco2dConfig& cfg, const LcoHooks& hooks, const std::string& restart) {
  SteadyAirfoilConfig a = cfg.airfoil;
  a.rans = true;
  a.alpha_deg = 0;
  a.moment_x = cfg.elastic_axis;
  AirfoilHooks ah;
  ah.message = hooks.message;
  const detail::AirfoilProblem pb = detail::make_airfoil_problem(a, ah);
  if (hooks.message)
    hooks.message(fmt::format("{} blocks, {} cells; {} + Central4 + SA, dual time dt = {}, {} coupling with the {} "
                              "structure; M = {}, Re = {:.4g}; elastic axis at ({:.4f}, {:.4f})",
                              pb.grid.size(), (pb.ni - 1) * (pb.nj - 1), airfoil_scheme_label(a.scheme), cfg.dt,
                              cfg.full_coupling ? "full" : "loose", structure_kind_key(cfg.structure), a.mach,
                              a.flow_reynolds, pb.x_ref, pb.y_ref));
  if (a.scheme == AirfoilScheme::weno5_roe)
    return run_with<detail::RansSolverRoe>(cfg, hooks, restart, pb, gas::IdealGas<2, 1>(a.gamma),
                                           reconstruction::Weno5(a.weno_epsilon), flux::Roe{});
  return run_with<detail::RansSolverLDE>(cfg, hooks, restart, pb, gas::IdealGas<2, 1>(a.gamma),
                                         reconstruction::Weno5(a.weno_epsilon), flux::LowDiffusionECusp{});
}

}  // namespace hilde::examples
