// Airfoil coordinates: the reader's checks name the file and the line, the NLR 7301 file reads as
// documented, Lednicer files convert to Selig order, the re-spline passes through the input points
// and follows an analytic NACA section, and the redistributed contour honours its spacings and is
// mirror-symmetric for a symmetric section.
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "hilde/mesh/airfoil.hpp"
#include "hilde/mesh/airfoil_contour.hpp"
#include "support/airfoils.hpp"

using namespace hilde;
namespace ts = hilde::test_support;

namespace {
/// Message of the InputError thrown when reading `text` from a file called `name`.
std::string read_error(const std::string& name, const std::string& text) {
  const std::string path = ts::write_file(name, text);
  try {
    (void)mesh::read_airfoil(path);
  } catch (const mesh::InputError& e) {
    return e.what();
  }
  return "no error";
}

/// A valid 9-point diamond-ish section in Selig order (lines 2..10 after the title).
std::vector<std::string> good_rows() {
  return {"1.0 0.0", "0.7 0.05", "0.4 0.07", "0.1 0.04", "0.0 0.0", "0.1 -0.03", "0.4 -0.05", "0.7 -0.03", "1.0 0.0"};
}
std::string join(const std::string& title, const std::vector<std::string>& rows) {
  std::string s = title + "\n";
  for (const auto& r : rows) s += r + "\n";
  return s;
}
}  // namespace

TEST_CASE("the NLR 7301 coordinates read as documented", "[mesh][airfoil]") {
  const auto a = mesh::read_airfoil(ts::nlr7301_path());
  CHECK(a.format == mesh::AirfoilCoordinates::Format::selig);
  CHECK(a.name.empty());  // the shared file replaces the title by '#' comments
  REQUIRE(a.points.size() == 79);
  CHECK(a.leading_edge == 39);
  CHECK(a.points[39].norm() == 0.0);
  CHECK(a.chord == Approx(1.0).epsilon(1e-12));
  CHECK(a.te_gap == Approx(0.0011).epsilon(1e-9));  // blunt trailing edge
  CHECK(a.lines.back() - a.lines.front() == 78);    // one row per line, no blank lines in between
}

TEST_CASE("a title line, CRLF line ends, blank and comment lines are accepted", "[mesh][airfoil]") {
  std::string text = "NACA 0012 (test)\r\n# comment\r\n\r\n";
  for (const auto& r : good_rows()) text += r + "\r\n";
  std::istringstream in(text);
  const auto a = mesh::read_airfoil(in, "stream");
  CHECK(a.name == "NACA 0012 (test)");
  CHECK(a.points.size() == 9);
  CHECK(a.lines.front() == 4);
  CHECK(a.te_gap == 0.0);
}

TEST_CASE("a Lednicer file is detected and converted to Selig order", "[mesh][airfoil]") {
  // upper and lower surface from the leading to the trailing edge, LE listed in both
  const std::string text =
      "LEDNICER TEST\n5. 5.\n\n0.0 0.0\n0.1 0.04\n0.4 0.07\n0.7 0.05\n1.0 0.0\n\n0.0 0.0\n0.1 -0.03\n0.4 -0.05\n"
      "0.7 -0.03\n1.0 0.0\n";
  std::istringstream in(text);
  const auto a = mesh::read_airfoil(in, "lednicer.dat");
  CHECK(a.format == mesh::AirfoilCoordinates::Format::lednicer);
  REQUIRE(a.points.size() == 9);
  std::istringstream sel(join("SELIG", good_rows()));
  const auto b = mesh::read_airfoil(sel, "selig.dat");
  for (std::size_t k = 0; k < 9; ++k) CHECK((a.points[k] - b.points[k]).norm() == 0.0);
  CHECK(a.lines[0] == 8);  // upper TE row
  std::istringstream bad("T\n5. 6.\n" + text.substr(text.find("\n\n")));  // announces 11 rows, has 10
  CHECK_THROWS_WITH(mesh::read_airfoil(bad, "led2.dat"),
                    Catch::Contains("led2.dat:2:") && Catch::Contains("Lednicer header"));
}

TEST_CASE("malformed coordinate files are rejected naming the file, the line and what was expected",
          "[mesh][airfoil][input]") {
  const auto rows = good_rows();
  struct Case {
    std::string file, expect_line, expect_text;
    std::vector<std::string> rows;
  };
  auto with = [&](std::size_t k, const std::string& row) {
    auto r = rows;
    r[k] = row;
    return r;
  };
  const std::vector<Case> cases{
      {"non_numeric.dat", ":5:", "expected a number in column 2 (y), got '0.04x'", with(3, "0.1 0.04x")},
      {"columns.dat", ":3:", "expected 2 columns 'x y', found 3", with(1, "0.7 0.05 0.1")},
      {"nan.dat", ":6:", "expected a finite number in column 1 (x), got 'nan'", with(4, "nan 0.0")},
      {"inf.dat", ":7:", "expected a finite number in column 2 (y), got 'inf'", with(5, "0.1 inf")},
      {"duplicate.dat", ":4:", "repeats the point of line 3", with(2, "0.7 0.05")},
      {"upper.dat", ":4:", "does not decrease along the upper surface", with(2, "0.8 0.07")},
      {"lower.dat", ":9:", "does not increase along the lower surface", with(7, "0.3 -0.03")},
      {"crossing.dat", ":", "crosses itself", with(6, "0.4 0.09")},
  };
  for (const auto& c : cases) {
    INFO(c.file);
    const std::string msg = read_error(c.file, join("TITLE", c.rows));
    CHECK_THAT(msg, Catch::Contains(c.file + c.expect_line) && Catch::Contains(c.expect_text));
  }
  // whole-contour checks
  CHECK_THAT(read_error("few.dat", "T\n1 0\n0 0\n1 0.001\n"),
             Catch::Contains("few.dat") && Catch::Contains("3 coordinate rows") && Catch::Contains("at least 5"));
  CHECK_THAT(read_error("open.dat", join("T", {"1.0 0.0", "0.7 0.05", "0.4 0.07", "0.1 0.04", "0.0 0.0", "0.1 -0.03",
                                               "0.4 -0.05", "0.7 -0.03"})),
             Catch::Contains("open.dat") && Catch::Contains("not closed") && Catch::Contains("line 9"));
  // lower surface listed first: x decreases then increases, but the contour runs clockwise
  CHECK_THAT(read_error("clockwise.dat", join("T", {"1.0 0.0", "0.7 -0.03", "0.4 -0.05", "0.1 -0.03", "0.0 0.0",
                                                    "0.1 0.04", "0.4 0.07", "0.7 0.05", "1.0 0.0"})),
             Catch::Contains("clockwise.dat") && Catch::Contains("runs clockwise"));
  CHECK_THAT(read_error("le_first.dat", join("T", {"0.0 0.0", "0.5 0.05", "1.0 0.0", "0.5 -0.05", "0.1 -0.01"})),
             Catch::Contains("le_first.dat:2:") && Catch::Contains("smallest x is at the first point"));
  CHECK_THROWS_WITH(mesh::read_airfoil((ts::scratch_dir() / "missing.dat").string()),
                    Catch::Contains("missing.dat") && Catch::Contains("cannot open"));
}

TEST_CASE("the re-spline passes through the input points and follows the analytic NACA 0012", "[mesh][airfoil]") {
  const auto pts = ts::naca4(0.0, 0.4, 0.12, 81, true);
  std::istringstream in(ts::selig_text("NACA 0012", pts));
  const auto a = mesh::read_airfoil(in, "naca0012");
  const mesh::AirfoilSpline sp(a);
  const auto& t = sp.knots();
  double worst_knot = 0, worst_mid = 0;
  for (std::size_t k = 0; k < t.size(); ++k) worst_knot = std::max(worst_knot, (sp.point(t[k]) - a.points[k]).norm());
  CHECK(worst_knot < 1e-14);
  // between the knots: |y| against the thickness formula at the same x (away from the LE, where the
  // square-root singularity of the formula limits any cubic)
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    const auto p = sp.point(0.5 * (t[k] + t[k + 1]));
    if (p[0] < 0.02) continue;
    const double x = p[0];
    const double yt = 0.6 * (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x - 0.1036 * x * x * x * x);
    worst_mid = std::max(worst_mid, std::abs(std::abs(p[1]) - yt));
  }
  CHECK(worst_mid < 2e-6);
  CHECK(sp.leading_edge().norm() < 1e-14);
  CHECK(sp.chord() == Approx(1.0).epsilon(1e-14));
  CHECK(sp.te_gap() == 0.0);
}

TEST_CASE("the redistributed NACA 0012 contour is mirror-symmetric", "[mesh][airfoil]") {
  for (const bool closed : {true, false}) {
    INFO("closed trailing edge: " << closed);
    std::istringstream in(ts::selig_text("NACA 0012", ts::naca4(0.0, 0.4, 0.12, 81, closed)));
    const mesh::AirfoilSpline sp(mesh::read_airfoil(in, "naca0012"));
    mesh::ContourOptions opt;
    opt.intervals = 160;
    const auto c = mesh::redistribute(sp, opt);
    const auto n = static_cast<Index>(c.nodes.size());
    REQUIRE(n == 160);
    CHECK(c.base_intervals == (closed ? 0 : 6));  // gap 0.00252 c / te_spacing 0.0005 -> 6 intervals
    CHECK(c.leading_edge == n / 2);
    CHECK(c.nodes[static_cast<std::size_t>(c.leading_edge)].norm() < 1e-14);
    double worst = 0;
    for (Index i = 1; i < n; ++i) {
      const auto& p = c.nodes[static_cast<std::size_t>(i)];
      const auto& q = c.nodes[static_cast<std::size_t>(n - i)];
      worst = std::max({worst, std::abs(p[0] - q[0]), std::abs(p[1] + q[1])});
    }
    CHECK(worst < 1e-12);
    CHECK(c.nodes[0][1] == Approx(0.0).margin(1e-15));  // the seam on the symmetry line
  }
}

TEST_CASE("the NLR 7301 contour honours the LE/TE spacings, the growth limit and the blunt base",
          "[mesh][airfoil]") {
  const mesh::AirfoilSpline sp(mesh::read_airfoil(ts::nlr7301_path()));
  const mesh::ContourOptions opt;  // 192 intervals, LE 0.002 c, TE 0.0005 c, ratio 1.15, 4 deg
  const auto c = mesh::redistribute(sp, opt);
  REQUIRE(c.nodes.size() == 192);
  CHECK_FALSE(c.spacing_relaxed);
  CHECK(c.base_intervals == 2);              // 0.0011 c base: two intervals of 0.00055 c
  CHECK(c.te_spacing == Approx(0.00055).epsilon(1e-5));
  CHECK(c.le_spacing == Approx(0.002).epsilon(1e-3));
  CHECK(c.max_ratio <= 1.15 + 1e-3);
  CHECK(c.max_turning_deg <= 4.0 * 1.05);
  // node 0 at the middle of the base, corners at x = 1, nodes run clockwise
  CHECK((c.nodes[0] - Eigen::Vector2d(1.0, 0.0)).norm() < 1e-15);
  CHECK((c.nodes[static_cast<std::size_t>(c.te_lower)] - Eigen::Vector2d(1.0, -0.00055)).norm() < 1e-15);
  CHECK((c.nodes[static_cast<std::size_t>(c.te_upper)] - Eigen::Vector2d(1.0, 0.00055)).norm() < 1e-15);
  double area2 = 0;
  for (std::size_t k = 0; k < c.nodes.size(); ++k) {
    const auto& p = c.nodes[k];
    const auto& q = c.nodes[(k + 1) % c.nodes.size()];
    area2 += p[0] * q[1] - p[1] * q[0];
  }
  CHECK(-0.5 * area2 == Approx(0.11112).epsilon(2e-3));  // enclosed area of the header, clockwise
  CHECK(sp.leading_edge().norm() < 5e-4);  // farthest point from the TE: just below the (0, 0) row
}

TEST_CASE("contour options are checked", "[mesh][airfoil][input]") {
  const mesh::AirfoilSpline sp(mesh::read_airfoil(ts::nlr7301_path()));
  mesh::ContourOptions o;
  o.intervals = 8;
  CHECK_THROWS_AS(mesh::redistribute(sp, o), std::invalid_argument);
  o = {};
  o.le_spacing = 0;
  CHECK_THROWS_WITH(mesh::redistribute(sp, o), Catch::Contains("le_spacing"));
  o = {};
  o.max_ratio = 1.0;
  CHECK_THROWS_WITH(mesh::redistribute(sp, o), Catch::Contains("max_ratio"));
  o = {};
  o.intervals = 40;  // too few for the requested spacings: relaxed, still valid
  const auto c = mesh::redistribute(sp, o);
  CHECK(c.spacing_relaxed);
  CHECK(c.nodes.size() == 40);
}

TEST_CASE("a Lednicer header with an absurd count is refused (found by the fuzzer)", "[mesh][airfoil][input]") {
  // 1.1e66 as a point count once reached a double -> size_t conversion (undefined behaviour)
  std::istringstream in("name\n1.1e66 2.0\n0.0 0.0\n1.0 0.0\n");
  CHECK_THROWS_AS(hilde::mesh::read_airfoil(in, "huge.dat"), hilde::mesh::InputError);
  std::istringstream in2("name\n1.1e66 2.0\n0.0 0.0\n1.0 0.0\n");
  CHECK_THROWS_WITH(hilde::mesh::read_airfoil(in2, "huge.dat"), Catch::Contains("huge.dat:2") && Catch::Contains("Lednicer"));
}
