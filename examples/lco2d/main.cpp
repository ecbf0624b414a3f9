// lco2d: TOML case file -> the aeroelastic limit cycle of an elastically mounted airfoil (2D RANS,
// dual time, fully coupled 2-DOF structure on a moving grid): history.csv, cycles.csv, the LCO
// analysis (printed and in --summary JSON), plots, field snapshots over one cycle, checkpoints.
// Without --case: the quick built-in Case E (coarse grid, short record; see --help); --full: Case E
// on the paper's 193 x 97 grid until the LCO has converged. Ctrl-C stops after the current step
// and writes a checkpoint; --restart continues from one exactly.
#include <fmt/format.h>

#include <csignal>
#include <cstdio>

#include "common/cli.hpp"
#include "hilde/io/summary.hpp"
#include "lco2d/lco2d.hpp"

namespace ex = hilde::examples;

namespace {
constexpr const char* usage =
    "usage: lco2d [--case FILE.toml | --full] [--out DIR] [--t-end T] [--restart CHECKPOINT] [--summary FILE.json]\n"
    "             [--list-keys]\n"
    "  without --case: the quick built-in Case E (NLR 7301, M = 0.768, initial AoA 0.05 deg, alpha_0 = 0.75 deg)\n"
    "  on a coarse 65 x 33 grid to t = 50 (about 2.5 pitch swings, about 6 minutes on 2 threads; not a converged LCO);\n"
    "  --full: the same case on the 193 x 97 grid until the LCO has converged (hours);\n"
    "  --out overrides output.directory; --t-end overrides stop.t_end (physical time in c/U_inf, > 0);\n"
    "  --restart continues from a checkpoint.bin of the same case;\n"
    "  --list-keys prints the case-file keys (docs/cases.md).";

int run(int argc, char** argv) {
  const ex::CommandLine cl(argc, argv, {"case", "out", "restart", "t-end"}, {"list-keys", "full"}, usage);
  if (cl.has("help")) return fmt::print("{}\n", usage), 0;
  if (cl.has("list-keys")) return fmt::print("{}", ex::lco2d_key_table()), 0;
  if (cl.has("case") && cl.has("full")) throw std::invalid_argument("--full is the built-in full case: not with --case");
  ex::Lco2dConfig cfg = cl.has("case")  ? ex::load_lco2d_case(*cl.value("case"))
                        : cl.has("full") ? ex::default_lco2d_config()
                                         : ex::quick_lco2d_config();
  if (cl.has("out")) cfg.directory = *cl.value("out");
  if (cl.has("t-end")) cfg.t_end = cl.real_or("t-end", cfg.t_end, 1e-12, 1e12);

  ex::LcoHooks hooks;
  hooks.stop = ex::install_stop_on_sigint();
  hooks.message = [](const std::string& s) {
    fmt::print("{}\n", s);
    std::fflush(stdout);
  };
  hooks.progress = [](const ex::LcoProgress& p) {
    fmt::print("step {:7d}  t {:9.3f}  h {:+.4f} mm  alpha {:+.4f} deg  cl {:+.5f}  cm {:+.5f}  inner {:3d}  "
               "{:.2f} s/step  {:.0f} min to {}  | {}\n",
               p.step, p.t, p.h_mm, p.alpha_deg, p.cl, p.cm, p.inner, p.seconds_per_step, p.eta_seconds / 60, p.eta_to,
               p.lco);
    std::fflush(stdout);
  };
  fmt::print("case: {} ({})\n", cfg.label, cfg.source);
  if (cfg.source == "<built-in quick case>")
    fmt::print("note: the quick case runs Case E on a coarse {} x {} grid to t = {} only (a demonstration, not the "
               "converged LCO of the paper's Table 3); --full runs the 193 x 97 grid to a converged LCO\n",
               cfg.airfoil.ni, cfg.airfoil.nj, cfg.t_end);
  const ex::Lco2dResult r = ex::run_lco2d(cfg, hooks, cl.string_or("restart", ""));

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
  if (const auto s = cl.value("summary")) {
    hilde::io::Summary sum;
    ex::add_lco2d_summary(sum, cfg, r);
    sum.write(*s);
    fmt::print("wrote {}\n", *s);
  }
  return r.stop == "non_physical" ? 1 : 0;
}
}  // namespace

int main(int argc, char** argv) { return ex::guarded_main("lco2d", run, argc, argv); }
