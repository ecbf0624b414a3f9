// Files of the driver tests (tests/regression/test_lco2d.cpp, test_lco3d.cpp, test_steady_airfoil.cpp):
// a scratch folder per test file under the system's temporary folder, whole files read back, and
// case files written into the scratch folder.
#pragma once

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace hilde::test_support {

/// <temp>/name, created.
inline std::filesystem::path scratch_folder(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / name;
  std::filesystem::create_directories(d);
  return d;
}

/// The whole file (REQUIREs that it opens).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  REQUIRE(f.good());
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// Writes `text` to folder/name and returns the path.
inline std::string write_text(const std::filesystem::path& folder, const std::string& name, const std::string& text) {
  const auto p = folder / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

}  // namespace hilde::test_support
