// The lco3d driver through its facade (issue 19): the 3D coupled run on the NLR 7301 section's
// 65 x 33 grid extruded over 4 span cells (periodic) follows lco2d's motion step by step (a
// spanwise-uniform flow; the 3D inner iterations converge to the same 4 orders), restarts exactly
// (N + N steps == 2N, history and checkpoint bit for bit), refuses another span's or lco2d's
// checkpoint, and its case errors name the key; docs/cases.md holds its key table.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hilde/io/case_error.hpp"
#include "lco2d/lco2d.hpp"
#include "lco2d/lib/lco_run_impl.hpp"
#include "lco3d/lco3d.hpp"
#include "support/airfoils.hpp"
#include "support/driver_files.hpp"

using namespace hilde;
namespace ex = hilde::examples;

namespace {

std::filesystem::path scratch() { return test_support::scratch_folder("hilde_lco3d_tests"); }

using test_support::slurp;

std::string write_case(const std::string& name, const std::string& text) {
  return test_support::write_text(scratch(), name, text);
}

/// lco2d's tiny test case (coarse grid, large step, loose inner tolerance) as lco2d and lco3d text.
/// max_inner: 8 for a fast run that still moves the airfoil; 50 (lco2d's default) converges every
/// step to the 4 orders.
std::string tiny_text(Real t_end, const std::string& extra = "", int max_inner = 8) {
  return "[geometry]\ncoordinates = \"" + test_support::nlr7301_path() +
         "\"\n[grid]\nni = 65\nnj = 33\nblocks = [2, 1]\n" + extra +
         "[structure]\ninitial_pitch_deg = 1.0\n[time]\ndt = 0.05\nmax_inner = " + std::to_string(max_inner) +
         "\ncfl = 100\ncfl_ramp = 10\n[stop]\nt_end = " + std::to_string(t_end) +
         "\n[output]\nevery = 0\ncheckpoint_every = 3\nplots = false\n";
}

ex::Lco3dConfig tiny3d(const std::string& out, Real t_end, const std::string& span = "nk = 5\nspan = 0.5\nspan_blocks = 1\n",
                       int max_inner = 8) {
  auto c = ex::load_lco3d_case(write_case("tiny3d_" + out + ".toml", tiny_text(t_end, span, max_inner)));
  c.base.directory = (scratch() / out).string();
  return c;
}

struct Row {
  Real h = 0, alpha = 0, cl = 0, cm = 0;
  int inner = 0;
};
std::vector<Row> rows_of(const std::filesystem::path& history) {
  std::ifstream f(history);
  std::string line;
  std::getline(f, line);  // header: step,t,h,h_mm,alpha_deg,cl,cd,cm,inner,...
  std::vector<Row> out;
  while (std::getline(f, line)) {
    std::vector<std::string> v;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) v.push_back(x);
    REQUIRE(v.size() >= 9);
    out.push_back({std::stod(v[2]), std::stod(v[4]), std::stod(v[5]), std::stod(v[7]), std::stoi(v[8])});
  }
  return out;
}

}  // namespace

TEST_CASE("lco3d: a spanwise-uniform run follows lco2d's motion step by step", "[regression][lco3d][3d]") {
  auto c2 = ex::load_lco2d_case(write_case("tiny2d_same.toml", tiny_text(0.4, "", 50)));
  c2.directory = (scratch() / "same2d").string();
  const auto r2 = ex::run_lco2d(c2);
  const auto r3 = ex::run_lco3d(tiny3d("same3d", 0.4, "nk = 5\nspan = 0.5\nspan_blocks = 1\n", 50), {}, "");
  REQUIRE(r2.steps == 8);
  REQUIRE(r3.steps == 8);
  CHECK(r3.cells == 4 * r2.cells);
  const auto a = rows_of(scratch() / "same2d" / "history.csv"), b = rows_of(scratch() / "same3d" / "history.csv");
  REQUIRE(a.size() == 8);
  REQUIRE(b.size() == 8);
  Real dh = 0, da = 0, dcl = 0, dcm = 0, hmax = 0, amax = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    dh = std::max(dh, std::abs(a[k].h - b[k].h));
    da = std::max(da, std::abs(a[k].alpha - b[k].alpha));
    dcl = std::max(dcl, std::abs(a[k].cl - b[k].cl));
    dcm = std::max(dcm, std::abs(a[k].cm - b[k].cm));
    hmax = std::max(hmax, std::abs(a[k].h));
    amax = std::max(amax, std::abs(a[k].alpha - a[0].alpha));
  }
  INFO("largest differences 3D - 2D: h " << dh << " (of " << hmax << "), alpha " << da << " deg (moved " << amax
                                          << "), cl " << dcl << ", cm " << dcm);
  // both converge every step to the 4 orders of the L2 criterion; within a step the iterates differ
  // by what the 3D left-hand side's coupling of the span planes changes (measured 2026-12-22:
  // h 6.9e-11 of 4.2e-7, alpha 4.9e-8 deg of a 6.2e-3 deg motion, cl 3.0e-6, cm 1.2e-6)
  CHECK(hmax > 1e-7);    // the airfoil moved
  CHECK(amax > 1e-3);
  CHECK(dh < 1e-3 * hmax);
  CHECK(da < 1e-6);
  CHECK(dcl < 3e-5);
  CHECK(dcm < 1e-5);
}

TEST_CASE("lco3d: N steps + restart + N steps == 2N steps, bit for bit; foreign checkpoints refused",
          "[regression][lco3d][3d]") {
  const auto whole = ex::run_lco3d(tiny3d("whole", 0.3), {}, "");
  REQUIRE(whole.steps == 6);
  (void)ex::run_lco3d(tiny3d("split", 0.15), {}, "");
  const auto ck = (scratch() / "split" / "checkpoint.bin").string();
  const auto second = ex::run_lco3d(tiny3d("split", 0.3), {}, ck);
  REQUIRE(second.steps == 6);
  CHECK(slurp(scratch() / "whole" / "history.csv") == slurp(scratch() / "split" / "history.csv"));
  CHECK(slurp(scratch() / "whole" / "checkpoint.bin") == slurp(ck));
  // another span is another case
  CHECK_THROWS_WITH(ex::run_lco3d(tiny3d("other", 0.3, "nk = 5\nspan = 0.6\nspan_blocks = 1\n"), {}, ck),
                    Catch::Contains("written for another case"));
  // an lco2d checkpoint is not an lco3d one
  auto c2 = ex::load_lco2d_case(write_case("tiny2d_ck.toml", tiny_text(0.1)));
  c2.directory = (scratch() / "ck2d").string();
  (void)ex::run_lco2d(c2);
  CHECK_THROWS_WITH(ex::run_lco3d(tiny3d("from2d", 0.3), {}, (scratch() / "ck2d" / "checkpoint.bin").string()),
                    Catch::Contains("not an lco3d checkpoint"));
}

TEST_CASE("lco3d: a start from an lco2d checkpoint extruded over the span continues its motion",
          "[regression][lco3d][3d]") {
  // lco2d to t = 0.2, then on to 0.4 in 2D and, from the same checkpoint, in 3D
  auto c2 = ex::load_lco2d_case(write_case("tiny2d_from.toml", tiny_text(0.2, "", 50)));
  c2.directory = (scratch() / "from2d").string();
  REQUIRE(ex::run_lco2d(c2).steps == 4);
  const auto ck2 = (scratch() / "from2d" / "checkpoint.bin").string();
  auto c2b = ex::load_lco2d_case(write_case("tiny2d_from_b.toml", tiny_text(0.4, "", 50)));
  c2b.directory = (scratch() / "from2d").string();
  REQUIRE(ex::run_lco2d(c2b, {}, ck2).steps == 8);
  const auto a = rows_of(scratch() / "from2d" / "history.csv");
  auto run3 = [&](const std::string& out, Real amplitude) {
    auto c3 = tiny3d(out, 0.4, "nk = 5\nspan = 0.5\nspan_blocks = 1\n", 50);
    c3.from_2d = ck2;
    c3.span_perturbation = amplitude;
    const auto r = ex::run_lco3d(c3, {}, "");
    REQUIRE(r.steps == 8);
    return rows_of(scratch() / out / "history.csv");
  };
  // the checkpoint was overwritten by the 2D continuation: write the t = 0.2 one again
  REQUIRE(ex::run_lco2d(c2).steps == 4);
  const auto b = run3("from2d_3d", 0.0), p = run3("from2d_3d_w", 1e-3);
  REQUIRE(a.size() == 8);
  REQUIRE(b.size() == 8);
  Real dh = 0, da = 0, dcl = 0, dp = 0;
  for (std::size_t k = 0; k < 8; ++k) {
    if (k < 4) {  // the history of the 2D run goes on unchanged
      CHECK(b[k].h == a[k].h);
      CHECK(b[k].cl == a[k].cl);
    }
    dh = std::max(dh, std::abs(a[k].h - b[k].h));
    da = std::max(da, std::abs(a[k].alpha - b[k].alpha));
    dcl = std::max(dcl, std::abs(a[k].cl - b[k].cl));
    dp = std::max(dp, std::abs(p[k].cl - b[k].cl));
  }
  INFO("3D from the 2D checkpoint against 2D: h " << dh << ", alpha " << da << " deg, cl " << dcl
                                                  << "; with w = 1e-3 U sin(2 pi z / span): cl moves by " << dp);
  // measured 2026-12-22: h 2.1e-14, alpha 1e-11 deg, c_l 1.6e-9 (the steps after the start differ only
  // by the 3D inner iterations); the w mode moves c_l by 5.7e-9 over the 4 steps
  CHECK(dh < 1e-12);
  CHECK(da < 1e-9);
  CHECK(dcl < 1e-7);
  CHECK(dp > 0);      // the spanwise velocity is there
  CHECK(dp < 1e-6);   // and small: a zero-mean spanwise mode
  // a checkpoint of another section case is refused
  auto other = ex::load_lco3d_case(
      write_case("tiny3d_from2d_other.toml", "[flow]\nmach = 0.7\n" + tiny_text(0.4, "nk = 5\nspan = 0.5\nspan_blocks = 1\n", 50)));
  other.base.directory = (scratch() / "from2d_other").string();
  other.from_2d = ck2;
  CHECK_THROWS_WITH(ex::run_lco3d(other, {}, ""), Catch::Contains("written for another section case"));
}

TEST_CASE("lco3d: DDES runs the coupled loop and restarts exactly; SA and DDES checkpoints refuse each other",
          "[regression][lco3d][3d][des]") {
  const std::string ddes = "nk = 5\nspan = 0.5\nspan_blocks = 1\n[turbulence]\nmodel = \"ddes\"\n";
  const auto whole = ex::run_lco3d(tiny3d("ddes_whole", 0.2, ddes), {}, "");
  REQUIRE(whole.steps == 4);
  (void)ex::run_lco3d(tiny3d("ddes_split", 0.1, ddes), {}, "");
  const auto ck = (scratch() / "ddes_split" / "checkpoint.bin").string();
  (void)ex::run_lco3d(tiny3d("ddes_split", 0.2, ddes), {}, ck);
  CHECK(slurp(scratch() / "ddes_whole" / "history.csv") == slurp(scratch() / "ddes_split" / "history.csv"));
  CHECK_THROWS_WITH(ex::run_lco3d(tiny3d("ddes_as_sa", 0.2), {}, ck), Catch::Contains("written for another case"));
}

TEST_CASE("lco3d: the RANS/LES switch goes into VTK's cell order", "[regression][lco3d][des]") {
  // a 2 x 3 x 4 block whose switch values number the cells in the solver's order (last axis fastest)
  std::vector<solver::BlockField<3>> state;
  state.emplace_back(std::array<Index, 3>{2, 3, 4}, 0, 6);
  std::vector<std::vector<Real>> sw(1);
  for (int c = 0; c < 24; ++c) sw[0].insert(sw[0].end(), {Real(c), Real(100 + c)});
  std::vector<std::vector<io::VtkArray>> fields(1);
  ex::lco2d_detail::add_des_switch<3>(fields, state, sw);
  REQUIRE(fields[0].size() == 2);
  CHECK(fields[0][0].name == "des_les");
  CHECK(fields[0][1].name == "des_fd");
  // VTK: the first axis fastest
  for (Index k = 0, at = 0; k < 4; ++k)
    for (Index j = 0; j < 3; ++j)
      for (Index i = 0; i < 2; ++i, ++at) {
        CHECK(fields[0][0].values[std::size_t(at)] == Real((i * 3 + j) * 4 + k));
        CHECK(fields[0][1].values[std::size_t(at)] == Real(100 + (i * 3 + j) * 4 + k));
      }
}

TEST_CASE("lco3d: case errors name the key", "[regression][lco3d][case]") {
  auto error_of = [](const std::string& span) -> io::CaseError {
    try {
      (void)ex::load_lco3d_case(write_case("bad3d.toml", tiny_text(0.1, span)));
    } catch (const io::CaseError& e) {
      return e;
    }
    FAIL("no case error for: " << span);
    throw;
  };
  CHECK(error_of("nk = 1\n").key() == "grid.nk");
  CHECK(error_of("span = 0.0\n").key() == "grid.span");
  CHECK(error_of("nk = 9\nspan_blocks = 3\n").key() == "grid.span_blocks");
  CHECK_THAT(std::string(error_of("nk = 9\nspan_blocks = 3\n").what()), Catch::Contains("8 cells do not make 3 blocks"));
  CHECK(error_of("span_boundary = \"open\"\n").key() == "grid.span_boundary");
  CHECK(error_of("spam = 1\n").key() == "grid.spam");
  CHECK(error_of("[turbulence]\nmodel = \"les\"\n").key() == "turbulence.model");
  CHECK(error_of("[turbulence]\nc_des = 0.0\n").key() == "turbulence.c_des");
  try {
    (void)ex::load_lco3d_case(write_case("bad3d_vx.toml", "[flow]\nvortex_correction = true\n" + tiny_text(0.1)));
    FAIL("flow.vortex_correction accepted");
  } catch (const io::CaseError& e) {
    CHECK(e.key() == "flow.vortex_correction");
  }
  try {
    (void)ex::load_lco3d_case(write_case("bad3d_lam.toml", "[flow]\nmodel = \"laminar\"\n" + tiny_text(0.1)));
    FAIL("flow.model = laminar accepted");
  } catch (const io::CaseError& e) {
    CHECK(e.key() == "flow.model");
  }
}

TEST_CASE("lco3d: docs/cases.md holds the driver's key table", "[regression][lco3d][case]") {
  const auto doc = std::filesystem::path(__FILE__).parent_path() / ".." / ".." / "docs" / "cases.md";
  const std::string text = slurp(doc);
  // lco2d's rows are in lco2d's table, the span's and lco3d's output.directory in lco3d's section:
  // every row of the driver's table is in the file
  const std::string table = ex::lco3d_key_table();
  std::stringstream rows(table);
  int n = 0;
  for (std::string row; std::getline(rows, row); ++n) {
    INFO("a row of lco3d --list-keys not in docs/cases.md:\n" << row);
    CHECK(text.find(row + "\n") != std::string::npos);
  }
  CHECK(n > 80);
}
