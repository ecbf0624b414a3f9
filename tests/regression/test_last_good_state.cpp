// A driver run that meets a non-physical state stops with the cell and time in the message and
// writes the last good state (issue 2, bad input): the shock-tube facade at an unstable CFL.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "hilde/solver/errors.hpp"
#include "shock_tube/shock_tube.hpp"

using namespace hilde;

TEST_CASE("a run that breaks down writes its last good state", "[regression][input]") {
  namespace ex = hilde::examples::shock_tube;
  const auto dir = std::filesystem::temp_directory_path() / "hilde_last_good_state";
  std::filesystem::create_directories(dir);
  const auto old = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  std::filesystem::remove("shock_tube_last_good_state.csv");
  bool thrown = false;
  try {
    // two streams leaving each other at Mach 15: the exact solution has a vacuum in the middle,
    // which no scheme keeps positive
    ex::Problem p;
    p.t_end = 0.3;
    p.initial = [](double x) {
      return x < 0.5 ? examples::RiemannState{1.0, -20.0, 0.4} : examples::RiemannState{1.0, 20.0, 0.4};
    };
    (void)ex::simulate(ex::Scheme::weno5_lde, p, 100, 0.5);
  } catch (const solver::NonPhysicalState& e) {
    thrown = true;
    const std::string what = e.what();
    CHECK_THAT(what, Catch::Contains("non-physical state in cell (") && Catch::Contains("t = ") &&
                         Catch::Contains("last good state written to shock_tube_last_good_state.csv"));
  }
  std::filesystem::current_path(old);
  REQUIRE(thrown);
  std::ifstream f(dir / "shock_tube_last_good_state.csv");
  REQUIRE(f.good());
  std::string comment, header, row;
  std::getline(f, comment);
  std::getline(f, header);
  std::getline(f, row);
  CHECK(comment.rfind("# t = ", 0) == 0);
  CHECK(header == "x,rho,u,p");
  CHECK(!row.empty());
  int rows = 1;
  while (std::getline(f, row)) ++rows;
  CHECK(rows == 100);
}
