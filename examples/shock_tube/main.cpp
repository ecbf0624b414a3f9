// shock_tube: Sod's problem with three schemes on a sequence of grids (L1 density error against
// the exact Riemann solution, observed order) and the Shu-Osher problem (L1 density difference
// against a fine-grid solution of the same scheme). Prints tables; optionally writes a flat JSON
// summary and CSV profiles for docs/plots/plot_shock_tube.py.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "hilde/io/summary.hpp"
#include "shock_tube/shock_tube.hpp"

namespace st = hilde::examples::shock_tube;

namespace {
constexpr const char* usage =
    "usage: shock_tube [--grids 100,200,400,800] [--cfl 0.5] [--shu-osher-cells 200,400]\n"
    "                  [--shu-osher-reference 3200] [--no-shu-osher] [--csv-dir DIR] [--summary FILE.json]";

void write_sod_csv(const std::string& dir, const st::SodResult& r) {
  const std::string path = fmt::format("{}/sod_{}_n{}.csv", dir, st::key(r.scheme), r.n_cells);
  st::write_csv(path, {"x", "rho", "u", "p", "rho_exact", "u_exact", "p_exact"},
                {&r.profile.x, &r.profile.rho, &r.profile.u, &r.profile.p, &r.exact.rho, &r.exact.u, &r.exact.p});
}

void write_sod_exact_csv(const std::string& dir) {
  const auto exact = st::sod_exact();
  const int n = 2001;
  std::vector<double> x(n), rho(n), u(n), p(n);
  for (int i = 0; i < n; ++i) {
    x[static_cast<std::size_t>(i)] = static_cast<double>(i) / (n - 1);
    const auto w = exact.at(x[static_cast<std::size_t>(i)], 0.2, 0.5);
    rho[static_cast<std::size_t>(i)] = w.rho;
    u[static_cast<std::size_t>(i)] = w.u;
    p[static_cast<std::size_t>(i)] = w.p;
  }
  st::write_csv(dir + "/sod_exact.csv", {"x", "rho", "u", "p"}, {&x, &rho, &u, &p});
}

int run(int argc, char** argv) {
  const hilde::examples::CommandLine cl(argc, argv,
                                        {"grids", "cfl", "csv-dir", "shu-osher-cells", "shu-osher-reference"},
                                        {"no-shu-osher"}, usage);
  if (cl.has("help")) {
    fmt::print("{}\n", usage);
    return 0;
  }
  const std::vector<long> grids = cl.integers_or("grids", {100, 200, 400, 800}, 4, 1000000);
  const double cfl = cl.real_or("cfl", 0.5, 1e-3, 1.0);
  const std::vector<long> so_cells = cl.integers_or("shu-osher-cells", {200, 400}, 4, 1000000);
  const long so_ref = cl.integer_or("shu-osher-reference", 3200, 8, 10000000);
  const bool do_shu_osher = !cl.has("no-shu-osher");
  const std::string csv_dir = cl.string_or("csv-dir", "");
  for (const long n : so_cells)
    if (do_shu_osher && (so_ref <= n || so_ref % n != 0))
      throw std::invalid_argument(fmt::format("option --shu-osher-reference: {} must be a multiple of "
                                              "every --shu-osher-cells value ({}) and larger than it", so_ref, n));
  if (!csv_dir.empty()) std::filesystem::create_directories(csv_dir);

  hilde::io::Summary summary;
  summary.set("cfl", cfl);
  summary.set("sod_t_end", 0.2);

  const auto exact = st::sod_exact();
  fmt::print("Sod shock tube, t = 0.2, CFL {}, transmissive ends; exact p* = {:.6f}, u* = {:.6f}\n", cfl,
             exact.star().p, exact.star().u);
  fmt::print("L1(rho) = (1/N) sum |rho_i - exact cell average|; order from consecutive grids\n\n");
  fmt::print("{:<22} | {:>6} | {:>6} | {:>12} | {:>8}\n", "scheme", "N", "steps", "L1(rho)", "order");
  fmt::print("{:-<22}-+-{:->6}-+-{:->6}-+-{:->12}-+-{:->8}\n", "", "", "", "", "");
  for (const auto scheme : st::all_schemes) {
    double prev_err = 0;
    long prev_n = 0;
    for (const long n : grids) {
      const auto r = st::run_sod(scheme, n, cfl);
      std::string order = "-";
      if (prev_n > 0 && n != prev_n) {
        const double q = st::observed_order(prev_err, r.l1_rho, prev_n, n);
        order = fmt::format("{:.3f}", q);
        summary.set(fmt::format("sod_{}_n{}_order", st::key(scheme), n), q);
      }
      fmt::print("{:<22} | {:>6} | {:>6} | {:>12.5e} | {:>8}\n", st::label(scheme), n, r.steps, r.l1_rho, order);
      summary.set(fmt::format("sod_{}_n{}_l1_rho", st::key(scheme), n), r.l1_rho);
      summary.set(fmt::format("sod_{}_n{}_steps", st::key(scheme), n), r.steps);
      if (!csv_dir.empty()) write_sod_csv(csv_dir, r);
      prev_err = r.l1_rho;
      prev_n = n;
    }
  }
  if (!csv_dir.empty()) write_sod_exact_csv(csv_dir);

  if (do_shu_osher) {
    // One fine reference (WENO5 + LDE); the required comparison is WENO5 + LDE against it, the other
    // schemes on the same coarse grid show what the lower dissipation buys.
    const auto ref_scheme = st::Scheme::weno5_lde;
    const auto reference = st::shu_osher_reference(ref_scheme, so_ref, cfl);
    fmt::print("\nShu-Osher, t = 1.8, CFL {}: L1(rho) = (1/N) sum |rho_i - reference|, reference = {} on {} cells\n",
               cfl, st::label(ref_scheme), so_ref);
    fmt::print("({} steps) averaged onto the N coarse cells\n\n", reference.steps);
    fmt::print("{:<22} | {:>6} | {:>6} | {:>12}\n", "scheme", "N", "steps", "L1(rho)");
    fmt::print("{:-<22}-+-{:->6}-+-{:->6}-+-{:->12}\n", "", "", "", "");
    summary.set(fmt::format("shu_osher_{}_n{}_steps", st::key(ref_scheme), so_ref), reference.steps);
    for (const auto scheme : st::all_schemes) {
      for (const long n : so_cells) {
        const auto r = st::run_shu_osher(scheme, n, reference, ref_scheme, cfl);
        fmt::print("{:<22} | {:>6} | {:>6} | {:>12.5e}\n", st::label(scheme), n, r.steps, r.l1_rho);
        summary.set(fmt::format("shu_osher_{}_n{}_l1_rho_vs_n{}", st::key(scheme), n, so_ref), r.l1_rho);
        summary.set(fmt::format("shu_osher_{}_n{}_steps", st::key(scheme), n), r.steps);
        if (!csv_dir.empty())
          st::write_csv(fmt::format("{}/shu_osher_{}_n{}.csv", csv_dir, st::key(scheme), n),
                        {"x", "rho", "u", "p", "rho_reference"},
                        {&r.profile.x, &r.profile.rho, &r.profile.u, &r.profile.p, &r.reference_on_coarse.rho});
      }
    }
    if (!csv_dir.empty()) {
      const auto& f = reference.profile;
      st::write_csv(fmt::format("{}/shu_osher_{}_n{}.csv", csv_dir, st::key(ref_scheme), so_ref),
                    {"x", "rho", "u", "p"}, {&f.x, &f.rho, &f.u, &f.p});
    }
  }

  if (const auto path = cl.value("summary")) {
    summary.write(*path);
    fmt::print("\nsummary written to {}\n", *path);
  }
  if (!csv_dir.empty()) fmt::print("profiles written to {}/\n", csv_dir);
  return 0;
}
}  // namespace

int main(int argc, char** argv) { return hilde::examples::guarded_main("shock_tube", run, argc, argv); }
