// lco2d: TOML case file -> the aeroelastic limit cycle of an elastically mounted airfoil (2D RANS,
// dual time, fully coupled 2-DOF structure on a moving grid): history.csv, cycles.csv, the LCO
// analysis (printed and in --summary JSON), plots, field snapshots over one cycle, checkpoints.
// Without --case: the built-in main case, Case E on 193 x 97 from its steady start near the limit
// cycle to the converged LCO; --quick: a coarse, short demonstration; --full: the paper's dt from the
// uniform start (see --help). Ctrl-C stops after the current step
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
    "usage: lco2d [--case FILE.toml | --quick | --full] [--out DIR] [--t-end T] [--restart CHECKPOINT]\n"
    "             [--summary FILE.json] [--list-keys]\n"
    "  without --case: the built-in main case, the NLR 7301 LCO of the paper's Case E (M = 0.768, alpha_0 = 0.75 deg,\n"
    "  initial pitch 0.05 deg) on the 193 x 97 grid, dt = 0.04, from its steady start at h = 6 mm to the converged\n"
    "  limit cycle with the fast inner iteration (examples/lco2d/cases/case_e_193_fast.toml; about 12 minutes on 2\n"
    "  threads);\n"
    "  --quick: the same case on a coarse 65 x 33 grid to t = 50 from rest (a demonstration, about 5 minutes);\n"
    "  --full: the paper's protocol, dt = 0.01 from the uniform start on 193 x 97 until the LCO has converged (hours);\n"
    "  --out overrides output.directory; --t-end overrides stop.t_end (physical time in c/U_inf, > 0);\n"
    "  --restart continues from a checkpoint.bin of the same case;\n"
    "  --list-keys prints the case-file keys (docs/cases.md).";

int run(int argc, char** argv) {
  const ex::CommandLine cl(argc, argv, {"case", "out", "restart", "t-end"}, {"list-keys", "full", "quick"}, usage);
  if (cl.has("help")) return fmt::print("{}\n", usage), 0;
  if (cl.has("list-keys")) return fmt::print("{}", ex::lco2d_key_table()), 0;
  if (int(cl.has("case")) + int(cl.has("full")) + int(cl.has("quick")) > 1)
    throw std::invalid_argument("--case, --quick and --full each choose the case: give one of them");
  ex::Lco2dConfig cfg = cl.has("case")    ? ex::load_lco2d_case(*cl.value("case"))
                        : cl.has("full")  ? ex::default_lco2d_config()
                        : cl.has("quick") ? ex::quick_lco2d_config()
                                          : ex::main_lco2d_config();
  if (cl.has("out")) cfg.directory = *cl.value("out");
  if (cl.has("t-end")) cfg.t_end = cl.real_or("t-end", cfg.t_end, 1e-12, 1e12);

  const ex::LcoHooks hooks = ex::console_lco_hooks();
  fmt::print("case: {} ({})\n", cfg.label, cfg.source);
  if (cfg.source == "<built-in quick case>")
    fmt::print("note: the quick case runs Case E on a coarse {} x {} grid to t = {} only (a demonstration, not the "
               "converged LCO of the paper's Table 3); without --quick the 193 x 97 grid runs to a converged LCO\n",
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
