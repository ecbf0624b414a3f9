// The steady_airfoil facade: case reading, dispatch to the solver configuration, output files and
// summary (the grid keys and the problem set-up are examples/airfoil/lib/airfoil_setup.cpp's). Non-generic (docs/contributing.md, "Edges stay non-generic").
#include "steady_airfoil/steady_airfoil.hpp"

#include <algorithm>
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "common/cli.hpp"
#include "common/data.hpp"
#include "hilde/io/case_file.hpp"
#include "hilde/io/plot3d.hpp"
#include "hilde/io/summary.hpp"
#include "hilde/io/vtk.hpp"
#include "hilde/mesh/airfoil.hpp"
#include "hilde/mesh/ogrid.hpp"
#include "steady_airfoil/lib/run_airfoil_impl.hpp"

namespace hilde::examples {

std::string stop_reason_key(StopReason r) {
  switch (r) {
    case StopReason::converged: return "converged";
    case StopReason::stalled: return "stalled";
    case StopReason::max_iterations: return "max_iterations";
    case StopReason::interrupted: return "interrupted";
    case StopReason::non_physical: return "non_physical";
  }
  return "?";
}

SteadyAirfoilConfig read_steady_airfoil_case(io::CaseFile& cf) {
  SteadyAirfoilConfig c;
  c.source = cf.name();
  c.moment_x = cf.real("geometry.moment_x", io::Range::closed(-1, 2), 0.25,
                       "pitching-moment reference point along the chord line, from the leading edge [x/c]");
  // [flow] model first: the RANS grid defaults follow from it
  const std::string model =
      cf.string_choice("flow.model", {"euler", "laminar", "sa"}, "euler",
                       "equations: inviscid (slip wall), laminar Navier-Stokes or RANS with Spalart-Allmaras (both "
                       "with a no-slip adiabatic wall, fully laminar / fully turbulent, WENO5 only) [-]");
  c.model = model == "sa" ? FlowModel::sa : model == "laminar" ? FlowModel::laminar : FlowModel::euler;
  c.flow_reynolds = cf.real("flow.reynolds", io::Range{.low = 1e0, .high = 1e10}, 1.727e6,
                            "chord Reynolds number rho U c / mu (flow.model = \"laminar\" or \"sa\") [-]");
  c.t_inf = cf.real("flow.t_inf", io::Range{.low = 50, .high = 2000}, 273.0,
                    "free-stream static temperature for Sutherland's law (flow.model = \"laminar\" or \"sa\") [K]");
  if (!c.viscous())
    for (const char* k : {"flow.reynolds", "flow.t_inf"})
      if (cf.present(k)) cf.fail(k, "applies to flow.model = \"laminar\" or \"sa\" only");
  read_airfoil_grid_keys(cf, c);
  // [flow]
  c.mach = cf.real("flow.mach", io::Range{.low = 0, .high = 5, .open_low = true}, 0.768,
                   "free-stream Mach number [-]");
  c.alpha_deg = cf.real("flow.alpha_deg", io::Range::closed(-30, 30), -0.2, "angle of attack, nose-up [deg]");
  c.gamma = cf.real("flow.gamma", io::Range{.low = 1, .high = 2, .open_low = true}, 1.4, "ratio of specific heats [-]");
  const bool vortex_given = cf.present("flow.vortex_correction");
  const bool vortex_on =
      cf.boolean("flow.vortex_correction", true,
                 "far field with the point vortex of the lift (Thomas & Salas 1986), its circulation updated every "
                 "iteration from c_l; not given: on where it applies (flow.mach < 1, the far field at least 5 "
                 "chords from the quarter chord, steady iterations); true fails for a far field it cannot apply to [-]");
  if (vortex_given && vortex_on && c.mach >= 1)
    cf.fail("flow.vortex_correction", "the point-vortex far field needs a subsonic free stream (flow.mach < 1)");
  c.vortex = !vortex_given ? SteadyAirfoilConfig::Vortex::automatic
             : vortex_on   ? SteadyAirfoilConfig::Vortex::on
                           : SteadyAirfoilConfig::Vortex::off;
  // [scheme]
  const std::string recon = cf.string_choice("scheme.reconstruction", {"weno5", "muscl"}, "weno5",
                                             "reconstruction: WENO5 (Jiang-Shu weights) or MUSCL with the van Leer "
                                             "limiter [-]");
  const std::string flux =
      cf.string_choice("scheme.flux", {"lde", "roe"}, recon == "muscl" ? "roe" : "lde",
                       "inviscid flux: low-diffusion E-CUSP or Roe with Harten's entropy fix; muscl needs roe [-]");
  if (recon == "muscl" && flux != "roe")
    cf.fail("scheme.flux", "MUSCL is built with the Roe flux only (scheme.flux = \"roe\")");
  if (recon == "muscl" && c.viscous())
    cf.fail("scheme.reconstruction", "flow.model = \"" + model + "\" is built with WENO5 only (the instantiated "
                                     "configurations of the driver)");
  c.scheme = recon == "muscl" ? AirfoilScheme::muscl_roe : flux == "roe" ? AirfoilScheme::weno5_roe : AirfoilScheme::weno5_lde;
  c.weno_epsilon = cf.real("scheme.weno_epsilon", io::Range{.low = 0, .high = 1, .open_low = true}, 1e-2,
                           "WENO5 epsilon of the smoothness weights, absolute [-]");
  // [solver]
  c.implicit = cf.string_choice("solver.method", {"explicit", "implicit"}, "implicit",
                                "pseudo-time scheme: explicit SSP-RK3 with local steps, or implicit Euler with "
                                "line Gauss-Seidel relaxation (docs/numerics.md) [-]") == "implicit";
  c.cfl = cf.real("solver.cfl", io::Range{.low = 0, .high = c.implicit ? 1e8 : 10, .open_low = true},
                  c.implicit ? 100.0 : 1.0,
                  "CFL number of the local pseudo-time steps; explicit: at most 10, default 1; implicit: the "
                  "value after the ramp, at most 1e8, default 100 [-]");
  c.cfl_start = cf.real("solver.cfl_start", io::Range{.low = 0, .high = c.cfl, .open_low = true}, std::min(1.0, c.cfl),
                        "implicit: CFL of the first iteration, at most solver.cfl [-]");
  c.cfl_ramp = cf.integer("solver.cfl_ramp", io::IntRange::closed(0, 100000000), 100,
                          "implicit: iterations of the geometric CFL ramp from solver.cfl_start to solver.cfl [-]");
  c.sweeps = static_cast<int>(cf.integer("solver.sweeps", io::IntRange::closed(1, 100), 1,
                                         "implicit: symmetric Gauss-Seidel sweeps per iteration [-]"));
  c.roe_lhs = cf.string_choice("solver.lhs", {"roe", "spectral"}, "roe",
                               "implicit: dissipation of the left-hand side, the Roe-type |A| of each face or its "
                               "spectral radius (Rusanov-type) [-]") == "roe";
  c.cache_lines = cf.boolean("solver.cache_lines", false,
                             "implicit: keep each line's block system from the forward for the backward half sweep: "
                             "the same result bit for bit, faster (lco2d: 1.16x per step), about 1 kB more memory "
                             "per cell (2D RANS) [-]");
  c.lhs_every = cf.integer("solver.lhs_every", io::IntRange::closed(1, 100000000), 1,
                           "implicit: rebuild the left-hand side (local steps, face blocks, line factors) every this "
                           "many iterations and when the CFL changes; in between only the right-hand side is "
                           "re-formed. Needs solver.cache_lines = true. 1: every iteration [-]");
  if (c.lhs_every > 1 && !c.cache_lines)
    cf.fail("solver.lhs_every", "a left-hand side kept over iterations needs solver.cache_lines = true");
  if (!c.implicit)
    for (const char* k : {"solver.cfl_start", "solver.cfl_ramp", "solver.sweeps", "solver.lhs", "solver.cache_lines",
                          "solver.lhs_every"})
      if (cf.present(k)) cf.fail(k, "applies to solver.method = \"implicit\" only");
  c.max_iterations = cf.integer("solver.max_iterations", io::IntRange::closed(1, 100000000), 50000,
                                "largest number of pseudo-time iterations [-]");
  c.residual_drop_orders = cf.real("solver.residual_drop_orders", io::Range{.low = 0, .high = 16, .open_low = true}, 8.0,
                                   "stop when the RMS density residual fell this many orders below the first one [-]");
  c.stall_iterations = cf.integer("solver.stall_iterations", io::IntRange::closed(0, 100000000), 5000,
                                  "stop as stalled when the residual has not reached a new minimum (1 % below the "
                                  "best so far) for this many iterations; 0: never [-]");
  // [output]
  c.directory = cf.path("output.directory", "steady_airfoil_out",
                        "folder of the output files (created); --out overrides it [folder]")
                    .string();
  c.every = cf.integer("output.every", io::IntRange::closed(0, 100000000), 100,
                       "progress line every this many iterations; 0: none [-]");
  c.write_fields = cf.boolean("output.fields", true, "write the cell fields as fields.vtm + fields_<block>.vts [-]");
  c.write_surface = cf.boolean("output.surface", true, "write surface.csv: x, y, cp, cf of every wall face [-]");
  c.write_history = cf.boolean("output.history", true, "write history.csv: iteration, residual, cl, cd, cm [-]");
  // [unsteady]
  c.unsteady_steps = cf.integer("unsteady.steps", io::IntRange::closed(0, 100000000), 0,
                                "after the steady iterations: this many physical steps of dual time stepping "
                                "(BDF2, implicit pseudo time) from the state reached; 0: none [-]");
  c.unsteady_dt = cf.real("unsteady.dt", io::Range{.low = 0, .high = 100, .open_low = true}, 0.01,
                          "physical time step [c/U_inf]");
  c.unsteady_max_inner = cf.integer("unsteady.max_inner", io::IntRange::closed(1, 100000), 50,
                                    "cap of inner iterations per physical step (a warning when hit) [-]");
  c.unsteady_cfl_ramp = cf.integer("unsteady.cfl_ramp", io::IntRange::closed(0, 100000), 10,
                                   "inner iterations of the pseudo-CFL ramp from solver.cfl_start to solver.cfl "
                                   "within every physical step [-]");
  c.unsteady_drop_orders = cf.real("unsteady.drop_orders", io::Range{.low = 0, .high = 16, .open_low = true}, 4.0,
                                   "inner iterations stop when the L2 residual fell this many orders (eq. 41) [-]");
  return c;
}

std::string steady_airfoil_key_table() {
  io::CaseFile doc = io::CaseFile::documentation_only();
  (void)read_steady_airfoil_case(doc);
  return io::key_table_markdown(doc.documented_keys());
}

SteadyAirfoilConfig default_steady_airfoil_config() {
  io::CaseFile cf = io::CaseFile::from_string("", "<built-in default case>");
  SteadyAirfoilConfig c = read_steady_airfoil_case(cf);
  cf.finish();
  return c;
}

SteadyAirfoilConfig load_steady_airfoil_case(const std::string& path) {
  io::CaseFile cf = io::CaseFile::open(path);
  SteadyAirfoilConfig c = read_steady_airfoil_case(cf);
  cf.finish();
  return c;
}

namespace {
void say(const AirfoilHooks& hooks, const std::string& s) {
  if (hooks.message) hooks.message(s);
}
}  // namespace

SteadyAirfoilResult run_steady_airfoil(const SteadyAirfoilConfig& cfg, const AirfoilHooks& hooks) {
  const auto t0 = std::chrono::steady_clock::now();
  const detail::AirfoilProblem pb = detail::make_airfoil_problem(cfg, hooks);
  const double grid_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string split = pb.ni > 0 ? fmt::format(" ({} x {})", cfg.blocks[0], cfg.blocks[1]) : std::string();
  say(hooks, fmt::format("{} blocks{}, {} cells; {}, CFL {}, M = {}, alpha = {} deg; chord {:.6g}, moment "
                         "about ({:.4g}, {:.4g})",
                         pb.grid.size(), split, detail::cells_of(pb.grid), airfoil_scheme_label(cfg.scheme), cfg.cfl,
                         cfg.mach, cfg.alpha_deg, pb.chord, pb.x_ref, pb.y_ref));
  detail::AirfoilSolution sol;
  switch (cfg.scheme) {
    case AirfoilScheme::weno5_lde:
      sol = cfg.rans()      ? detail::solve_rans_weno5_lde(pb, cfg, hooks)
            : cfg.viscous() ? detail::solve_laminar_weno5_lde(pb, cfg, hooks)
                            : detail::solve_weno5_lde(pb, cfg, hooks);
      break;
    case AirfoilScheme::weno5_roe:
      sol = cfg.rans()      ? detail::solve_rans_weno5_roe(pb, cfg, hooks)
            : cfg.viscous() ? detail::solve_laminar_weno5_roe(pb, cfg, hooks)
                            : detail::solve_weno5_roe(pb, cfg, hooks);
      break;
    case AirfoilScheme::muscl_roe: sol = detail::solve_muscl_roe(pb, cfg, hooks); break;
  }
  SteadyAirfoilResult r = std::move(sol.result);
  r.setup_seconds += grid_seconds;
  if (cfg.directory.empty()) return r;
  const std::filesystem::path dir(cfg.directory);
  std::filesystem::create_directories(dir);
  if (cfg.write_fields) {
    const std::string vtm = (dir / "fields.vtm").string();
    (void)io::write_multiblock<2>(vtm, pb.grid.blocks, sol.fields, io::VtkOptions{io::VtkEncoding::appended_raw, {}});
    r.files.push_back(vtm);
  }
  if (cfg.write_surface) {
    std::string t = "x,y,cp,cf\n";
    for (const auto& p : r.surface) t += fmt::format("{:.10g},{:.10g},{:.10g},{:.10g}\n", p[0], p[1], p[2], p[3]);
    write_text_file((dir / "surface.csv").string(), t);
    r.files.push_back((dir / "surface.csv").string());
  }
  if (cfg.write_history && !r.unsteady_history.empty()) {
    std::string t = "step,t,cl,cd,cm,inner\n";
    for (std::size_t k = 0; k < r.unsteady_history.size(); ++k) {
      const auto& h = r.unsteady_history[k];
      t += fmt::format("{},{:.10g},{:.10g},{:.10g},{:.10g},{}\n", k + 1, h[0], h[1], h[2], h[3], r.inner_iterations[k]);
    }
    write_text_file((dir / "unsteady_history.csv").string(), t);
    r.files.push_back((dir / "unsteady_history.csv").string());
  }
  if (cfg.write_history) {
    std::string t = "iteration,residual,cl,cd,cm\n";
    for (const auto& h : r.history)
      t += fmt::format("{},{:.8e},{:.10g},{:.10g},{:.10g}\n", h.iteration, h.residual, h.cl, h.cd, h.cm);
    write_text_file((dir / "history.csv").string(), t);
    r.files.push_back((dir / "history.csv").string());
  }
  return r;
}

void add_steady_airfoil_summary(io::Summary& s, const SteadyAirfoilConfig& cfg, const SteadyAirfoilResult& r) {
  s.set("case", cfg.source);
  s.set("scheme", airfoil_scheme_label(r.scheme));
  s.set("mach", cfg.mach);
  s.set("alpha_deg", cfg.alpha_deg);
  s.set("cfl", cfg.cfl);
  s.set("method", cfg.implicit ? "implicit" : "explicit");
  s.set("model", flow_model_key(cfg.model));
  s.set("vortex_correction", r.vortex_correction);
  if (!r.vortex_detail.empty()) s.set("vortex_detail", r.vortex_detail);
  s.set("farfield_distance", r.farfield_distance);
  if (cfg.unsteady_steps > 0) {
    s.set("unsteady_steps", static_cast<long long>(r.unsteady_steps));
    s.set("unsteady_dt", cfg.unsteady_dt);
    s.set("inner_iterations_mean", r.inner_mean);
    s.set("inner_iterations_max", static_cast<long long>(r.inner_max));
    s.set("inner_not_converged", static_cast<long long>(r.inner_not_converged));
    s.set("unsteady_seconds_per_step", r.unsteady_seconds / std::max<double>(1, static_cast<double>(r.unsteady_steps)));
    if (r.shedding.analysed) {
      const auto& sh = r.shedding;
      s.set("oscillation_status", sh.status);
      s.set("oscillation_cycles", static_cast<long long>(sh.cycles));
      s.set("strouhal", sh.strouhal);
      s.set("cl_mean", sh.cl_mean);
      s.set("cl_amplitude", sh.cl_amplitude);
      s.set("cd_mean", sh.cd_mean);
      s.set("cd_amplitude", sh.cd_amplitude);
      s.set("cm_mean", sh.cm_mean);
      s.set("cm_amplitude", sh.cm_amplitude);
    }
  }
  if (cfg.viscous()) {
    s.set("reynolds", cfg.flow_reynolds);
    s.set("y_plus_max", r.y_plus_max);
    s.set("y_plus_mean", r.y_plus_mean);
  }
  s.set("ni", static_cast<long long>(r.ni));
  s.set("nj", static_cast<long long>(r.nj));
  s.set("cells", static_cast<long long>(r.cells));
  s.set("blocks", r.blocks);
  s.set("cl", r.cl);
  s.set("cd", r.cd);
  s.set("cm", r.cm);
  s.set("chord", r.chord);
  s.set("x_ref", r.x_ref);
  s.set("iterations", static_cast<long long>(r.iterations));
  s.set("first_residual", r.first_residual);
  s.set("last_residual", r.last_residual);
  s.set("min_residual", r.min_residual);
  s.set("residual_drop_orders", r.drop_orders);
  s.set("stop_reason", stop_reason_key(r.stop));
  s.set("stop_detail", r.stop_detail);
  s.set("wall_seconds", r.wall_seconds);
  s.set("setup_seconds", r.setup_seconds);
  s.set("seconds_per_iteration", r.iterations > 0 ? r.wall_seconds / static_cast<double>(r.iterations) : 0.0);
}

}  // namespace hilde::examples
