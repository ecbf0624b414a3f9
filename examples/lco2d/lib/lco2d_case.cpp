// lco2d case file: every key with its range, default and unit (docs/cases.md, `lco2d --list-keys`),
// and the run's summary keys. Non-generic (docs/contributing.md, "Edges stay non-generic").
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "hilde/io/case_file.hpp"
#include "hilde/io/summary.hpp"
#include "lco2d/lco2d.hpp"

namespace hilde::examples {

std::string structure_kind_key(StructureKind k) {
  switch (k) {
    case StructureKind::pitch_plunge: return "2dof";
    case StructureKind::prescribed: return "prescribed";
    case StructureKind::rigid: return "rigid";
  }
  return "?";
}

Lco2dConfig read_lco2d_case(io::CaseFile& cf, std::string_view default_directory) {
  Lco2dConfig c;
  c.source = cf.name();
  SteadyAirfoilConfig& a = c.airfoil;
  a.alpha_deg = 0;  // the free stream runs along +x; the airfoil's incidence is its pitch
  // [flow]
  a.model = cf.string_choice("flow.model", {"sa", "laminar"}, "sa",
                             "equations: RANS with Spalart-Allmaras (fully turbulent, the paper's) or laminar "
                             "Navier-Stokes; both with WENO5, Shen-Zha 4th-order viscous terms and a no-slip wall [-]") ==
                    "laminar"
                ? FlowModel::laminar
                : FlowModel::sa;
  a.mach = cf.real("flow.mach", io::Range{.low = 0, .high = 5, .open_low = true}, 0.768, "free-stream Mach number [-]");
  a.flow_reynolds = cf.real("flow.reynolds", io::Range{.low = 1e2, .high = 1e10}, 1.727e6,
                            "chord Reynolds number rho U c / mu [-]");
  a.t_inf = cf.real("flow.t_inf", io::Range{.low = 50, .high = 2000}, 273.0,
                    "free-stream static temperature for Sutherland's law and the dimensional output [K]");
  a.gamma = cf.real("flow.gamma", io::Range{.low = 1, .high = 2, .open_low = true}, 1.4, "ratio of specific heats [-]");
  c.aoa_deg = cf.real("flow.aoa_deg", io::Range::closed(-20, 20), 0.0,
                      "free-stream angle of attack: a fixed incidence of the airfoil to the free stream on top of its "
                      "pitch, for the whole run (incidence = flow.aoa_deg + alpha(t); lift and plunge normal to the "
                      "free stream). The reading of the paper's 'initial AoA' its tables support (docs/cases.md, "
                      "\"Initial AoA\") [deg]");
  c.vortex_correction =
      cf.boolean("flow.vortex_correction", false,
                 "far field with the point vortex of the lift at the moving quarter chord, quasi-steady: its "
                 "circulation from the c_l of every steady-start iteration and of the end of every physical step "
                 "(docs/numerics.md, \"Far field\"); off by default (the runs before it) [-]");
  if (c.vortex_correction && a.mach >= 1)
    cf.fail("flow.vortex_correction", "the point-vortex far field needs a subsonic free stream (flow.mach < 1)");
  read_airfoil_grid_keys(cf, a);
  // [scheme]
  const std::string flux = cf.string_choice("scheme.flux", {"lde", "roe"}, "lde",
                                            "inviscid flux with WENO5: low-diffusion E-CUSP (the paper's) or Roe [-]");
  a.scheme = flux == "roe" ? AirfoilScheme::weno5_roe : AirfoilScheme::weno5_lde;
  a.weno_epsilon = cf.real("scheme.weno_epsilon", io::Range{.low = 0, .high = 1, .open_low = true}, 1e-2,
                           "WENO5 epsilon of the smoothness weights, absolute [-]");
  // [structure]
  const std::string model =
      cf.string_choice("structure.model", {"2dof", "prescribed", "rigid"}, "2dof",
                       "2dof: the pitch/plunge typical section (eq. 42-45); prescribed: harmonic motion of "
                       "[motion]; rigid: fixed at structure.initial_pitch_deg and structure.initial_h [-]");
  c.structure = model == "2dof" ? StructureKind::pitch_plunge
                : model == "prescribed" ? StructureKind::prescribed
                                        : StructureKind::rigid;
  const bool m753 = std::abs(a.mach - 0.753) < 1e-9;
  const char* table = " (default: the paper's Table 1 row of M = 0.753 when flow.mach = 0.753, else of M = 0.768)";
  c.x_alpha = cf.real("structure.x_alpha", io::Range::closed(-1, 1), 0.0484,
                      "static unbalance S_alpha/(m c), c.g. aft of the elastic axis positive [-]");
  c.r_alpha = cf.real("structure.r_alpha", io::Range{.low = 0, .high = 10, .open_low = true}, 0.197,
                      "radius of gyration about the elastic axis / chord [-]");
  c.delta_alpha = cf.real("structure.delta_alpha", io::Range::closed(0, 1), 0.0041,
                          "Lehr damping of pitch, fraction of critical [-]");
  c.delta_h = cf.real("structure.delta_h", io::Range::closed(0, 1), 0.0073, "Lehr damping of plunge [-]");
  c.mu = cf.real("structure.mu", io::Range{.low = 0, .high = 1e8, .open_low = true}, 942,
                 "mass ratio m / (pi rho_inf b^2), b = c/2 [-]");
  c.omega_alpha = cf.real("structure.omega_alpha", io::Range{.low = 0, .high = 100, .open_low = true},
                          m753 ? 0.32625 : 0.31988, std::string("uncoupled pitch circular frequency") + table + " [U/c]");
  c.omega_h = cf.real("structure.omega_h", io::Range{.low = 0, .high = 100, .open_low = true}, m753 ? 0.24790 : 0.24306,
                      std::string("uncoupled plunge circular frequency") + table + " [U/c]");
  if (!(c.x_alpha * c.x_alpha < c.r_alpha * c.r_alpha))
    cf.fail("structure.x_alpha", fmt::format("|x_alpha| must be below structure.r_alpha = {} (positive definite mass)",
                                             c.r_alpha));
  c.elastic_axis = cf.real("structure.elastic_axis", io::Range::closed(-1, 2), 0.25,
                           "elastic axis (rotation point and moment reference) along the chord from the leading "
                           "edge [x/c]");
  c.alpha0_deg = cf.real("structure.alpha0_deg", io::Range::closed(-20, 20), 0.75,
                         "alpha_0, the wind-off pitch angle (the springs' neutral position) [deg]");
  c.initial_pitch_deg = cf.real("structure.initial_pitch_deg", io::Range::closed(-20, 20), 0.05,
                                "pitch angle alpha at t = 0, at rest (the driver's first reading of the paper's "
                                "'initial AoA'; see flow.aoa_deg for the other); the initial field is set by "
                                "startup.field [deg]");
  if (cf.present("structure.initial_aoa_deg"))
    cf.fail("structure.initial_aoa_deg",
            "was renamed: the paper's 'initial AoA' is either an initial pitch (structure.initial_pitch_deg, what "
            "this key meant) or a free-stream angle of attack that stays (flow.aoa_deg); docs/cases.md, \"Initial "
            "AoA\"");
  c.initial_h = cf.real("structure.initial_h", io::Range::closed(-1, 1), 0.0, "plunge at t = 0, positive up [chord]");
  c.full_coupling = cf.string_choice("structure.coupling", {"full", "loose"}, "full",
                                     "full: the structure inside every pseudo iteration (the paper's); loose: once "
                                     "per physical step with the loads of the step before [-]") == "full";
  c.structure_tolerance = cf.real("structure.tolerance", io::Range{.low = 0, .high = 1, .open_low = true}, 1e-6,
                                  "max-norm of the structural residual that ends a physical step (with the flow "
                                  "criterion) [-]");
  if (c.structure == StructureKind::prescribed)
    for (const char* k : {"structure.initial_pitch_deg", "structure.initial_h"})
      if (cf.present(k)) cf.fail(k, "does not apply to structure.model = \"prescribed\" (the motion sets the pose)");
  if (c.structure != StructureKind::pitch_plunge)
    for (const char* k : {"structure.x_alpha", "structure.r_alpha", "structure.delta_alpha", "structure.delta_h",
                          "structure.mu", "structure.omega_alpha", "structure.omega_h", "structure.alpha0_deg",
                          "structure.coupling", "structure.tolerance"})
      if (cf.present(k)) cf.fail(k, "applies to structure.model = \"2dof\" only");
  // [startup]
  c.startup_steps = cf.integer("startup.steps", io::IntRange::closed(0, 100000000), 0,
                               "forced start-up (off by default): for this many steps alpha = alpha_0 + "
                               "startup.amplitude_deg sin(startup.omega t), h = 0, then the structure is released [-]");
  c.startup_amplitude_deg = cf.real("startup.amplitude_deg", io::Range::closed(0, 10), 1.0,
                                    "amplitude of the forced start-up [deg]");
  c.startup_omega = cf.real("startup.omega", io::Range{.low = 0, .high = 100, .open_low = true}, 0.2,
                            "circular frequency of the forced start-up [U/c]");
  if (c.startup_steps > 0 && c.structure != StructureKind::pitch_plunge)
    cf.fail("startup.steps", "a forced start-up applies to structure.model = \"2dof\" only");
  c.steady_start = cf.string_choice("startup.field", {"uniform", "steady"}, "uniform",
                                    "initial field: uniform = the free stream everywhere (the paper's Tables 2-4); "
                                    "steady = a steady state at the initial pose (grid at rest) converged in pseudo "
                                    "time first (the paper's section 6 remark; a periodic start for forced motion) [-]") ==
                   "steady";
  c.steady_max_iterations =
      cf.integer("startup.steady_max_iterations", io::IntRange::closed(1, 10000000), 5000,
                 "startup.field = \"steady\": at most this many implicit pseudo iterations (local time steps) [-]");
  c.steady_drop_orders = cf.real("startup.steady_drop_orders", io::Range{.low = 0, .high = 16, .open_low = true}, 8.0,
                                 "startup.field = \"steady\": converged when the RMS density residual fell this many "
                                 "orders below the first iteration's [-]");
  c.steady_cfl = cf.real("startup.steady_cfl", io::Range{.low = 0, .high = 1e8, .open_low = true}, 50.0,
                         "startup.field = \"steady\": CFL after the ramp (from 1) [-]");
  c.steady_cfl_ramp = cf.integer("startup.steady_cfl_ramp", io::IntRange::closed(0, 1000000), 100,
                                 "startup.field = \"steady\": iterations of the geometric CFL ramp [-]");
  c.steady_lhs_every = cf.integer("startup.steady_lhs_every", io::IntRange::closed(1, 100000), 1,
                                  "startup.field = \"steady\": rebuild the implicit left-hand side every this many "
                                  "pseudo iterations and when the CFL changes (as time.lhs_every) [-]");
  if (!c.steady_start)
    for (const char* k : {"startup.steady_max_iterations", "startup.steady_drop_orders", "startup.steady_cfl",
                          "startup.steady_cfl_ramp", "startup.steady_lhs_every"})
      if (cf.present(k)) cf.fail(k, "applies to startup.field = \"steady\" only");
  // [motion]
  c.pitch_mean_deg = cf.real("motion.pitch_mean_deg", io::Range::closed(-20, 20), 0.0,
                             "prescribed motion: mean pitch angle [deg]");
  c.pitch_amplitude_deg = cf.real("motion.pitch_amplitude_deg", io::Range::closed(0, 20), 0.0,
                                  "prescribed motion: pitch amplitude [deg]");
  c.pitch_phase_deg = cf.real("motion.pitch_phase_deg", io::Range::closed(-360, 360), 0.0,
                              "prescribed motion: phase of the pitch, alpha = mean + A sin(omega t + phase) [deg]");
  c.plunge_mean = cf.real("motion.plunge_mean", io::Range::closed(-1, 1), 0.0, "prescribed motion: mean plunge [chord]");
  c.plunge_amplitude = cf.real("motion.plunge_amplitude", io::Range::closed(0, 1), 0.0,
                               "prescribed motion: plunge amplitude [chord]");
  c.plunge_phase_deg = cf.real("motion.plunge_phase_deg", io::Range::closed(-360, 360), 0.0,
                               "prescribed motion: phase of the plunge [deg]");
  c.motion_omega = cf.real("motion.omega", io::Range{.low = 0, .high = 100}, 0.2,
                           "prescribed motion: circular frequency (reduced frequency k = omega / 2) [U/c]");
  if (c.structure != StructureKind::prescribed)
    for (const char* k : {"motion.pitch_mean_deg", "motion.pitch_amplitude_deg", "motion.pitch_phase_deg",
                          "motion.plunge_mean", "motion.plunge_amplitude", "motion.plunge_phase_deg", "motion.omega"})
      if (cf.present(k)) cf.fail(k, "applies to structure.model = \"prescribed\" only");
  // [time]
  c.dt = cf.real("time.dt", io::Range{.low = 0, .high = 10, .open_low = true}, 0.01, "physical time step [c/U_inf]");
  c.max_inner = cf.integer("time.max_inner", io::IntRange::closed(1, 100000), 50,
                           "cap of inner (pseudo) iterations per physical step; a warning when hit [-]");
  c.min_inner = cf.integer("time.min_inner", io::IntRange::closed(1, c.max_inner), 1,
                           "least inner iterations per physical step, at most time.max_inner [-]");
  c.criterion = cf.string_choice("time.criterion", {"l2", "max", "either"}, "l2",
                                 "inner convergence: l2 = the L2 density residual fell time.drop_orders; max = its "
                                 "max-norm below time.max_norm; either = the first of both (eq. 41) [-]");
  c.drop_orders = cf.real("time.drop_orders", io::Range{.low = 0, .high = 16, .open_low = true}, 4.0,
                          "orders of the L2 criterion [-]");
  c.max_norm = cf.real("time.max_norm", io::Range{.low = 0, .high = 1, .open_low = true}, 1e-6,
                       "bound of the max-norm criterion [-]");
  c.loads_tolerance = cf.real("time.loads_tolerance", io::Range::closed(0, 1), 0.0,
                              "full coupling: a step may also end when c_l and c_m changed by less than this between "
                              "two inner iterations (with structure.tolerance), before the flow criterion holds; 0: "
                              "off (docs/performance.md, \"Loads criterion\") [-]");
  c.extrapolate = cf.boolean("time.extrapolate", false,
                             "start every BDF2 step's inner iterations from the linear extrapolation 2 Q^n - Q^{n-1} "
                             "of the flow (and of the 2-DOF structure) instead of Q^n: the same converged step from a "
                             "closer start, so fewer iterations to a loads or max-norm criterion (docs/performance.md, "
                             "\"Extrapolated start\") [-]");
  if (c.loads_tolerance > 0 && (c.structure != StructureKind::pitch_plunge || !c.full_coupling))
    cf.fail("time.loads_tolerance", "applies to structure.model = \"2dof\" with structure.coupling = \"full\" only");
  c.cfl = cf.real("time.cfl", io::Range{.low = 0, .high = 1e8, .open_low = true}, 1000.0,
                  "pseudo-time CFL after the ramp (1000: half the inner iterations of 100 on Case E, "
                  "docs/validation.md) [-]");
  c.cfl_start = cf.real("time.cfl_start", io::Range{.low = 0, .high = c.cfl, .open_low = true}, std::min(1.0, c.cfl),
                        "pseudo-time CFL of the first inner iteration of every step, at most time.cfl [-]");
  c.cfl_ramp = cf.integer("time.cfl_ramp", io::IntRange::closed(0, 100000), 6,
                          "inner iterations of the geometric CFL ramp within every step [-]");
  c.sweeps = static_cast<int>(
      cf.integer("time.sweeps", io::IntRange::closed(1, 100), 1, "symmetric Gauss-Seidel sweeps per inner iteration [-]"));
  c.cache_lines = cf.boolean("time.cache_lines", true,
                             "keep each line's block system from the forward for the backward half sweep: the same "
                             "result bit for bit, 1.16x faster per step on Case E (193 x 97), 1 kB more memory per cell [-]");
  c.lhs_every = cf.integer("time.lhs_every", io::IntRange::closed(1, 100000), c.cache_lines ? 100 : 1,
                           "rebuild the implicit left-hand side (local steps, face blocks, line factors) every this "
                           "many inner iterations and whenever the pseudo CFL changes; in between only the "
                           "right-hand side is re-formed. Default 100 (with time.cache_lines; else 1): once per "
                           "physical step after the CFL ramp, 2x faster per step on Case E with the same inner "
                           "iterations and motion (docs/performance.md, \"Frozen left-hand side\"); 1: every "
                           "iteration. More than 1 needs time.cache_lines [-]");
  if (c.lhs_every > 1 && !c.cache_lines)
    cf.fail("time.lhs_every", "a left-hand side kept over iterations needs time.cache_lines = true");
  c.lhs_refactor = cf.boolean("time.lhs_refactor", false,
                              "with time.lhs_every > 1: in the CFL ramp form only the line systems again from the "
                              "kept Jacobians (cheaper ramp iterations; less robust in an impulsive start) "
                              "(docs/performance.md, \"Frozen left-hand side\") [-]");
  if (c.lhs_refactor && c.lhs_every == 1) cf.fail("time.lhs_refactor", "needs time.lhs_every > 1");
  c.lhs_single = cf.boolean("time.lhs_single", false,
                            "keep the line systems in single precision and run the later Gauss-Seidel sweeps in "
                            "float: half their memory (0.5 kB per cell less on 2D RANS, 0.7 with time.lhs_refactor); the residual "
                            "stays double, so the converged steps are the same, not the iterates (docs/performance.md, \"Single-"
                            "precision line systems\") [-]");
  if (c.lhs_single && !c.cache_lines) cf.fail("time.lhs_single", "needs time.cache_lines = true");
  // [stop]
  c.t_end = cf.real("stop.t_end", io::Range{.low = 0, .high = 1e7, .open_low = true}, 2000.0,
                    "stop at this time at the latest [c/U_inf]");
  c.lco_tolerance = cf.real("stop.lco_tolerance", io::Range{.low = 0, .high = 1, .open_low = true}, 1e-3,
                            "a converged LCO: the cycle-to-cycle change of the pitch and plunge amplitudes relative "
                            "to the amplitude is below this over stop.lco_cycles cycles [-]");
  c.lco_cycles = cf.integer("stop.lco_cycles", io::IntRange::closed(2, 1000), 3,
                            "cycles of the converged-LCO test [-]");
  c.lco_reference_plunge = cf.string_choice("stop.lco_reference", {"pitch", "plunge"}, "pitch",
                                            "the signal whose up-crossings delimit the cycles of the LCO analysis: "
                                            "pitch, or plunge when a decaying pitch-like mode still dominates alpha "
                                            "(docs/lco_analysis.md) [-]") == "plunge";
  c.wall_hours = cf.real("stop.wall_hours", io::Range::closed(0, 1e4), 0.0,
                         "stop (with a checkpoint) after this wall-clock time; 0: no limit [h]");
  // [output]
  c.directory = cf.path("output.directory", default_directory, "folder of the output files (created); --out overrides it [folder]")
                    .string();
  c.every = cf.integer("output.every", io::IntRange::closed(0, 100000000), 100,
                       "progress line every this many physical steps; 0: none [-]");
  c.checkpoint_every = cf.integer("output.checkpoint_every", io::IntRange::closed(0, 100000000), 2000,
                                  "write checkpoint.bin every this many steps (also at the end and on Ctrl-C); 0: only "
                                  "then [-]");
  c.snapshots = cf.boolean("output.snapshots", true,
                           "once the LCO has converged, run one more cycle and write the fields at 10 phases of it "
                           "(snapshots/, snapshots.pvd) [-]");
  c.plots = cf.boolean("output.plots", true, "run docs/plots/plot_lco.py on history.csv (python3 + matplotlib) [-]");
  c.label = cf.string("output.label", "", "name of the case in the output and the summary [-]");
  return c;
}

std::string lco2d_key_table() {
  io::CaseFile doc = io::CaseFile::documentation_only();
  (void)read_lco2d_case(doc);
  return io::key_table_markdown(doc.documented_keys());
}

Lco2dConfig default_lco2d_config() {
  io::CaseFile cf = io::CaseFile::from_string("", "<built-in default case>");
  Lco2dConfig c = read_lco2d_case(cf);
  cf.finish();
  c.label = "Case E (M = 0.768, initial pitch 0.05 deg, alpha_0 = 0.75 deg)";
  return c;
}

namespace {
/// The keys of the built-in main case over the defaults: examples/lco2d/cases/case_e_193_fast.toml
/// without its comments and output keys (a regression test holds the two equal).
constexpr const char* main_case_keys = R"([structure]
initial_h = 0.02
[startup]
field = "steady"
[time]
dt = 0.04
loads_tolerance = 1e-8
extrapolate = true
lhs_refactor = true
lhs_single = true
[stop]
t_end = 3000.0
lco_reference = "plunge"
[output]
checkpoint_every = 500
)";
}  // namespace

Lco2dConfig main_lco2d_config() {
  io::CaseFile cf = io::CaseFile::from_string(main_case_keys, "<built-in main case>");
  Lco2dConfig c = read_lco2d_case(cf);
  cf.finish();
  c.source = "<built-in main case>";
  c.label = "Case E, 193 x 97, dt 0.04, steady start at h = 6 mm, fast inner iteration";
  return c;
}

Lco2dConfig quick_lco2d_config() {
  Lco2dConfig c = default_lco2d_config();
  c.airfoil.ni = 65;
  c.airfoil.nj = 33;
  c.airfoil.blocks = {2, 1};
  c.t_end = 50;
  c.checkpoint_every = 1000;
  c.directory = "lco2d_quick_out";
  c.source = "<built-in quick case>";
  c.label = "Case E, quick (65 x 33 grid, t <= 50)";
  return c;
}

Lco2dConfig load_lco2d_case(const std::string& path) {
  io::CaseFile cf = io::CaseFile::open(path);
  Lco2dConfig c = read_lco2d_case(cf);
  cf.finish();
  if (c.label.empty()) c.label = path;
  return c;
}

void add_lco2d_summary(io::Summary& s, const Lco2dConfig& cfg, const Lco2dResult& r) {
  s.set("case", cfg.source);
  s.set("label", cfg.label);
  s.set("scheme", airfoil_scheme_label(cfg.airfoil.scheme));
  s.set("mach", cfg.airfoil.mach);
  s.set("reynolds", cfg.airfoil.flow_reynolds);
  s.set("model", flow_model_key(cfg.airfoil.model));
  s.set("structure", structure_kind_key(cfg.structure));
  s.set("coupling", cfg.full_coupling ? "full" : "loose");
  s.set("alpha0_deg", cfg.alpha0_deg);
  s.set("initial_pitch_deg", cfg.initial_pitch_deg);
  s.set("aoa_deg", cfg.aoa_deg);
  s.set("vortex_correction", cfg.vortex_correction);
  s.set("ni", static_cast<long long>(cfg.airfoil.ni));
  s.set("nj", static_cast<long long>(cfg.airfoil.nj));
  s.set("cells", static_cast<long long>(r.cells));
  s.set("dt", cfg.dt);
  s.set("steps", static_cast<long long>(r.steps));
  s.set("t", r.t);
  s.set("stop_reason", r.stop);
  s.set("stop_detail", r.stop_detail);
  s.set("lco_status", r.status);
  s.set("lco_converged", r.lco_converged);
  s.set("lco_reference", cfg.lco_reference_plunge ? "plunge" : "pitch");
  s.set("lco_last_relative_change", r.last_relative_change);
  s.set("cycles", static_cast<long long>(r.cycles.size()));
  s.set("h_mm", r.converged.h_mm);
  s.set("alpha_deg", r.converged.alpha_deg);
  s.set("frequency_hz", r.converged.frequency_hz);
  s.set("period", r.converged.period);
  s.set("phase_deg", r.converged.phase_deg);
  s.set("mean_alpha_deg", r.converged.mean_alpha_deg);
  s.set("mean_h_mm", r.converged.mean_h_mm);
  s.set("mean_cl", r.converged.mean_cl);
  s.set("mean_cm", r.converged.mean_cm);
  s.set("u_inf", r.u_inf);
  s.set("wind_off_omega_1", r.wind_off_frequency_1);
  s.set("wind_off_omega_2", r.wind_off_frequency_2);
  s.set("inner_iterations_mean", r.steps > 0 ? static_cast<double>(r.inner_total) / static_cast<double>(r.steps) : 0.0);
  s.set("inner_iterations_max", static_cast<long long>(r.inner_max));
  s.set("inner_capped", static_cast<long long>(r.inner_capped));
  s.set("retried_steps", static_cast<long long>(r.retried_steps));
  s.set("initial_field", cfg.steady_start ? "steady" : "uniform");
  if (cfg.steady_start) {
    s.set("steady_iterations", static_cast<long long>(r.steady_iterations));
    s.set("steady_drop_orders", r.steady_drop);
    s.set("steady_cl", r.steady_cl);
    s.set("steady_cm", r.steady_cm);
    s.set("steady_seconds", r.steady_seconds);
  }
  s.set("wall_seconds", r.wall_seconds);
  s.set("seconds_per_step", r.seconds_per_step);
  s.set("checkpoint_seconds_max", r.checkpoint_seconds);
  s.set("checkpoint_bytes", r.checkpoint_bytes);
}

}  // namespace hilde::examples
