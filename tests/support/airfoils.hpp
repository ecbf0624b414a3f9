// Airfoil inputs for the mesh tests: NACA 4-digit coordinates from the analytic formula, the
// NLR 7301 coordinates (the repository's examples/data/nlr7301.dat, the drivers' default), and a
// scratch directory for generated files.
#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace hilde::test_support {

/// NACA 4-digit section m p tt (e.g. 0.02, 0.4, 0.12) with n cosine-spaced stations per surface,
/// in Selig order (TE, upper, LE, lower, TE). closed: trailing-edge coefficient -0.1036 (sharp)
/// instead of the standard -0.1015 (blunt, 0.00252 t/0.12 c thick).
inline std::vector<std::pair<double, double>> naca4(double m, double p, double t, int n, bool closed) {
  const double pi = 3.14159265358979323846;
  const double a4 = closed ? -0.1036 : -0.1015;
  std::vector<std::pair<double, double>> up, lo;
  for (int k = 0; k < n; ++k) {
    const double x = 0.5 * (1.0 - std::cos(pi * k / (n - 1)));
    const double yt = 5.0 * t * (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x + a4 * x * x * x * x);
    double yc = 0, dyc = 0;
    if (m > 0) {
      if (x < p) {
        yc = m / (p * p) * (2 * p * x - x * x);
        dyc = 2 * m / (p * p) * (p - x);
      } else {
        yc = m / ((1 - p) * (1 - p)) * (1 - 2 * p + 2 * p * x - x * x);
        dyc = 2 * m / ((1 - p) * (1 - p)) * (p - x);
      }
    }
    const double th = std::atan(dyc);
    up.emplace_back(x - yt * std::sin(th), yc + yt * std::cos(th));
    lo.emplace_back(x + yt * std::sin(th), yc - yt * std::cos(th));
  }
  std::vector<std::pair<double, double>> out(up.rbegin(), up.rend());
  out.insert(out.end(), lo.begin() + 1, lo.end());
  if (closed) out.back() = out.front();  // both (1, 0) exactly
  return out;
}

/// Selig-format text of a point list with a title line.
inline std::string selig_text(const std::string& title, const std::vector<std::pair<double, double>>& pts) {
  std::ostringstream os;
  os.precision(10);
  os << title << "\n";
  for (const auto& [x, y] : pts) os << "  " << x << "  " << y << "\n";
  return os.str();
}

/// Fresh scratch directory for this test binary.
inline std::filesystem::path scratch_dir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / "hilde_mesh_tests";
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::string write_file(const std::string& name, const std::string& text) {
  const auto path = scratch_dir() / name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

/// Path of the NLR 7301 coordinates the repository ships (examples/data/nlr7301.dat, found from this
/// header's own location). Throws when the file is missing: a test never falls back to a copy.
inline std::string nlr7301_path() {
  const auto repo = std::filesystem::path(__FILE__).parent_path().parent_path().parent_path();
  const auto p = repo / "examples" / "data" / "nlr7301.dat";
  if (!std::filesystem::is_regular_file(p))
    throw std::runtime_error("tests: the shipped NLR 7301 coordinates '" + p.string() + "' are missing");
  return p.string();
}

}  // namespace hilde::test_support
