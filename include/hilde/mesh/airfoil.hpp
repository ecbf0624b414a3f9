// Airfoil coordinates: reading (Selig/UIUC format, and the Lednicer two-surface format, detected from
// its point-count line), validation with messages that name the file and the line, and a smooth
// re-spline (cubic spline in the accumulated chord length, not-a-knot ends, see
// detail/cubic_spline.hpp). Redistribution of points along the contour: airfoil_contour.hpp.
// Format reference: UIUC Airfoil Coordinates Database, https://m-selig.ae.illinois.edu/ads/coord_database.html
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "hilde/core/types.hpp"
#include "hilde/mesh/detail/cubic_spline.hpp"

namespace hilde::mesh {

/// Malformed input file: the message names the file, the line and what was expected.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Tolerances of the coordinate checks.
struct AirfoilReadOptions {
  /// Largest distance between the first and the last point (fraction of chord) accepted as a blunt
  /// trailing edge; a larger gap means an unclosed contour.
  Real max_te_gap = 0.05;
  /// Fewest points accepted.
  std::size_t min_points = 5;
};

/// Airfoil surface points as read and checked. Whatever the file format, `points` are in Selig
/// order: trailing edge, upper surface, leading edge, lower surface, trailing edge (counter-clockwise).
struct AirfoilCoordinates {
  enum class Format { selig, lednicer };
  std::string source;  ///< file name (or stream label) used in messages
  std::string name;    ///< title line, empty when the file has none
  Format format = Format::selig;
  std::vector<Eigen::Vector2d> points;
  std::vector<int> lines;        ///< 1-based source line of each point
  std::size_t leading_edge = 0;  ///< index of the point of smallest x
  Real chord = 0;                ///< distance from that point to the trailing-edge midpoint
  Real te_gap = 0;               ///< distance between first and last point (0: sharp trailing edge)
};

namespace detail {

inline std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n\f\v");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n\f\v");
  return s.substr(b, e - b + 1);
}

inline std::vector<std::string> split_whitespace(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream is(s);
  for (std::string tok; is >> tok;) out.push_back(tok);
  return out;
}

/// Whole-token decimal number (strtod; trailing characters make it fail).
inline bool parse_number(const std::string& tok, Real& v) {
  if (tok.empty()) return false;
  char* end = nullptr;
  v = std::strtod(tok.c_str(), &end);
  return end == tok.c_str() + tok.size();
}

inline std::string where(const std::string& source, int line) { return source + ":" + std::to_string(line) + ": "; }

inline std::string fmt_real(Real v) {
  std::ostringstream os;
  os.precision(8);
  os << v;
  return os.str();
}

inline Real cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a[0] * b[1] - a[1] * b[0]; }

/// Closed segments [a, b] and [c, d] share a point.
inline bool segments_touch(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                           const Eigen::Vector2d& d) {
  const Real o1 = cross2(b - a, c - a), o2 = cross2(b - a, d - a);
  const Real o3 = cross2(d - c, a - c), o4 = cross2(d - c, b - c);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return true;
  auto on = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r, Real o) {
    return o == 0 && std::min(p[0], q[0]) <= r[0] && r[0] <= std::max(p[0], q[0]) && std::min(p[1], q[1]) <= r[1] &&
           r[1] <= std::max(p[1], q[1]);
  };
  return on(a, b, c, o1) || on(a, b, d, o2) || on(c, d, a, o3) || on(c, d, b, o4);
}

}  // namespace detail

/// Checks point count, duplicates, Selig order (x monotone on each surface), closure and
/// self-intersection, and fills leading_edge, chord and te_gap. Throws InputError.
inline void validate_airfoil(AirfoilCoordinates& a, const AirfoilReadOptions& opt = {}) {
  using detail::fmt_real;
  using detail::where;
  const auto& p = a.points;
  const std::size_t n = p.size();
  const int last_line = a.lines.empty() ? 0 : a.lines.back();
  if (n < opt.min_points)
    throw InputError(a.source + ": " + std::to_string(n) + " coordinate rows read (file ends at line " +
                     std::to_string(last_line) + "); an airfoil contour needs at least " +
                     std::to_string(opt.min_points) + " points");
  Eigen::Vector2d lo = p[0], hi = p[0];
  for (const auto& q : p) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const Real scale = (hi - lo).norm();
  for (std::size_t k = 1; k < n; ++k)
    if ((p[k] - p[k - 1]).norm() <= 1e-12 * scale)
      throw InputError(where(a.source, a.lines[k]) + "point (" + fmt_real(p[k][0]) + ", " + fmt_real(p[k][1]) +
                       ") repeats the point of line " + std::to_string(a.lines[k - 1]) +
                       "; expected distinct consecutive points");
  std::size_t le = 0;
  for (std::size_t k = 1; k < n; ++k)
    if (p[k][0] < p[le][0]) le = k;
  const std::string order =
      "; Selig order runs from the trailing edge over the upper surface to the leading edge (smallest x) and "
      "back over the lower surface to the trailing edge";
  if (le == 0 || le == n - 1)
    throw InputError(where(a.source, a.lines[le]) + "the smallest x is at the " + (le == 0 ? "first" : "last") +
                     " point" + order);
  for (std::size_t k = 1; k <= le; ++k) {  // upper surface: x decreasing (vertical step allowed into the LE)
    const bool ok = p[k][0] < p[k - 1][0] || (k == le && p[k][0] == p[k - 1][0]);
    if (!ok)
      throw InputError(where(a.source, a.lines[k]) + "x = " + fmt_real(p[k][0]) +
                       " does not decrease along the upper surface (line " + std::to_string(a.lines[k - 1]) +
                       " has x = " + fmt_real(p[k - 1][0]) + ", the leading edge is on line " +
                       std::to_string(a.lines[le]) + ")" + order);
  }
  for (std::size_t k = le + 1; k < n; ++k) {  // lower surface: x increasing
    const bool ok = p[k][0] > p[k - 1][0] || (k == le + 1 && p[k][0] == p[k - 1][0]);
    if (!ok)
      throw InputError(where(a.source, a.lines[k]) + "x = " + fmt_real(p[k][0]) +
                       " does not increase along the lower surface (line " + std::to_string(a.lines[k - 1]) +
                       " has x = " + fmt_real(p[k - 1][0]) + ", the leading edge is on line " +
                       std::to_string(a.lines[le]) + ")" + order);
  }
  const Eigen::Vector2d te = 0.5 * (p.front() + p.back());
  const Real chord = (te - p[le]).norm();
  const Real gap = (p.back() - p.front()).norm();
  if (gap > opt.max_te_gap * chord)
    throw InputError(a.source + ": the contour is not closed: the first point (line " + std::to_string(a.lines.front()) +
                     ") and the last point (line " + std::to_string(last_line) + ") are " + fmt_real(gap / chord) +
                     " chords apart; expected both at the trailing edge (a blunt trailing edge up to " +
                     fmt_real(opt.max_te_gap) + " chords is accepted)");
  // Self-intersection of the closed polygon (the trailing-edge gap closed by a straight base).
  const std::size_t ns = gap > 0 ? n : n - 1;  // segment s joins point s and s+1 (mod n)
  auto seg_a = [&](std::size_t s) -> const Eigen::Vector2d& { return p[s]; };
  auto seg_b = [&](std::size_t s) -> const Eigen::Vector2d& { return p[(s + 1) % n]; };
  for (std::size_t s = 0; s < ns; ++s) {
    const Eigen::Vector2d slo = seg_a(s).cwiseMin(seg_b(s)), shi = seg_a(s).cwiseMax(seg_b(s));
    for (std::size_t r = s + 2; r < ns; ++r) {
      if ((r + 1) % n == s) continue;  // adjacent through the closing segment
      if (gap == 0 && s == 0 && r == ns - 1) continue;  // sharp TE: first and last segment share the TE point
      const Eigen::Vector2d rlo = seg_a(r).cwiseMin(seg_b(r)), rhi = seg_a(r).cwiseMax(seg_b(r));
      if ((rlo.array() > shi.array()).any() || (slo.array() > rhi.array()).any()) continue;
      if (detail::segments_touch(seg_a(s), seg_b(s), seg_a(r), seg_b(r))) {
        const auto line_of = [&](std::size_t s2) { return std::to_string(a.lines[s2]) + "-" + std::to_string(a.lines[(s2 + 1) % n]); };
        throw InputError(where(a.source, a.lines[r]) + "the contour crosses itself: the segment between lines " +
                         line_of(r) + " meets the segment between lines " + line_of(s) +
                         " (upper and lower surfaces must not cross)");
      }
    }
  }
  Real area2 = 0;
  for (std::size_t k = 0; k < n; ++k) area2 += detail::cross2(p[k], p[(k + 1) % n]);
  if (!(area2 > 0))
    throw InputError(a.source + ": the contour runs clockwise (the surface listed first, lines " +
                     std::to_string(a.lines.front()) + "-" + std::to_string(a.lines[le]) +
                     ", lies below the second)" + order);
  a.leading_edge = le;
  a.chord = chord;
  a.te_gap = gap;
}

/// Reads airfoil coordinates from a stream. Blank lines and lines starting with '#' are skipped; the
/// first other line is the title unless it holds two numbers. Rows are "x y" (whitespace separated).
/// A first row of two integers >= 2 is a Lednicer header (upper and lower point counts; both surfaces
/// then run from leading to trailing edge). \param source  name used in error messages
inline AirfoilCoordinates read_airfoil(std::istream& in, const std::string& source,
                                       const AirfoilReadOptions& opt = {}) {
  using detail::where;
  AirfoilCoordinates a;
  a.source = source;
  std::vector<Eigen::Vector2d> rows;
  std::vector<int> row_lines;
  bool title_done = false;
  int line_no = 0;
  for (std::string raw; std::getline(in, raw);) {
    ++line_no;
    const std::string s = detail::trim(raw);
    if (s.empty() || s[0] == '#') continue;
    const auto tok = detail::split_whitespace(s);
    Real x = 0, y = 0;
    const bool numeric_pair = tok.size() == 2 && detail::parse_number(tok[0], x) && detail::parse_number(tok[1], y);
    if (!title_done) {
      title_done = true;
      if (!numeric_pair) {
        a.name = s;
        continue;
      }
    }
    if (tok.size() != 2)
      throw InputError(where(source, line_no) + "expected 2 columns 'x y', found " + std::to_string(tok.size()) +
                       ": '" + s + "'");
    for (int c = 0; c < 2; ++c) {
      Real v = 0;
      if (!detail::parse_number(tok[static_cast<std::size_t>(c)], v))
        throw InputError(where(source, line_no) + "expected a number in column " + std::to_string(c + 1) +
                         " (" + (c ? "y" : "x") + "), got '" + tok[static_cast<std::size_t>(c)] + "'");
      if (!std::isfinite(v))
        throw InputError(where(source, line_no) + "expected a finite number in column " + std::to_string(c + 1) +
                         " (" + (c ? "y" : "x") + "), got '" + tok[static_cast<std::size_t>(c)] + "'");
    }
    rows.emplace_back(x, y);
    row_lines.push_back(line_no);
  }
  if (in.bad()) throw InputError(source + ": read error");
  const bool lednicer = !rows.empty() && rows[0][0] >= 2 && rows[0][1] >= 2 && rows[0][0] == std::floor(rows[0][0]) &&
                        rows[0][1] == std::floor(rows[0][1]);
  if (lednicer) {
    a.format = AirfoilCoordinates::Format::lednicer;
    // compare as reals first: a huge count must not reach the integer conversion
    if (rows[0][0] + rows[0][1] != static_cast<Real>(rows.size() - 1))
      throw InputError(where(source, row_lines[0]) + "Lednicer header announces " + detail::fmt_real(rows[0][0]) +
                       " upper + " + detail::fmt_real(rows[0][1]) + " lower points, found " + std::to_string(rows.size() - 1) +
                       " coordinate rows");
    const auto nu = static_cast<std::size_t>(rows[0][0]), nl = static_cast<std::size_t>(rows[0][1]);
    if (rows.size() - 1 != nu + nl)
      throw InputError(where(source, row_lines[0]) + "Lednicer header announces " + std::to_string(nu) +
                       " upper + " + std::to_string(nl) + " lower points, found " + std::to_string(rows.size() - 1) +
                       " coordinate rows");
    for (std::size_t k = nu; k >= 1; --k) {  // upper surface, reversed to run TE -> LE
      a.points.push_back(rows[k]);
      a.lines.push_back(row_lines[k]);
    }
    for (std::size_t k = nu + 1; k < rows.size(); ++k) {
      if (k == nu + 1 && (rows[k] - rows[1]).norm() == 0) continue;  // leading edge listed on both surfaces
      a.points.push_back(rows[k]);
      a.lines.push_back(row_lines[k]);
    }
  } else {
    a.points = std::move(rows);
    a.lines = std::move(row_lines);
  }
  validate_airfoil(a, opt);
  return a;
}

/// Reads airfoil coordinates from a file (see the stream overload). Throws InputError.
inline AirfoilCoordinates read_airfoil(const std::string& path, const AirfoilReadOptions& opt = {}) {
  std::ifstream f(path);
  if (!f) throw InputError(path + ": cannot open the airfoil coordinate file");
  return read_airfoil(f, path, opt);
}

/// Smooth contour through validated coordinates: x(t), y(t) cubic splines (not-a-knot ends) in the
/// accumulated chord length t, from the first point (t = 0, upper trailing edge) to the last (lower
/// trailing edge). The trailing-edge gap, if any, is not part of the spline.
class AirfoilSpline {
 public:
  using Vector = Eigen::Vector2d;

  explicit AirfoilSpline(const AirfoilCoordinates& a) : m_points(a.points) {
    std::vector<Real> t(a.points.size(), 0.0), x(t.size()), y(t.size());
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (k > 0) t[k] = t[k - 1] + (a.points[k] - a.points[k - 1]).norm();
      x[k] = a.points[k][0];
      y[k] = a.points[k][1];
    }
    m_x = detail::CubicSpline(t, x);
    m_y = detail::CubicSpline(t, std::move(y));
    m_te = 0.5 * (a.points.front() + a.points.back());
    m_te_gap = (a.points.back() - a.points.front()).norm();
    m_t_le = find_leading_edge(a.leading_edge);
    m_le = point(m_t_le);
    m_chord = (m_te - m_le).norm();
  }

  [[nodiscard]] Vector point(Real t) const { return {m_x.value(t), m_y.value(t)}; }
  [[nodiscard]] Vector derivative(Real t) const { return {m_x.first(t), m_y.first(t)}; }
  [[nodiscard]] Vector second_derivative(Real t) const { return {m_x.second(t), m_y.second(t)}; }
  /// Signed curvature (positive where the contour turns counter-clockwise, i.e. convex in Selig order).
  [[nodiscard]] Real curvature(Real t) const {
    const Vector d = derivative(t), dd = second_derivative(t);
    return detail::cross2(d, dd) / std::pow(d.norm(), 3);
  }
  [[nodiscard]] const std::vector<Real>& knots() const { return m_x.knots(); }
  [[nodiscard]] const std::vector<Vector>& input_points() const { return m_points; }
  [[nodiscard]] Real t_end() const { return m_x.knots().back(); }
  /// Parameter of the leading edge: the spline point farthest from the trailing-edge midpoint.
  [[nodiscard]] Real t_leading_edge() const { return m_t_le; }
  [[nodiscard]] const Vector& leading_edge() const { return m_le; }
  /// Midpoint of the trailing edge (of the base for a blunt trailing edge).
  [[nodiscard]] const Vector& trailing_edge() const { return m_te; }
  [[nodiscard]] Real chord() const { return m_chord; }
  [[nodiscard]] Real te_gap() const { return m_te_gap; }

 private:
  // Root of f(t) = (r(t) - r_te) . r'(t) (stationary distance from the TE) around the smallest-x knot.
  [[nodiscard]] Real find_leading_edge(std::size_t k) const {
    const auto& t = m_x.knots();
    auto f = [&](Real s) { return (point(s) - m_te).dot(derivative(s)); };
    Real a = t[k - 1], b = t[k + 1];
    if (f(t[k]) == 0 || !(f(a) > 0 && f(b) < 0)) return t[k];
    for (int it = 0; it < 200 && b - a > 1e-15 * t.back(); ++it) {
      const Real m = 0.5 * (a + b), fm = f(m);
      if (fm == 0) return m;
      (fm > 0 ? a : b) = m;
    }
    return 0.5 * (a + b);
  }

  std::vector<Vector> m_points;
  detail::CubicSpline m_x, m_y;
  Vector m_te, m_le;
  Real m_te_gap = 0, m_chord = 0, m_t_le = 0;
};

}  // namespace hilde::mesh
