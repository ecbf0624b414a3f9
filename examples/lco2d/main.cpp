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

  const ex::LcoHooks hooks = ex::console_lco_hooks();
  fmt::print("case: {} ({})\n", cfg.label, cfg.source);
  if (cfg.source == "<built-in quick case>")
    fmt::print("note: the quick case runs Case E on a coarse {} x {} grid to t = {} only (a demonstration, not the "
               "converged LCO of the paper's Table 3); --full runs the 193 x 97 grid to a converged LCO\n",
               cfg.airfoil.ni, cfg.airfoil.nj, cfg.t_end);
  const ex::Lco2dResult r = ex::run_lco2d(cfg, hooks, cl.string_or("restart", ""));

  ex::print_lco_result(r);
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
