// Shipped data files of the example drivers (data.hpp).
#include "common/data.hpp"

#include <stdexcept>

#ifndef HILDE_EXAMPLES_DATA_DIR
#error "HILDE_EXAMPLES_DATA_DIR must name examples/data (examples/CMakeLists.txt sets it)"
#endif

namespace hilde::examples {

std::filesystem::path data_directory() { return std::filesystem::path(HILDE_EXAMPLES_DATA_DIR); }

std::string data_file(const std::string& name, const std::string& what_to_set) {
  const auto p = data_directory() / name;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec))
    throw std::invalid_argument("the shipped data file '" + p.string() +
                                "' was not found (the examples were built from a source tree that has moved or lost "
                                "it; rebuild, or " + what_to_set + ")");
  return p.string();
}

}  // namespace hilde::examples
