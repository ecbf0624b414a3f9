// Where the example drivers find the data files the repository ships (examples/data/): the
// directory is baked into the executables when they are built (HILDE_EXAMPLES_DATA_DIR, set by
// examples/CMakeLists.txt), so a driver finds its defaults from any working directory and never
// looks outside the repository. Non-generic on purpose (docs/contributing.md, "edges").
#pragma once

#include <filesystem>
#include <string>

namespace hilde::examples {

/// The folder of the shipped data files (absolute, as configured at build time).
[[nodiscard]] std::filesystem::path data_directory();

/// Path of a shipped data file, e.g. data_file("nlr7301.dat"). Throws std::invalid_argument naming
/// the path it tried when the file is not there (the source tree was moved or deleted after the
/// build), and what to do: `what_to_set` names the option or key that gives the file instead.
[[nodiscard]] std::string data_file(const std::string& name, const std::string& what_to_set);

/// The NLR 7301 coordinates of test case 77 (examples/data/nlr7301.dat, 79 points from the UIUC
/// airfoil database; its header names the source): the default geometry of the airfoil drivers.
[[nodiscard]] inline std::string default_nlr7301_coordinates(const std::string& what_to_set) {
  return data_file("nlr7301.dat", what_to_set);
}

}  // namespace hilde::examples
