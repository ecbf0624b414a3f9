// The lco2d driver through its facade, on a coarse NLR 7301 grid (65 x 33 nodes): a run of 2N steps
// and a run of N steps + restart from its checkpoint + N steps give identical histories and
// identical final checkpoints (bit for bit), on 1 and on 2 OpenMP threads alike (the inner-iteration
// options: test_lco2d_inner.cpp); a stop request (Ctrl-C) ends the run after the
// current step with a checkpoint that continues exactly too; a non-physical inner iterate retakes
// the step at a lower pseudo CFL; a steady start keeps the steady loads and its checkpoint
// continues without it; a damaged or foreign checkpoint is refused; the shipped case files load;
// bad case files name the key; docs/cases.md holds the driver's key table; the plot scripts' history
// reader (docs/plots/lco_history.py) reads the driver's history and refuses broken ones;
// stop.lco_reference = "plunge" delimits the cycles by h.
#include <catch2/catch.hpp>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#if defined(HILDE_USE_OPENMP) && defined(_OPENMP)
#include <omp.h>
#endif

#include "hilde/io/case_error.hpp"
#include "lco2d/lco2d.hpp"
#include "support/airfoils.hpp"
#include "support/driver_files.hpp"
#include "support/lco2d_runs.hpp"

using namespace hilde;
namespace ex = hilde::examples;
using namespace hilde::test_support::lco2d_runs;
using hilde::test_support::slurp;

TEST_CASE("lco2d: N steps + restart + N steps == 2N steps, bit for bit", "[regression][lco2d]") {
  const auto whole = ex::run_lco2d(tiny_case("whole", 0.4));
  REQUIRE(whole.stop == "t_end");
  REQUIRE(whole.steps == 8);
  const auto first = ex::run_lco2d(tiny_case("split", 0.2));
  REQUIRE(first.steps == 4);
  const auto split_ck = (scratch() / "split" / "checkpoint.bin").string();
  const auto second = ex::run_lco2d(tiny_case("split", 0.4), {}, split_ck);
  REQUIRE(second.steps == 8);
  const std::string h_whole = slurp(scratch() / "whole" / "history.csv");
  const std::string h_split = slurp(scratch() / "split" / "history.csv");
  CHECK(h_whole == h_split);
  CHECK(slurp(scratch() / "whole" / "checkpoint.bin") == slurp(split_ck));
  // the airfoil did move: the check above compares a real motion
  CHECK(h_whole.size() > 8 * 60);
  CHECK(whole.inner_total > 8);
}

TEST_CASE("lco2d: the forced start-up (startup.steps) follows its pitch, releases the structure, restarts exactly",
          "[regression][lco2d]") {
  // 3 forced steps (h = 0, alpha = alpha_0 + 1 deg sin(0.2 t)), then the 2-DOF structure from that
  // pose; the split run stops at the release (its checkpoint holds the forced phase at its end)
  const std::string forced = "[startup]\nsteps = 3\n";
  std::vector<std::string> said;
  ex::LcoHooks hooks;
  hooks.message = [&](const std::string& m) { said.push_back(m); };
  const auto whole = ex::run_lco2d(tiny_case("fs_whole", 0.3, forced), hooks);
  REQUIRE(whole.steps == 6);
  const auto rows = history_rows(scratch() / "fs_whole" / "history.csv");  // step,t,h,h_mm,alpha_deg,...
  REQUIRE(rows.size() == 6);
  const Real alpha0 = tiny_case("fs_alpha0", 0.3).alpha0_deg;
  for (std::size_t k = 0; k < 3; ++k) {
    CAPTURE(k);
    CHECK(rows[k][2] == 0);
    CHECK(std::abs(rows[k][4] - (alpha0 + std::sin(0.2 * rows[k][1]))) < 1e-9);
  }
  for (std::size_t k = 3; k < 6; ++k) CHECK(rows[k][2] != 0);  // released: the loads move it
  CHECK(std::abs(rows[3][4] - (alpha0 + std::sin(0.2 * rows[3][1]))) > 1e-6);
  int releases = 0;
  for (const auto& m : said) releases += m.find("step 3: forced start-up over, structure released") != std::string::npos;
  CHECK(releases == 1);

  (void)ex::run_lco2d(tiny_case("fs_split", 0.15, forced));
  const auto ck = (scratch() / "fs_split" / "checkpoint.bin").string();
  const auto second = ex::run_lco2d(tiny_case("fs_split", 0.3, forced), {}, ck);
  REQUIRE(second.steps == 6);
  CHECK(slurp(scratch() / "fs_whole" / "history.csv") == slurp(scratch() / "fs_split" / "history.csv"));
  CHECK(slurp(scratch() / "fs_whole" / "checkpoint.bin") == slurp(ck));
}

TEST_CASE("lco2d: laminar flow (flow.model = \"laminar\") runs the coupled loop and restarts exactly",
          "[regression][lco2d]") {
  const std::string laminar = "[flow]\nmodel = \"laminar\"\nreynolds = 2.0e4\n";
  const auto whole = ex::run_lco2d(tiny_case("lam_whole", 0.3, laminar));
  REQUIRE(whole.stop == "t_end");
  REQUIRE(whole.steps == 6);
  (void)ex::run_lco2d(tiny_case("lam_split", 0.15, laminar));
  const auto ck = (scratch() / "lam_split" / "checkpoint.bin").string();
  (void)ex::run_lco2d(tiny_case("lam_split", 0.3, laminar), {}, ck);
  const std::string h = slurp(scratch() / "lam_whole" / "history.csv");
  CHECK(h == slurp(scratch() / "lam_split" / "history.csv"));
  CHECK(slurp(scratch() / "lam_whole" / "checkpoint.bin") == slurp(ck));
  // the state has no SA variable: the checkpoint is not the RANS case's and the fields lack nu_tilde
  auto sa = tiny_case("lam_sa", 0.3, "[flow]\nreynolds = 2.0e4\n");
  CHECK_THROWS_WITH(ex::run_lco2d(sa, {}, ck), Catch::Contains("written for another case"));
  const auto sa_run = ex::run_lco2d(tiny_case("lam_sa", 0.3, "[flow]\nreynolds = 2.0e4\n"));
  CHECK(slurp(scratch() / "lam_sa" / "history.csv") != h);  // the laminar run did not solve RANS
  CHECK(sa_run.steps == 6);
}

TEST_CASE("lco2d: the quasi-steady far-field vortex (flow.vortex_correction) restarts exactly and changes the run",
          "[regression][lco2d]") {
  const std::string vortex = "[flow]\nvortex_correction = true\n";
  // with the steady start: the vortex of the steady state enters the checkpoint of step 0
  const std::string steady = "[startup]\nfield = \"steady\"\nsteady_max_iterations = 60\n";
  const auto whole = ex::run_lco2d(tiny_case("vx_whole", 0.3, vortex + steady));
  REQUIRE(whole.steps == 6);
  (void)ex::run_lco2d(tiny_case("vx_split", 0.15, vortex + steady));
  const auto ck = (scratch() / "vx_split" / "checkpoint.bin").string();
  (void)ex::run_lco2d(tiny_case("vx_split", 0.3, vortex + steady), {}, ck);
  const std::string h = slurp(scratch() / "vx_whole" / "history.csv");
  CHECK(h == slurp(scratch() / "vx_split" / "history.csv"));
  CHECK(slurp(scratch() / "vx_whole" / "checkpoint.bin") == slurp(ck));
  const auto plain = ex::run_lco2d(tiny_case("vx_plain", 0.3, steady));
  CHECK(slurp(scratch() / "vx_plain" / "history.csv") != h);
  CHECK(whole.steady_cl != plain.steady_cl);  // the steady start's lift moves with its far field
  // a plain checkpoint is not this case's
  CHECK_THROWS_WITH(ex::run_lco2d(tiny_case("vx_other", 0.3, vortex + steady), {},
                                  (scratch() / "vx_plain" / "checkpoint.bin").string()),
                    Catch::Contains("written for another case"));
  CHECK_THROWS_WITH(ex::load_lco2d_case(write_case("vx_bad.toml", "[flow]\nmach = 1.2\nvortex_correction = true\n")),
                    Catch::Contains("subsonic"));
}

TEST_CASE("lco2d: the same run on 1 and 2 OpenMP threads, bit for bit", "[regression][lco2d]") {
#if defined(HILDE_USE_OPENMP) && defined(_OPENMP)
  // the tiny case has 2 blocks: with 2 threads they are iterated side by side (their line
  // Gauss-Seidel sweeps exchange dQ through the halo only, so no result may change)
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto one = ex::run_lco2d(tiny_case("threads1", 0.2));
  omp_set_num_threads(2);
  const auto two = ex::run_lco2d(tiny_case("threads2", 0.2));
  omp_set_num_threads(before);
  REQUIRE(one.steps == 4);
  REQUIRE(two.steps == 4);
  CHECK(slurp(scratch() / "threads1" / "history.csv") == slurp(scratch() / "threads2" / "history.csv"));
  CHECK(slurp(scratch() / "threads1" / "checkpoint.bin") == slurp(scratch() / "threads2" / "checkpoint.bin"));
#else
  WARN("built without OpenMP: one thread only, nothing to compare");
#endif
}

TEST_CASE("lco2d: a free-stream angle of attack is its incidence added to alpha_0 and the pitch",
          "[regression][lco2d]") {
  // flow.aoa_deg = x rotates the airfoil by x on top of alpha, the springs see alpha alone: the
  // same equations as alpha_0 + x and an initial pitch + x without it (to round-off: alpha - alpha_0
  // is formed from other numbers). Columns: step,t,h,h_mm,alpha_deg,cl,cd,cm
  auto with_aoa = tiny_case("aoa_free_stream", 0.2);
  with_aoa.aoa_deg = 0.5;
  auto shifted = tiny_case("aoa_shifted", 0.2);
  shifted.alpha0_deg += 0.5;
  shifted.initial_pitch_deg += 0.5;
  REQUIRE(ex::run_lco2d(with_aoa).steps == 4);
  REQUIRE(ex::run_lco2d(shifted).steps == 4);
  const auto a = history_rows(scratch() / "aoa_free_stream" / "history.csv");
  const auto b = history_rows(scratch() / "aoa_shifted" / "history.csv");
  REQUIRE(a.size() == 4);
  REQUIRE(b.size() == 4);
  for (std::size_t k = 0; k < a.size(); ++k) {
    INFO("step " << k + 1);
    CHECK(std::abs(a[k][2] - b[k][2]) < 1e-9 * std::abs(b[k][2]) + 1e-14);  // h
    CHECK(std::abs(a[k][4] + 0.5 - b[k][4]) < 1e-9);                        // alpha + aoa
    CHECK(std::abs(a[k][5] - b[k][5]) < 1e-8);                              // c_l
    CHECK(std::abs(a[k][7] - b[k][7]) < 1e-8);                              // c_m
  }
  // and the incidence does something: without it the loads differ
  auto none = tiny_case("aoa_none", 0.2);
  REQUIRE(ex::run_lco2d(none).steps == 4);
  const auto c = history_rows(scratch() / "aoa_none" / "history.csv");
  CHECK(std::abs(c[3][5] - a[3][5]) > 1e-3);
}

TEST_CASE("lco2d: a stop request leaves a checkpoint that continues exactly", "[regression][lco2d]") {
  const auto whole = ex::run_lco2d(tiny_case("whole2", 0.3));
  REQUIRE(whole.steps == 6);
  volatile std::sig_atomic_t stop = 0;
  ex::LcoHooks hooks;
  hooks.stop = &stop;
  Index seen = 0;
  bool eta_ok = true;
  hooks.progress = [&](const ex::LcoProgress& p) {
    seen = p.step;
    // no LCO and no wall limit: the time to go is to t_end (6 steps) at the measured rate
    eta_ok = eta_ok && p.eta_to == "t_end" &&
             std::abs(p.eta_seconds - p.seconds_per_step * static_cast<double>(6 - p.step)) <=
                 1e-12 * (1.0 + p.eta_seconds);
    if (p.step == 2) stop = 1;  // as the SIGINT handler would
  };
  auto c = tiny_case("stopped", 0.3);
  c.every = 1;
  const auto cut = ex::run_lco2d(c, hooks);
  CHECK(cut.stop == "interrupted");
  CHECK(cut.steps == 2);
  CHECK(seen == 2);
  CHECK(eta_ok);
  const auto ck = (scratch() / "stopped" / "checkpoint.bin").string();
  const auto rest = ex::run_lco2d(tiny_case("stopped", 0.3), {}, ck);
  CHECK(rest.steps == 6);
  CHECK(slurp(scratch() / "whole2" / "history.csv") == slurp(scratch() / "stopped" / "history.csv"));
  // the continued run reports the inner-iteration figures of the whole record, as the uninterrupted one
  // (max_inner = 8 caps the steps of this case: the capped count is a real comparison)
  REQUIRE(whole.inner_capped > 0);
  CHECK(rest.inner_total == whole.inner_total);
  CHECK(rest.inner_max == whole.inner_max);
  CHECK(rest.inner_capped == whole.inner_capped);
}

TEST_CASE("lco2d: a non-physical inner iterate retakes the step at a lower pseudo CFL", "[regression][lco2d]") {
  // with the default pseudo CFL (1000 after a 6-iteration ramp) the first step of this case
  // (dt = 0.05 on the coarse grid) goes non-physical near the leading edge in inner iteration 5
  auto c = tiny_case("retry", 0.1);
  c.cfl = 1000;
  c.cfl_ramp = 6;
  std::vector<std::string> lines;
  ex::LcoHooks hooks;
  hooks.message = [&](const std::string& m) { lines.push_back(m); };
  const auto r = ex::run_lco2d(c, hooks);
  CHECK(r.stop == "t_end");
  CHECK(r.steps == 2);
  CHECK(r.retried_steps >= 1);
  bool warned = false;
  for (const auto& m : lines) warned = warned || m.find("taking the step again with pseudo CFL") != std::string::npos;
  CHECK(warned);
}

TEST_CASE("lco2d: the steady start begins the physical time from a converged steady state", "[regression][lco2d]") {
  // a rigid airfoil: after a converged steady start the physical steps keep the steady loads; from
  // the uniform start they do not (the impulsive start)
  auto rigid = [](const std::string& out, bool steady, Real t_end) {
    auto c = tiny_case(out, t_end);
    c.structure = ex::StructureKind::rigid;
    c.initial_pitch_deg = 0.5;
    c.steady_start = steady;
    c.steady_drop_orders = 6;
    c.checkpoint_every = 0;
    return c;
  };
  const auto u = ex::run_lco2d(rigid("st_uniform", false, 0.1));
  const auto a = ex::run_lco2d(rigid("st_whole", true, 0.2));
  REQUIRE(a.stop == "t_end");
  CHECK(a.steady_drop >= 6.0);
  CHECK(a.steady_iterations > 100);
  CHECK(a.steady_cl > 0.2);  // the NLR 7301 at 0.5 deg, M = 0.768 (0.25 at 0 deg on this grid)
  CHECK(u.steady_iterations == 0);
  auto first_cl = [](const std::filesystem::path& history) {
    std::istringstream in(slurp(history));
    std::string line;
    std::getline(in, line);  // header
    std::getline(in, line);  // step 1: step,t,h,h_mm,alpha_deg,cl,...
    std::istringstream row(line);
    std::string cell;
    for (int k = 0; k < 6; ++k) std::getline(row, cell, ',');
    return std::stod(cell);
  };
  const Real cl_steady_run = first_cl(scratch() / "st_whole" / "history.csv");
  const Real cl_uniform_run = first_cl(scratch() / "st_uniform" / "history.csv");
  CHECK(std::abs(cl_steady_run - a.steady_cl) < 1e-3);
  CHECK(std::abs(cl_uniform_run - a.steady_cl) > 0.05);
  // the checkpoint at step 0 holds the steady field: a restart does not iterate it again
  const auto b1 = ex::run_lco2d(rigid("st_split", true, 0.1));
  REQUIRE(b1.steps == 2);
  const auto b2 = ex::run_lco2d(rigid("st_split", true, 0.2), {}, (scratch() / "st_split" / "checkpoint.bin").string());
  CHECK(b2.steady_iterations == 0);
  CHECK(slurp(scratch() / "st_split" / "history.csv") == slurp(scratch() / "st_whole" / "history.csv"));
  // a case with another steady start does not continue from it
  auto other = rigid("st_other", true, 0.2);
  other.steady_drop_orders = 7;
  CHECK_THROWS_WITH(ex::run_lco2d(other, {}, (scratch() / "st_split" / "checkpoint.bin").string()),
                    Catch::Contains("written for another case"));
}

TEST_CASE("lco2d: foreign and damaged checkpoints are refused", "[regression][lco2d]") {
  (void)ex::run_lco2d(tiny_case("ck", 0.1));
  const auto ck = scratch() / "ck" / "checkpoint.bin";
  // another case (another time step) must not continue from it
  auto other = tiny_case("ck_other", 0.2);
  other.dt = 0.04;
  CHECK_THROWS_WITH(ex::run_lco2d(other, {}, ck.string()), Catch::Contains("written for another case"));
  // a truncated file
  const std::string bytes = slurp(ck);
  const auto cut = scratch() / "ck" / "cut.bin";
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  CHECK_THROWS_WITH(ex::run_lco2d(tiny_case("ck_cut", 0.2), {}, cut.string()), Catch::Contains("truncated"));
  CHECK_THROWS_WITH(ex::run_lco2d(tiny_case("ck_none", 0.2), {}, (scratch() / "nope.bin").string()),
                    Catch::Contains("cannot open the checkpoint"));
}

TEST_CASE("lco2d: the shipped case files load and say what their comments say", "[regression][lco2d][case]") {
  const auto dir = std::filesystem::path(__FILE__).parent_path() / ".." / ".." / "examples" / "lco2d" / "cases";
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".toml") continue;
    INFO(e.path().filename().string());
    CHECK_NOTHROW((void)ex::load_lco2d_case(e.path().string()));
    ++n;
  }
  CHECK(n >= 6);
  const auto e = ex::load_lco2d_case((dir / "case_e.toml").string());
  const auto fast = ex::load_lco2d_case((dir / "case_e_dt04.toml").string());
  CHECK(e.dt == 0.01);  // the paper's step
  CHECK(fast.dt == 0.04);
  CHECK(fast.alpha0_deg == e.alpha0_deg);
  CHECK(fast.initial_pitch_deg == e.initial_pitch_deg);
  CHECK(fast.airfoil.ni == e.airfoil.ni);
  CHECK(fast.airfoil.nj == e.airfoil.nj);
  CHECK(fast.airfoil.mach == e.airfoil.mach);
  CHECK(fast.full_coupling == e.full_coupling);

  // the built-in main case (lco2d without --case, the README's main job) is case_e_193_fast.toml:
  // case_e_193_h60.toml with the fast inner iteration
  const auto m = ex::main_lco2d_config();
  const auto file = ex::load_lco2d_case((dir / "case_e_193_fast.toml").string());
  const auto h60 = ex::load_lco2d_case((dir / "case_e_193_h60.toml").string());
  for (const auto* c : {&file, &h60}) {
    CHECK(m.airfoil.ni == c->airfoil.ni);
    CHECK(m.airfoil.nj == c->airfoil.nj);
    CHECK(m.airfoil.mach == c->airfoil.mach);
    CHECK(m.airfoil.flow_reynolds == c->airfoil.flow_reynolds);
    CHECK(m.alpha0_deg == c->alpha0_deg);
    CHECK(m.initial_pitch_deg == c->initial_pitch_deg);
    CHECK(m.initial_h == c->initial_h);
    CHECK(m.steady_start == c->steady_start);
    CHECK(m.dt == c->dt);
    CHECK(m.t_end == c->t_end);
    CHECK(m.lco_tolerance == c->lco_tolerance);
    CHECK(m.lco_cycles == c->lco_cycles);
    CHECK(m.lco_reference_plunge == c->lco_reference_plunge);
    CHECK(m.checkpoint_every == c->checkpoint_every);
  }
  CHECK(m.steady_start);
  CHECK(m.initial_h == 0.02);
  CHECK(m.loads_tolerance == file.loads_tolerance);
  CHECK(m.extrapolate == file.extrapolate);
  CHECK(m.lhs_refactor == file.lhs_refactor);
  CHECK(m.lhs_single == file.lhs_single);
  CHECK(m.drop_orders == file.drop_orders);
  CHECK(m.max_inner == file.max_inner);
  CHECK((m.loads_tolerance == 1e-8 && m.extrapolate && m.lhs_refactor && m.lhs_single));
  CHECK(h60.loads_tolerance == 0);
  CHECK(!h60.extrapolate);
}

TEST_CASE("lco2d: bad case files name the key", "[regression][lco2d][case]") {
  auto error_of = [](const std::string& text) -> io::CaseError {
    try {
      (void)ex::load_lco2d_case(write_case("bad.toml", text));
    } catch (const io::CaseError& e) {
      return e;
    }
    FAIL("no CaseError for:\n" << text);
    throw std::logic_error("unreachable");
  };
  CHECK(error_of("[structure]\nmu = -3\n").key() == "structure.mu");
  CHECK(error_of("[structure]\nmodel = \"rigid\"\nalpha0_deg = 1\n").key() == "structure.alpha0_deg");
  CHECK(error_of("[time]\nmax_inner = 5\nmin_inner = 6\n").key() == "time.min_inner");
  CHECK(error_of("[stop]\nlco_cycle = 3\n").key() == "stop.lco_cycle");  // unknown key (typo)
  CHECK(error_of("[structure]\nx_alpha = 0.5\n").key() == "structure.x_alpha");
  CHECK(error_of("[motion]\nomega = 0.3\n").key() == "motion.omega");  // not with the 2-DOF structure
  CHECK(error_of("[startup]\nsteady_cfl = 20\n").key() == "startup.steady_cfl");  // not with the uniform start
  CHECK(error_of("[startup]\nfield = \"converged\"\n").key() == "startup.field");
  // the renamed key says what it became
  const auto renamed = error_of("[structure]\ninitial_aoa_deg = 0.05\n");
  CHECK(renamed.key() == "structure.initial_aoa_deg");
  CHECK_THAT(renamed.what(), Catch::Contains("flow.aoa_deg") && Catch::Contains("structure.initial_pitch_deg"));
  CHECK(error_of("[time]\nlhs_every = 3\ncache_lines = false\n").key() == "time.lhs_every");
  CHECK(error_of("[time]\nlhs_every = 0\n").key() == "time.lhs_every");
  CHECK(error_of("[time]\nlhs_single = true\ncache_lines = false\n").key() == "time.lhs_single");
  CHECK(error_of("[structure]\ncoupling = \"loose\"\n[time]\nloads_tolerance = 1e-7\n").key() ==
        "time.loads_tolerance");
}

TEST_CASE("lco2d: docs/cases.md holds the driver's key table", "[regression][lco2d][case]") {
  const auto doc = std::filesystem::path(__FILE__).parent_path() / ".." / ".." / "docs" / "cases.md";
  const std::string text = slurp(doc);
  const std::string table = ex::lco2d_key_table();
  INFO("regenerate the table with: lco2d --list-keys\n" << table);
  CHECK(text.find(table) != std::string::npos);
}

TEST_CASE("lco2d: the plot scripts' history reader accepts the driver's history and refuses broken ones",
          "[regression][lco2d][plots]") {
  // docs/plots/lco_history.py is the one reader of history.csv behind plot_lco.py (which the driver
  // runs), plot_compare.py, plot_modes.py and plot_forced.py: its header must be the driver's
  REQUIRE(std::filesystem::exists("/usr/bin/python3"));
  auto c = tiny_case("py_history", 0.15);
  c.checkpoint_every = 0;
  const auto r = ex::run_lco2d(c);
  REQUIRE(r.steps == 3);
  const auto plots = std::filesystem::path(__FILE__).parent_path() / ".." / ".." / "docs" / "plots";
  const auto out = scratch() / "py_history.out";
  auto read = [&](const std::filesystem::path& history) {
    const std::string cmd = "/usr/bin/python3 -c \"import sys; sys.path.insert(0, sys.argv[1]); import lco_history; "
                            "d = lco_history.read(sys.argv[2], 'test'); print(len(d['t']), d['step'][-1])\" '" +
                            plots.string() + "' '" + history.string() + "' > '" + out.string() + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    return std::make_pair(rc, slurp(out));
  };
  const auto history = scratch() / "py_history" / "history.csv";
  const auto good = read(history);
  INFO(good.second);
  CHECK(good.first == 0);
  CHECK(good.second == "3 3.0\n");
  const std::string text = slurp(history);
  CHECK(text.rfind(std::string(ex::lco_history_header) + "\n", 0) == 0);
  // the last row appended twice (a restart gone wrong): refused, naming the line
  const auto last = text.substr(text.rfind('\n', text.size() - 2) + 1);
  const auto twice = scratch() / "py_history_twice.csv";
  std::ofstream(twice, std::ios::binary) << text << last;
  const auto bad = read(twice);
  CHECK(bad.first != 0);
  CHECK_THAT(bad.second, Catch::Contains("py_history_twice.csv:5:") && Catch::Contains("does not increase"));
  // another header: refused
  const auto renamed = scratch() / "py_history_renamed.csv";
  std::ofstream(renamed, std::ios::binary) << "step,time" << text.substr(text.find(",h,"));
  const auto other = read(renamed);
  CHECK(other.first != 0);
  CHECK_THAT(other.second, Catch::Contains("py_history_renamed.csv:1: expected the lco2d history header"));
}

TEST_CASE("lco2d: stop.lco_reference chooses the signal that delimits the cycles", "[regression][lco2d][case]") {
  // a prescribed pure plunge: alpha is constant, so the pitch reference finds no cycle, while the
  // plunge reference finds the motion's period
  auto plunge_run = [](const std::string& out, const std::string& reference) {
    const std::string text = "[geometry]\ncoordinates = \"" + test_support::nlr7301_path() +
                             "\"\n[grid]\nni = 65\nnj = 33\nblocks = [2, 1]\n[structure]\nmodel = \"prescribed\"\n"
                             "[motion]\nplunge_amplitude = 0.01\nomega = 2.0\n[time]\ndt = 0.05\nmax_inner = 4\n"
                             "cfl = 100\ncfl_ramp = 10\n[stop]\nt_end = 11.0\nlco_reference = \"" +
                             reference + "\"\n[output]\nevery = 0\ncheckpoint_every = 0\nplots = false\n";
    auto c = ex::load_lco2d_case(write_case("reference.toml", text));
    c.directory = (scratch() / out).string();
    return ex::run_lco2d(c);
  };
  const auto pitch = plunge_run("ref_pitch", "pitch");
  const auto plunge = plunge_run("ref_plunge", "plunge");
  REQUIRE(pitch.stop == "t_end");
  REQUIRE(plunge.stop == "t_end");
  CHECK(pitch.cycles.empty());
  REQUIRE(plunge.cycles.size() >= 2);
  const auto& last = plunge.cycles.back();
  CHECK(last.period == Approx(2 * 3.14159265358979 / 2.0).epsilon(0.02));
  CHECK(last.h_mm == Approx(0.01 * 300).epsilon(0.02));
  CHECK(last.alpha_deg < 1e-9);
  CHECK_THROWS_WITH(ex::load_lco2d_case(write_case("bad_ref.toml", "[stop]\nlco_reference = \"yaw\"\n")),
                    Catch::Contains("stop.lco_reference"));
}
