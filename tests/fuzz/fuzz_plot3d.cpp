// libFuzzer harness for the Plot3D grid reader (io/plot3d.hpp), built and run by run_fuzz.sh.
// Every input is parsed in memory as a 2D and as a 3D grid: the reader must either throw
// io::FormatError or return blocks; anything else (another exception, a sanitizer report, a leak,
// a timeout) is a finding. Blocks that were read are written back and re-read, which must give
// the same coordinates.
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string_view>

#include "hilde/io/plot3d.hpp"

namespace {

template <int D>
void check(std::string_view bytes) {
  std::vector<hilde::mesh::StructuredGrid<D>> blocks;
  try {
    blocks = hilde::io::read_plot3d_bytes<D>(bytes, "fuzz-input");
  } catch (const hilde::io::FormatError&) {
    return;  // the expected outcome for almost every input
  }
  std::stringstream ss;
  hilde::io::write_plot3d<D>(ss, blocks, hilde::io::Plot3dFormat{hilde::io::Plot3dEncoding::raw_binary,
                                                                  hilde::io::ByteOrder::big});
  const std::string written = ss.str();
  const auto again = hilde::io::read_plot3d_bytes<D>(written, "fuzz-rewrite");
  if (again.size() != blocks.size()) std::abort();
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    if (again[b].cells() != blocks[b].cells()) std::abort();
    const auto& x = blocks[b].coordinates();
    const auto& y = again[b].coordinates();
    for (std::size_t k = 0; k < x.size(); ++k)
      if (x.data()[k] != y.data()[k]) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  check<2>(bytes);
  check<3>(bytes);
  return 0;
}
