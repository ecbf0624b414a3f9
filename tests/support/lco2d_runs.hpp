// Shared pieces of the lco2d driver tests (tests/regression/test_lco2d.cpp, test_lco2d_inner.cpp):
// their scratch folder, case files written into it, the tiny coupled case, a history as numbers.
#pragma once

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "lco2d/lco2d.hpp"
#include "support/airfoils.hpp"
#include "support/driver_files.hpp"

namespace hilde::test_support::lco2d_runs {

inline std::filesystem::path scratch() { return test_support::scratch_folder("hilde_lco2d_tests"); }

inline std::string write_case(const std::string& name, const std::string& text) {
  return test_support::write_text(scratch(), name, text);
}

/// Case E's structure on a coarse grid, a large time step (so a few steps move the airfoil) with
/// pseudo CFL 100 (the default 1000 fails in the impulsive start at this dt on this grid), loose
/// inner tolerance: a fast run that still exercises flow, structure, coupling and grid motion.
inline examples::Lco2dConfig tiny_case(const std::string& out, Real t_end, const std::string& flow = "") {
  const std::string text = flow + "[geometry]\ncoordinates = \"" + test_support::nlr7301_path() +
                           "\"\n[grid]\nni = 65\nnj = 33\nblocks = [2, 1]\n[structure]\ninitial_pitch_deg = 1.0\n"
                           "[time]\ndt = 0.05\nmax_inner = 8\ncfl = 100\ncfl_ramp = 10\n[stop]\nt_end = " +
                           std::to_string(t_end) + "\n[output]\nevery = 0\ncheckpoint_every = 3\nplots = false\n";
  // one case file per run: CTest runs the test cases side by side
  auto c = examples::load_lco2d_case(write_case("tiny_" + out + ".toml", text));
  c.directory = (scratch() / out).string();
  return c;
}

/// The rows of a history.csv as numbers (header skipped).
inline std::vector<std::vector<Real>> history_rows(const std::filesystem::path& p) {
  std::istringstream in(test_support::slurp(p));
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<Real>> rows;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string cell;
    rows.emplace_back();
    while (std::getline(row, cell, ',')) rows.back().push_back(std::stod(cell));
  }
  return rows;
}

}  // namespace hilde::test_support::lco2d_runs
