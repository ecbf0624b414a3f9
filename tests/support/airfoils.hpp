// Airfoil inputs for the mesh tests: NACA 4-digit coordinates from the analytic formula, the
// NLR 7301 coordinates (../shared/data/nlr7301.dat next to the repository, or an embedded copy of
// its 79 rows when the shared data folder is absent), and a scratch directory for generated files.
#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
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

/// The 79 coordinate rows of ../shared/data/nlr7301.dat (UIUC database copy, see that file's header).
inline const char* nlr7301_rows() {
  return R"( 1.000000   0.000550
 0.990000   0.002580
 0.975000   0.005770
 0.950000   0.011290
 0.925000   0.016960
 0.900000   0.022690
 0.850000   0.034150
 0.800000   0.045230
 0.750000   0.055510
 0.700000   0.064580
 0.650000   0.072120
 0.600000   0.077890
 0.550000   0.082060
 0.500000   0.084950
 0.450000   0.086780
 0.400000   0.087640
 0.350000   0.087550
 0.300000   0.086490
 0.250000   0.084410
 0.200000   0.081150
 0.150000   0.076480
 0.125000   0.073470
 0.100000   0.069850
 0.080000   0.066360
 0.065000   0.063210
 0.050000   0.059200
 0.035000   0.053720
 0.025000   0.048730
 0.020000   0.045140
 0.016000   0.041400
 0.012500   0.037290
 0.010000   0.033750
 0.008000   0.030430
 0.006500   0.027560
 0.005000   0.024240
 0.003500   0.020300
 0.002000   0.015180
 0.001000   0.010510
 0.000500   0.007300
 0.000000   0.000000
 0.000500  -0.007480
 0.001000  -0.010200
 0.002000  -0.013730
 0.003500  -0.017350
 0.005000  -0.020160
 0.006500  -0.022520
 0.008000  -0.024550
 0.010000  -0.026880
 0.012500  -0.029350
 0.016000  -0.032250
 0.020000  -0.035020
 0.025000  -0.037940
 0.035000  -0.042640
 0.050000  -0.048060
 0.065000  -0.052290
 0.080000  -0.055760
 0.100000  -0.059620
 0.125000  -0.063580
 0.150000  -0.066890
 0.200000  -0.071940
 0.250000  -0.075270
 0.300000  -0.077130
 0.350000  -0.077630
 0.400000  -0.076720
 0.450000  -0.074120
 0.500000  -0.069340
 0.550000  -0.062370
 0.600000  -0.053860
 0.650000  -0.043970
 0.700000  -0.033160
 0.750000  -0.022270
 0.800000  -0.012210
 0.850000  -0.004090
 0.900000   0.001080
 0.925000   0.002280
 0.950000   0.002460
 0.975000   0.001530
 0.990000   0.000420
 1.000000  -0.000550
)";
}

/// Path of the NLR 7301 coordinates: the shared data file next to the repository if present,
/// else the embedded copy written to the scratch directory.
inline std::string nlr7301_path() {
  const auto repo = std::filesystem::path(__FILE__).parent_path().parent_path().parent_path();
  const auto shared = repo.parent_path() / "shared" / "data" / "nlr7301.dat";
  if (std::filesystem::exists(shared)) return shared.string();
  return write_file("nlr7301_embedded.dat", std::string("# embedded copy of nlr7301.dat\n") + nlr7301_rows());
}

}  // namespace hilde::test_support
