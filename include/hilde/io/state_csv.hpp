// Cell-centred state of a Cartesian block as CSV (x[, y[, z]], rho, velocity, p per interior cell):
// what a driver writes when a run stops on a non-physical state, so the last good state is kept.
#pragma once

#include <array>
#include <fstream>
#include <stdexcept>
#include <string>

#include <Eigen/Core>
#include <fmt/format.h>

#include "hilde/core/types.hpp"
#include "hilde/mesh/cartesian_grid.hpp"
#include "hilde/field/block_field.hpp"

namespace hilde::io {

/// Writes the interior cells of `u` on `grid` with gas model `gas` to `path`; the first line is a
/// comment with the time. Throws std::runtime_error naming the path when it cannot be written.
template <int D, class Gas>
void write_state_csv(const std::string& path, const mesh::CartesianGrid<D>& grid, const field::BlockField<D>& u,
                     const Gas& gas, Real time) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot open '" + path + "' for writing");
  f << fmt::format("# t = {:.17g}\n", time);
  static const char* axes[3] = {"x", "y", "z"};
  static const char* vel[3] = {"u", "v", "w"};
  for (int d = 0; d < D; ++d) f << axes[d] << ',';
  f << "rho";
  for (int d = 0; d < D; ++d) f << ',' << vel[d];
  f << ",p\n";
  field::for_each_cell<D>(grid.cells(), [&](const std::array<Index, D>& i) {
    const auto w = gas.to_primitive(Eigen::Map<const typename Gas::Conserved>(u.cell(i)));
    const auto x = grid.center(i);
    std::string line;
    for (int d = 0; d < D; ++d) line += fmt::format("{:.17g},", x[d]);
    line += fmt::format("{:.17g}", w.rho);
    for (int d = 0; d < D; ++d) line += fmt::format(",{:.17g}", w.u[d]);
    line += fmt::format(",{:.17g}\n", w.p);
    f << line;
  });
  if (!f) throw std::runtime_error("error while writing '" + path + "'");
}

}  // namespace hilde::io
