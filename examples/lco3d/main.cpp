// lco3d: TOML case file -> the aeroelastic limit cycle of an elastically mounted wing section on
// a 3D O-H grid (the section's O-grid extruded in span; 3D RANS with SA, dual time, the 2-DOF
// structure fully coupled; issue 19): the same outputs as lco2d (history.csv, cycles.csv, the LCO
// analysis, plots, VTK snapshots over one cycle, checkpoints, --summary JSON with lco2d's keys and
// the span's). Without --case: a quick coarse 3D Case E; --full: the paper's 193 x 97 x 33 grid.
#include <fmt/format.h>

#include "common/cli.hpp"
#include "hilde/io/summary.hpp"
#include "lco3d/lco3d.hpp"

namespace ex = hilde::examples;

namespace {
constexpr const char* usage =
    "usage: lco3d [--case FILE.toml | --full] [--out DIR] [--t-end T] [--restart CHECKPOINT] [--summary FILE.json]\n"
    "             [--list-keys]\n"
    "  without --case: the quick built-in Case E in 3D (NLR 7301, M = 0.768, SA) on a coarse 65 x 33 x 5 O-H grid\n"
    "  (span 3.33 c, periodic) to t = 12 (a demonstration of the 3D path, not a limit cycle);\n"
    "  --full: Case E on the paper's 193 x 97 x 33 grid in 24 blocks until the LCO has converged (days);\n"
    "  --out overrides output.directory; --t-end overrides stop.t_end (physical time in c/U_inf, > 0);\n"
    "  --restart continues from a checkpoint.bin of the same case;\n"
    "  --list-keys prints the case-file keys (lco2d's and grid.span, grid.nk, grid.span_blocks, grid.span_boundary).";

int run(int argc, char** argv) {
  const ex::CommandLine cl(argc, argv, {"case", "out", "restart", "t-end"}, {"list-keys", "full"}, usage);
  if (cl.has("help")) return fmt::print("{}\n", usage), 0;
  if (cl.has("list-keys")) return fmt::print("{}", ex::lco3d_key_table()), 0;
  if (cl.has("case") && cl.has("full")) throw std::invalid_argument("--full is the built-in full case: not with --case");
  ex::Lco3dConfig cfg = cl.has("case")  ? ex::load_lco3d_case(*cl.value("case"))
                        : cl.has("full") ? ex::full_lco3d_config()
                                         : ex::quick_lco3d_config();
  if (cl.has("out")) cfg.base.directory = *cl.value("out");
  if (cl.has("t-end")) cfg.base.t_end = cl.real_or("t-end", cfg.base.t_end, 1e-12, 1e12);

  const ex::LcoHooks hooks = ex::console_lco_hooks();
  fmt::print("case: {} ({})\n", cfg.base.label, cfg.base.source);
  if (cfg.base.source == "<built-in quick case>")
    fmt::print("note: the quick case runs Case E on a coarse {} x {} x {} grid to t = {} only (the 3D path at work, "
               "not a limit cycle); --full runs the paper's grid\n",
               cfg.base.airfoil.ni, cfg.base.airfoil.nj, cfg.span.nodes, cfg.base.t_end);
  const ex::Lco2dResult r = ex::run_lco3d(cfg, hooks, cl.string_or("restart", ""));
  ex::print_lco_result(r);
  if (const auto s = cl.value("summary")) {
    hilde::io::Summary sum;
    ex::add_lco3d_summary(sum, cfg, r);
    sum.write(*s);
    fmt::print("wrote {}\n", *s);
  }
  return r.stop == "non_physical" ? 1 : 0;
}
}  // namespace

int main(int argc, char** argv) { return ex::guarded_main("lco3d", run, argc, argv); }
