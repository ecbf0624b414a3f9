// Isentropic vortex grid study: WENO5+LDE, WENO5+Roe and MUSCL(vanLeer)+Roe on a sequence of
// grids, one period of Shu's vortex; prints L1/Linf density errors, observed orders and the
// comparison with MUSCL. Usage: isentropic_vortex [--grids 10,20,40,80,160] [--summary FILE.json]
// [--csv-dir DIR] [--schemes weno5_lde,muscl_roe] [--cfl 0.5] [--weno-epsilon 1e-2]
// [--half-width 10] [--periods 1] [--dt-coefficient C | --cfl-only]
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "common/cli.hpp"
#include "hilde/io/summary.hpp"
#include "isentropic_vortex/isentropic_vortex.hpp"

namespace ex = hilde::examples;

namespace {
std::vector<ex::VortexScheme> parse_schemes(const std::string& list) {
  std::vector<ex::VortexScheme> out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    bool found = false;
    for (auto s : ex::all_vortex_schemes)
      if (ex::vortex_scheme_key(s) == item) {
        out.push_back(s);
        found = true;
      }
    if (!found)
      throw std::invalid_argument("option --schemes: unknown scheme '" + item + "' (weno5_lde, weno5_roe, muscl_roe, weno5_lde_tc)");
  }
  return out;
}

int body(int argc, char** argv) {
  const ex::CommandLine cl(
      argc, argv, {"grids", "csv-dir", "schemes", "cfl", "weno-epsilon", "half-width", "periods", "dt-coefficient"},
      {"cfl-only"},
      "usage: isentropic_vortex [--grids 10,20,40,80,160] [--summary FILE] [--csv-dir DIR]\n"
      "       [--schemes weno5_lde,weno5_roe,muscl_roe,weno5_lde_tc] [--cfl 0.5] [--weno-epsilon 1e-2]\n"
      "       [--half-width 10] [--periods 1] [--dt-coefficient C | --cfl-only]\n"
      "dt = min(CFL step, C h^(5/3)); C defaults to the free-stream CFL step of the coarsest grid\n"
      "divided by its h^(5/3); --cfl-only drops the cap (dt ~ h, RK3 error ~ h^3).");
  if (cl.has("help")) {
    std::puts(cl.usage().c_str());
    return 0;
  }
  ex::VortexConfig cfg;
  cfg.cfl = cl.real_or("cfl", cfg.cfl, 1e-3, 2.0);
  cfg.weno_epsilon = cl.real_or("weno-epsilon", cfg.weno_epsilon, 1e-300, 1e10);
  cfg.half_width = cl.real_or("half-width", cfg.half_width, 1.0, 100.0);
  cfg.periods = static_cast<double>(cl.integer_or("periods", 1, 1, 100));
  if (cl.has("cfl-only") && cl.has("dt-coefficient"))
    throw std::invalid_argument("options --cfl-only and --dt-coefficient exclude each other");
  if (cl.has("cfl-only"))
    cfg.dt_coefficient = 0;  // no cap
  else if (cl.has("dt-coefficient"))
    cfg.dt_coefficient = cl.real_or("dt-coefficient", 1.0, 1e-6, 1e6);
  // otherwise -1: calibrated on the coarsest grid
  const auto csv_dir = cl.value("csv-dir");
  cfg.keep_fields = csv_dir.has_value();
  if (csv_dir && !std::filesystem::is_directory(*csv_dir))  // fail now, not after the study
    throw std::invalid_argument("option --csv-dir: '" + *csv_dir + "' is not a directory");
  std::vector<hilde::Index> grids;
  for (long n : cl.integers_or("grids", {10, 20, 40, 80, 160}, 4, 4096)) grids.push_back(n);
  const auto schemes = parse_schemes(cl.string_or("schemes", "weno5_lde,weno5_roe,muscl_roe"));

  const auto study = ex::run_vortex_study(schemes, grids, cfg, [](const ex::VortexRun& r) {
    std::fprintf(stderr, "  %-20s n = %4td: L1 = %.4e, Linf = %.4e, %td steps, %.1f s\n",
                 ex::vortex_scheme_label(r.scheme).c_str(), r.n, r.l1_rho, r.linf_rho, r.steps, r.seconds);
  });
  std::fputs(ex::format_vortex_study(study, ex::VortexScheme::muscl_roe).c_str(), stdout);
  if (csv_dir) ex::write_vortex_csv(*csv_dir, study);
  if (const auto path = cl.value("summary")) {
    hilde::io::Summary summary;
    ex::add_vortex_summary(summary, study, ex::VortexScheme::muscl_roe);
    summary.write(*path);
  }
  return 0;
}
}  // namespace

int main(int argc, char** argv) { return ex::guarded_main("isentropic_vortex", body, argc, argv); }
