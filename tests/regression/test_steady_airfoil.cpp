// The steady_airfoil driver through its facade: a coarse NLR 7301 case (65 x 33 nodes, M = 0.5,
// alpha = 2 deg) runs a few hundred iterations with the residual falling and a positive lift of
// the right size; its outputs are written and parse (the fields with Debian's python3-vtk9
// through tests/support/read_vts.py); keeping the line systems (solver.cache_lines) gives the same
// residual history bit for bit; bad case files name the key and the line; the key table in
// docs/cases.md is the driver's own.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "hilde/io/case_error.hpp"
#include "hilde/io/summary.hpp"
#include "steady_airfoil/steady_airfoil.hpp"
#include "support/airfoils.hpp"
#include "support/driver_files.hpp"

using namespace hilde;
namespace ex = hilde::examples;

namespace {

std::filesystem::path scratch() { return test_support::scratch_folder("hilde_steady_airfoil_tests"); }

std::string write_case(const std::string& name, const std::string& text) {
  return test_support::write_text(scratch(), name, text);
}

std::string coarse_case(const std::string& out, const std::string& scheme_lines,
                        const std::string& solver_lines = "method = \"explicit\"\nmax_iterations = 400\n") {
  return "[geometry]\ncoordinates = \"" + test_support::nlr7301_path() +
         "\"\n[grid]\nni = 65\nnj = 33\nblocks = [4, 2]\n[flow]\nmach = 0.5\nalpha_deg = 2.0\n" +
         // the figures these tests recorded are of the plain far field (the vortex: its own test)
         "vortex_correction = false\n[scheme]\n" +
         scheme_lines + "[solver]\n" + solver_lines + "[output]\nevery = 0\n" +
         (out.empty() ? std::string() : "directory = \"" + out + "\"\n");
}

std::vector<std::vector<double>> read_csv(const std::string& path, std::string& header) {
  std::ifstream f(path);
  REQUIRE(f.good());
  std::getline(f, header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(f, line);) {
    std::vector<double> row;
    std::istringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) {
      std::size_t used = 0;
      row.push_back(std::stod(cell, &used));
      REQUIRE(used == cell.size());
    }
    rows.push_back(row);
  }
  return rows;
}

std::string run_reader(const std::string& file, int& status) {
  const std::string script =
      (std::filesystem::path(__FILE__).parent_path() / ".." / "support" / "read_vts.py").lexically_normal().string();
  REQUIRE(std::filesystem::exists(script));
  REQUIRE(std::filesystem::exists("/usr/bin/python3"));
  const std::string cmd = "/usr/bin/python3 '" + script + "' '" + file + "' 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  std::string text;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) text.append(buf, n);
  const int raw = pclose(p);
  status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return text;
}

/// The CaseError of loading `text`, which must throw one.
io::CaseError case_error(const std::string& name, const std::string& text) {
  const std::string path = write_case(name, text);
  try {
    (void)ex::load_steady_airfoil_case(path);
  } catch (const io::CaseError& e) {
    return e;
  }
  FAIL("no CaseError for " << name);
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("steady_airfoil: coarse NLR 7301 at M = 0.5, alpha = 2 deg through the facade", "[regression][airfoil]") {
  const std::string out = (scratch() / "coarse_out").string();
  std::filesystem::remove_all(out);
  // the paper's scheme with the explicit pseudo-time scheme (the driver's default is implicit)
  const auto cfg = ex::load_steady_airfoil_case(
      write_case("coarse.toml", coarse_case(out, "reconstruction = \"weno5\"\nflux = \"lde\"\n")));
  REQUIRE(cfg.scheme == ex::AirfoilScheme::weno5_lde);
  int reports = 0;
  ex::AirfoilHooks hooks;
  hooks.progress = [&](const ex::AirfoilProgress&) { ++reports; };
  const auto r = ex::run_steady_airfoil(cfg, hooks);
  INFO("stop " << ex::stop_reason_key(r.stop) << " (" << r.stop_detail << "), " << r.iterations << " iterations in "
               << r.wall_seconds << " s, residual " << r.first_residual << " -> " << r.last_residual << ", cl "
               << r.cl << ", cd " << r.cd << ", cm " << r.cm);
  CHECK(reports == 0);  // output.every = 0
  REQUIRE(r.stop == ex::StopReason::max_iterations);
  CHECK(r.iterations == 400);
  CHECK(r.cells == 64 * 32);
  CHECK(r.blocks == 8);
  CHECK(r.wall_seconds < 30);
  // a cambered 16.5 % section at 2 deg: lift of order one, a nose-down moment, still moving after
  // 400 explicit iterations (the converged inviscid value is near 0.7). Stored norms of the present
  // result (2026-12-25, the same with 1 and 2 threads): a change of the scheme or the driver shows.
  CHECK(r.drop_orders == Approx(1.4821160628282117).epsilon(1e-9));
  CHECK(r.cl == Approx(0.61557480179413337).epsilon(1e-9));
  CHECK(r.cd == Approx(-0.0060113330382972584).epsilon(1e-9));
  CHECK(r.cm == Approx(-0.079435344745453648).epsilon(1e-9));
  CHECK(std::abs(r.chord - 1.0) < 1e-5);  // the re-splined leading edge is not exactly the file's

  // surface.csv: x, y, cp, cf of the 64 wall faces (cf = 0: inviscid); history.csv: one row per iteration
  std::string header;
  const auto surf = read_csv(out + "/surface.csv", header);
  CHECK(header == "x,y,cp,cf");
  REQUIRE(surf.size() == 64);
  Real cp_min = 1e9, cp_max = -1e9;
  for (const auto& row : surf) {
    REQUIRE(row.size() == 4);
    CHECK(row[3] == 0.0);
    cp_min = std::min(cp_min, row[2]);
    cp_max = std::max(cp_max, row[2]);
  }
  CHECK(cp_max > 0.8);  // stagnation: cp = 1.064 at M = 0.5, smeared by the coarse grid
  CHECK(cp_max < 1.2);
  CHECK(cp_min < -0.5);
  const auto hist = read_csv(out + "/history.csv", header);
  CHECK(header == "iteration,residual,cl,cd,cm");
  REQUIRE(hist.size() == 400);
  CHECK(hist.back()[0] == 400);
  CHECK(hist.back()[2] == Approx(r.history.back().cl));

  // fields.vtm + 8 .vts blocks, read by VTK itself
  int status = -1;
  const std::string text = run_reader(out + "/fields.vtm", status);
  INFO("read_vts.py output:\n" << text);
  if (status == 3) FAIL("python3-vtk9 is not installed: apt-get install python3-vtk9");
  REQUIRE(status == 0);
  CHECK(text.find("blocks 8") != std::string::npos);
  for (const char* name : {" density", " velocity", " pressure", " Mach", " cp"}) CHECK(text.find(name) != std::string::npos);
  std::size_t cells = 0;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("cells ", 0) == 0) cells += std::stoul(line.substr(6));
  CHECK(cells == 64 * 32);

  // --summary keys
  io::Summary s;
  ex::add_steady_airfoil_summary(s, cfg, r);
  const std::string json = s.to_json();
  for (const char* key : {"\"cl\"", "\"cd\"", "\"cm\"", "\"iterations\"", "\"residual_drop_orders\"", "\"stop_reason\"",
                          "\"wall_seconds\"", "\"cells\""})
    CHECK(json.find(key) != std::string::npos);
}

TEST_CASE("steady_airfoil: the implicit scheme converges the coarse case far faster", "[regression][airfoil][implicit]") {
  // the driver's defaults: WENO5 + LDE, implicit Euler with line Gauss-Seidel, CFL ramp 1 -> 100
  auto cfg = ex::load_steady_airfoil_case(write_case("implicit.toml", coarse_case("", "", "max_iterations = 400\n")));
  REQUIRE(cfg.implicit);
  REQUIRE(cfg.scheme == ex::AirfoilScheme::weno5_lde);
  cfg.directory.clear();
  const auto r = ex::run_steady_airfoil(cfg);
  INFO(r.stop_detail << ", drop " << r.drop_orders << " orders in " << r.iterations << " iterations, cl " << r.cl
                     << ", cm " << r.cm);
  CHECK(r.iterations == 400);
  // in 400 iterations the explicit scheme gets 1.5 orders (test above) with c_l still at 0.62;
  // the implicit one (Roe-type LHS) 5.21 orders, c_l 0.7054, c_m -0.1059 (Rusanov-type LHS: 4.29
  // orders, c_l 0.7014). Stored norms of the present result (2026-12-25).
  CHECK(r.drop_orders == Approx(5.2060959671343969).epsilon(1e-9));
  CHECK(r.cl == Approx(0.70540193319833189).epsilon(1e-9));
  CHECK(r.cd == Approx(0.0046951174633739524).epsilon(1e-9));
  CHECK(r.cm == Approx(-0.10594360969948381).epsilon(1e-9));
}

TEST_CASE("steady_airfoil: RANS mode (SA, no-slip wall) on the coarse case", "[regression][airfoil][turbulence]") {
  // Re = 1e5 keeps the y+ = 1 wall spacing of the 65 x 33 grid sane; 300 implicit iterations
  std::string text = coarse_case("", "", "max_iterations = 300\ncfl = 50.0\n");
  const std::string flow = "[flow]\n";
  text.insert(text.find(flow) + flow.size(), "model = \"sa\"\nreynolds = 1e5\n");
  auto cfg = ex::load_steady_airfoil_case(write_case("rans.toml", text));
  REQUIRE(cfg.rans());
  REQUIRE(cfg.y_plus == 1.0);
  cfg.directory.clear();
  const auto r = ex::run_steady_airfoil(cfg);
  INFO(r.stop_detail << ", drop " << r.drop_orders << ", cl " << r.cl << ", cd " << r.cd << ", y+ max " << r.y_plus_max
                     << " mean " << r.y_plus_mean);
  CHECK(r.stop == ex::StopReason::max_iterations);
  // 5.59 orders with the Roe-type LHS (4.14 with the Rusanov-type one); viscous: less lift than the
  // inviscid 0.70 of this case, friction drag on top of the pressure drag; y+ near the grid's 1 at
  // flow.reynolds. Stored norms of the present result (2026-12-25).
  CHECK(r.drop_orders == Approx(5.5886771913035451).epsilon(1e-9));
  CHECK(r.cl == Approx(0.44821591250288717).epsilon(1e-9));
  CHECK(r.cd == Approx(0.025376226789576295).epsilon(1e-9));
  CHECK(r.cm == Approx(-0.057961390999119781).epsilon(1e-9));
  CHECK(r.y_plus_max == Approx(1.3209664640070211).epsilon(1e-9));
  int positive = 0;
  for (const auto& p : r.surface) positive += p[3] > 0;
  CHECK(positive > 40);  // attached flow over most of the 64 faces
}

TEST_CASE("steady_airfoil: the point-vortex far field makes the lift independent of the far-field distance",
          "[regression][airfoil][farfield]") {
  // the coarse implicit case (400 iterations, 5.2 orders) with its outer boundary 10 and 40 chords
  // out, with the vortex (the default: M < 1, far field >= 5 c) and without
  auto run = [&](Real farfield, const std::string& vortex) {
    std::string text = coarse_case("", "", "max_iterations = 400\n");
    text.replace(text.find("vortex_correction = false\n"), 26, vortex);
    text.replace(text.find("ni = 65"), 7, "ni = 65\nfarfield = " + std::to_string(farfield));
    auto cfg = ex::load_steady_airfoil_case(write_case("vortex.toml", text));
    cfg.directory.clear();
    return ex::run_steady_airfoil(cfg);
  };
  const auto on10 = run(10, ""), on40 = run(40, "");
  const auto off10 = run(10, "vortex_correction = false\n"), off40 = run(40, "vortex_correction = false\n");
  INFO("c_l with the vortex " << on10.cl << " (10 c), " << on40.cl << " (40 c); without " << off10.cl << ", "
                              << off40.cl << "; far field from the quarter chord " << on10.farfield_distance << ", "
                              << on40.farfield_distance << " c");
  REQUIRE(on10.vortex_correction);
  REQUIRE(on40.vortex_correction);
  REQUIRE_FALSE(off10.vortex_correction);
  CHECK(on10.farfield_distance > 10);
  CHECK(on10.farfield_distance < 11);
  // measured: with 0.72252 / 0.72308 (5.6e-4 apart), without 0.68943 / 0.71417 (0.0247 apart)
  CHECK(std::abs(on10.cl - on40.cl) < 1.5e-3);
  CHECK(std::abs(off10.cl - off40.cl) > 15 * std::abs(on10.cl - on40.cl));
  CHECK(on10.cl == Approx(0.7225).margin(1e-3));
  CHECK(on40.cl == Approx(0.7231).margin(1e-3));
  // the plain far field closer in loses lift; the vortex's lies above both plain ones
  CHECK(off10.cl < off40.cl);
  CHECK(on40.cl > off40.cl);
  CHECK(on10.drop_orders > 4.5);

  // a far field closer than 5 c: off when automatic (and said why), refused when asked for
  const auto close = run(3, "");
  CHECK_FALSE(close.vortex_correction);
  CHECK_THAT(close.vortex_detail, Catch::Contains("closer than"));
  CHECK_THROWS_WITH(run(3, "vortex_correction = true\n"), Catch::Contains("flow.vortex_correction = true cannot apply"));
  std::string sup = coarse_case("", "");
  sup.replace(sup.find("vortex_correction = false"), 25, "vortex_correction = true");
  sup.replace(sup.find("mach = 0.5"), 10, "mach = 1.2");
  CHECK_THROWS_WITH(ex::load_steady_airfoil_case(write_case("vortex_supersonic.toml", sup)),
                    Catch::Contains("subsonic free stream"));
}

TEST_CASE("steady_airfoil: laminar NACA 0012 at M = 0.5, Re = 5000 converges 8 orders, symmetric, separated",
          "[regression][airfoil][laminar]") {
  // the shipped case (examples/steady_airfoil/cases/naca0012_laminar.toml) on a coarser grid
  const auto dat = (std::filesystem::path(__FILE__).parent_path() / ".." / ".." / "examples" / "steady_airfoil" /
                    "cases" / "naca0012.dat")
                       .lexically_normal()
                       .string();
  const std::string text = "[geometry]\ncoordinates = \"" + dat +
                           "\"\n[grid]\nni = 129\nnj = 65\nfirst_spacing = 1e-3\nblocks = [4, 2]\n"
                           "[flow]\nmodel = \"laminar\"\nmach = 0.5\nalpha_deg = 0.0\nreynolds = 5000.0\n"
                           "[scheme]\nflux = \"roe\"\n[solver]\ncfl = 50.0\nmax_iterations = 2000\n"
                           "residual_drop_orders = 8\ncache_lines = true\n[output]\nevery = 0\n";
  auto cfg = ex::load_steady_airfoil_case(write_case("laminar.toml", text));
  REQUIRE(cfg.model == ex::FlowModel::laminar);
  REQUIRE(cfg.viscous());
  REQUIRE_FALSE(cfg.rans());
  cfg.directory.clear();
  const auto r = ex::run_steady_airfoil(cfg);
  // the first upper-surface face (downstream) where the wall shear turns negative
  Real x_sep = 2;
  std::vector<std::array<Real, 4>> upper;
  for (const auto& p : r.surface)
    if (p[1] > 0) upper.push_back(p);
  std::sort(upper.begin(), upper.end(), [](const auto& a, const auto& b) { return a[0] < b[0]; });
  for (std::size_t k = 1; k < upper.size(); ++k)
    if (upper[k - 1][3] > 0 && upper[k][3] <= 0) {
      x_sep = upper[k - 1][0] - upper[k - 1][3] * (upper[k][0] - upper[k - 1][0]) / (upper[k][3] - upper[k - 1][3]);
      break;
    }
  INFO(r.stop_detail << ", " << r.iterations << " iterations, drop " << r.drop_orders << ", cl " << r.cl << ", cd "
                     << r.cd << ", cm " << r.cm << ", separation at x/c " << x_sep);
  CHECK(r.stop == ex::StopReason::converged);
  CHECK(r.iterations < 1200);  // measured 874
  CHECK(std::abs(r.cl) < 1e-6);  // symmetric airfoil at zero incidence
  CHECK(std::abs(r.cm) < 1e-6);
  CHECK(r.cd == Approx(0.05799).epsilon(2e-3));  // stored norm of this grid (the shipped 193 x 97: 0.05804)
  CHECK(x_sep == Approx(0.879).margin(5e-3));  // trailing-edge separation (193 x 97: 0.876)
}

TEST_CASE("steady_airfoil: laminar vortex shedding behind a circular cylinder at Re = 100 (Strouhal number)",
          "[regression][airfoil][laminar][unsteady]") {
  // a circle of diameter 1 as a Selig contour (the "chord" is the diameter), M = 0.2, Re = 100 on a
  // coarse 97 x 49 O-grid (uniform surface intervals), 400 BDF2 steps of 0.3 D/U with 15 inner
  // iterations of 3 sweeps; the free stream at 5 deg to the grid's symmetry line breaks the symmetry
  // of the start so the wake sheds within the run (the circle has no preferred direction)
  std::string dat = "circle, diameter 1\n";
  for (int k = 0; k <= 256; ++k) {
    const Real t = 2 * 3.14159265358979323846 * k / 256;
    dat += std::to_string(0.5 + 0.5 * std::cos(t)) + " " + std::to_string(0.5 * std::sin(t)) + "\n";
  }
  const std::string circle = write_case("circle.dat", dat);
  const std::string text = "[geometry]\ncoordinates = \"" + circle +
                           "\"\n[grid]\nni = 97\nnj = 49\nfirst_spacing = 0.01\nfarfield = 20.0\n"
                           "le_spacing = 0.03\nte_spacing = 0.03\nblocks = [4, 2]\n"
                           "[flow]\nmodel = \"laminar\"\nmach = 0.2\nalpha_deg = 5.0\nreynolds = 100.0\n"
                           "[scheme]\nflux = \"roe\"\n[solver]\ncfl = 50.0\nmax_iterations = 100\n"
                           "stall_iterations = 0\ncache_lines = true\nsweeps = 3\n"
                           "[unsteady]\nsteps = 400\ndt = 0.3\nmax_inner = 15\ndrop_orders = 2\n"
                           "[output]\nevery = 0\n";
  auto cfg = ex::load_steady_airfoil_case(write_case("cylinder.toml", text));
  cfg.directory.clear();
  const auto r = ex::run_steady_airfoil(cfg);
  const auto& sh = r.shedding;
  INFO("St " << sh.strouhal << " (" << sh.status << ", " << sh.cycles << " cycles), c_l " << sh.cl_mean << " +- "
             << sh.cl_amplitude << ", c_d " << sh.cd_mean << " +- " << sh.cd_amplitude << "; chord " << r.chord);
  REQUIRE(r.unsteady_steps == 400);
  REQUIRE(r.unsteady_history.size() == 400);
  REQUIRE(sh.analysed);
  CHECK(r.chord == Approx(1.0).epsilon(1e-6));  // the diameter
  CHECK(sh.cycles >= 6);                         // measured 8 over the second half (t = 60-120)
  // Williamson (1988, Phys. Fluids 31, 2742): St = -3.3265/Re + 0.1816 + 1.6e-4 Re = 0.1643 at
  // Re = 100 (measured, incompressible). This coarse grid: 0.15878, 3.4 % low
  const Real st_williamson = -3.3265 / 100 + 0.1816 + 1.6e-4 * 100;
  CHECK(sh.strouhal == Approx(st_williamson).epsilon(0.06));
  CHECK(sh.strouhal == Approx(0.15878).epsilon(0.01));  // stored norm of this set-up
  CHECK(std::abs(sh.cl_mean) < 0.02);                    // measured -3e-5
  CHECK(sh.cl_amplitude == Approx(0.307).epsilon(0.05)); // measured 0.30717
  CHECK(sh.cd_mean == Approx(1.353).epsilon(0.01));      // measured 1.35335
  CHECK(sh.cd_amplitude > 0.005);                        // c_d at twice the frequency, measured 0.0117
  CHECK(sh.cd_amplitude < 0.03);
}

TEST_CASE("steady_airfoil: keeping the line systems (solver.cache_lines) changes nothing", "[regression][airfoil][implicit]") {
  // RANS, the Roe-type LHS, two sweeps (so the cache serves a backward and a second forward half sweep)
  auto run = [](bool cache) {
    std::string text = coarse_case("", "", "max_iterations = 40\ncfl = 50.0\nsweeps = 2\ncache_lines = " +
                                               std::string(cache ? "true" : "false") + "\n");
    const std::string flow = "[flow]\n";
    text.insert(text.find(flow) + flow.size(), "model = \"sa\"\nreynolds = 1e5\n");
    auto cfg = ex::load_steady_airfoil_case(write_case("cache.toml", text));
    REQUIRE(cfg.cache_lines == cache);
    cfg.directory.clear();
    return ex::run_steady_airfoil(cfg);
  };
  const auto off = run(false);
  const auto on = run(true);
  REQUIRE(off.iterations == 40);
  REQUIRE(on.iterations == 40);
  REQUIRE(on.history.size() == off.history.size());
  for (std::size_t k = 0; k < on.history.size(); ++k) {
    INFO("iteration " << k);
    CHECK(on.history[k].residual == off.history[k].residual);
  }
  CHECK(on.cl == off.cl);
  CHECK(on.cd == off.cd);
  CHECK(on.cm == off.cm);
  CHECK(off.last_residual < off.first_residual);
}

TEST_CASE("steady_airfoil: the other two solver configurations run the coarse case", "[regression][airfoil]") {
  for (const std::string scheme : {"reconstruction = \"weno5\"\nflux = \"roe\"\n", "reconstruction = \"muscl\"\nflux = \"roe\"\n"}) {
    auto cfg = ex::load_steady_airfoil_case(write_case("other.toml", coarse_case("", scheme)));
    cfg.directory.clear();  // write nothing
    cfg.max_iterations = 200;
    const auto r = ex::run_steady_airfoil(cfg);
    INFO(ex::airfoil_scheme_label(r.scheme) << ": " << r.stop_detail << ", drop " << r.drop_orders << ", cl " << r.cl);
    CHECK(r.stop == ex::StopReason::max_iterations);
    CHECK(r.drop_orders > 0.5);
    CHECK(r.cl > 0.2);
    CHECK(r.cl < 1.2);
    CHECK(r.files.empty());
  }
}

TEST_CASE("steady_airfoil: the stop flag ends the run after the current iteration", "[regression][airfoil]") {
  auto cfg = ex::load_steady_airfoil_case(write_case("stop.toml", coarse_case("", "")));
  cfg.directory.clear();
  volatile std::sig_atomic_t stop = 0;
  ex::AirfoilHooks hooks;
  hooks.stop = &stop;
  cfg.every = 1;
  hooks.progress = [&](const ex::AirfoilProgress& p) {
    if (p.iteration == 7) stop = 1;
  };
  const auto r = ex::run_steady_airfoil(cfg, hooks);
  CHECK(r.stop == ex::StopReason::interrupted);
  CHECK(r.iterations == 7);
  CHECK(r.surface.size() == 64);
}

TEST_CASE("steady_airfoil: bad case files name the key and the line", "[regression][airfoil][case]") {
  {
    const auto e = case_error("unknown.toml", "[flow]\nmach = 0.7\nmahc = 0.768\n");
    CHECK(e.key() == "flow.mahc");
    CHECK(e.line() == 3);
    CHECK(std::string(e.what()).find("flow.mach") != std::string::npos);  // the suggestion
  }
  {
    const auto e = case_error("range.toml", "# comment\n[flow]\nmach = 7\n");
    CHECK(e.key() == "flow.mach");
    CHECK(e.line() == 3);
    CHECK(std::string(e.what()).find("outside the allowed range") != std::string::npos);
  }
  {
    const auto e = case_error("type.toml", "[solver]\ncfl = 1.0\nmax_iterations = 100.0\n");
    CHECK(e.key() == "solver.max_iterations");
    CHECK(e.line() == 3);
  }
  {
    const auto e = case_error("cache.toml", "[solver]\nmethod = \"explicit\"\ncache_lines = true\n");
    CHECK(e.key() == "solver.cache_lines");
    CHECK(std::string(e.what()).find("implicit") != std::string::npos);
  }
  {
    const auto e = case_error("string.toml", "[flow]\nalpha_deg = \"2\"\n");
    CHECK(e.key() == "flow.alpha_deg");
    CHECK(e.line() == 2);
  }
  {
    const auto e = case_error("combo.toml", "[scheme]\nreconstruction = \"muscl\"\nflux = \"lde\"\n");
    CHECK(e.key() == "scheme.flux");
    CHECK(e.line() == 3);
  }
  {
    const auto e = case_error("both.toml", "[geometry]\ncoordinates = \"a.dat\"\ngrid_file = \"b.xyz\"\n");
    CHECK(e.key() == "geometry.grid_file");
    CHECK(e.line() == 3);
  }
  {
    const auto e = case_error("blocks.toml", "[grid]\nblocks = [8.5, 2]\n");
    CHECK(e.key() == "grid.blocks");
    CHECK(e.line() == 2);
  }
  {
    const auto e = case_error("gridkeys.toml", "[geometry]\ngrid_file = \"b.xyz\"\n[grid]\nni = 97\n");
    CHECK(e.key() == "grid.ni");
    CHECK(e.line() == 4);
  }
  // relative paths are resolved against the case file's folder
  const auto cfg = ex::load_steady_airfoil_case(write_case("rel.toml", "[geometry]\ncoordinates = \"foil.dat\"\n"));
  CHECK(std::filesystem::path(cfg.coordinates) == scratch() / "foil.dat");
}

TEST_CASE("steady_airfoil: docs/cases.md holds the driver's key table", "[regression][airfoil][case]") {
  const auto doc = std::filesystem::path(__FILE__).parent_path() / ".." / ".." / "docs" / "cases.md";
  std::ifstream f(doc);
  REQUIRE(f.good());
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string table = ex::steady_airfoil_key_table();
  INFO("regenerate the table with: steady_airfoil --list-keys\n" << table);
  CHECK(ss.str().find(table) != std::string::npos);
}
