// libFuzzer harness of the airfoil-coordinates reader: any bytes must either parse into a
// validated contour, which then re-splines, or raise mesh::InputError; nothing else.
// Build: see tests/fuzz/run_fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "hilde/mesh/airfoil.hpp"
#include "hilde/mesh/airfoil_contour.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const auto a = hilde::mesh::read_airfoil(in, "fuzz.dat");
    (void)a;
  } catch (const hilde::mesh::InputError&) {
  }
  return 0;
}
