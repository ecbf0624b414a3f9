// solver::step_with_retry: a step that meets a non-physical state is rolled back and taken again
// with the pseudo CFL divided by 10 (never below 1e-3, cfl_start capped at it), at most three
// times; the fourth failure reaches the caller.
#include <catch2/catch.hpp>

#include <vector>

#include "hilde/solver/step_retry.hpp"

using namespace hilde;

namespace {
solver::NonPhysicalState failure(int k) {
  return solver::NonPhysicalState("negative density " + std::to_string(k), {1, 2}, 0.5, 0.4, -1, 1);
}
}  // namespace

TEST_CASE("step_with_retry: lowers the CFL and rolls back until the step succeeds", "[solver][retry]") {
  time::ImplicitOptions io;
  io.cfl = 1000;
  io.cfl_start = 500;
  std::vector<Real> cfls, starts;
  int rollbacks = 0, warnings = 0;
  const int result = solver::step_with_retry(
      io,
      [&](const time::ImplicitOptions& o) {
        cfls.push_back(o.cfl);
        starts.push_back(o.cfl_start);
        if (cfls.size() < 3) throw failure(int(cfls.size()));
        return 42;
      },
      [&] { ++rollbacks; },
      [&](const solver::NonPhysicalState& e, const time::ImplicitOptions& o, int retry) {
        ++warnings;
        CHECK(retry == warnings);
        CHECK(o.cfl == cfls.back() / 10);
        CHECK_THAT(e.what(), Catch::Contains("negative density"));
      });
  CHECK(result == 42);
  CHECK(rollbacks == 2);
  CHECK(warnings == 2);
  CHECK(cfls == std::vector<Real>{1000, 100, 10});
  CHECK(starts == std::vector<Real>{500, 100, 10});
}

TEST_CASE("step_with_retry: the last failure reaches the caller; the CFL has a floor", "[solver][retry]") {
  time::ImplicitOptions io;
  io.cfl = 0.05;
  io.cfl_start = 0.01;
  std::vector<Real> cfls;
  int rollbacks = 0;
  CHECK_THROWS_AS(solver::step_with_retry(
                      io,
                      [&](const time::ImplicitOptions& o) -> int {
                        cfls.push_back(o.cfl);
                        throw failure(0);
                      },
                      [&] { ++rollbacks; }, [](const auto&, const auto&, int) {}),
                  solver::NonPhysicalState);
  CHECK(rollbacks == 3);
  REQUIRE(cfls.size() == 4);
  CHECK(cfls[1] == Approx(0.005));
  CHECK(cfls[2] == 1e-3);  // 0.0005 is below the floor
  CHECK(cfls[3] == 1e-3);
  // another error type is not retried
  int calls = 0;
  CHECK_THROWS_AS(solver::step_with_retry(
                      io, [&](const time::ImplicitOptions&) -> int { ++calls; throw std::runtime_error("io"); },
                      [] {}, [](const auto&, const auto&, int) {}),
                  std::runtime_error);
  CHECK(calls == 1);
}
