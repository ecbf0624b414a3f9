// Internals of the Plot3D reader and writer shared by the binary and ASCII paths: overflow-safe
// size arithmetic, byte swapping, and the map between Plot3D value order (coordinate slowest, then
// k, j, i fastest) and StructuredGrid storage (last axis fastest, coordinate innermost).
#pragma once

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "hilde/core/types.hpp"
#include "hilde/io/plot3d_format.hpp"
#include "hilde/mesh/structured_grid.hpp"

namespace hilde::io::detail {

inline std::string at_offset(std::size_t off) { return "byte offset " + std::to_string(off); }
inline std::string at_line(std::size_t line) { return "line " + std::to_string(line); }
inline std::string dimension_letters(int d) { return d == 2 ? "ni x nj" : "ni x nj x nk"; }
inline constexpr char axis_letter(int c) { return c == 0 ? 'i' : (c == 1 ? 'j' : 'k'); }

/// out = a * b when the product stays <= limit; false otherwise (no overflow either way).
inline bool mul_within(std::uint64_t a, std::uint64_t b, std::uint64_t limit, std::uint64_t& out) {
  if (b != 0 && a > limit / b) return false;
  out = a * b;
  return out <= limit;
}
/// out = a + b when the sum stays <= limit.
inline bool add_within(std::uint64_t a, std::uint64_t b, std::uint64_t limit, std::uint64_t& out) {
  if (a > limit || b > limit - a) return false;
  out = a + b;
  return true;
}

inline std::uint32_t byteswap32(std::uint32_t v) {
  return (v >> 24) | ((v >> 8) & 0x0000ff00u) | ((v << 8) & 0x00ff0000u) | (v << 24);
}
inline std::uint64_t byteswap64(std::uint64_t v) {
  return (static_cast<std::uint64_t>(byteswap32(static_cast<std::uint32_t>(v))) << 32) |
         byteswap32(static_cast<std::uint32_t>(v >> 32));
}

/// Node counts of one block along i, j (, k).
template <int D>
using NodeDims = std::array<std::uint64_t, D>;

template <int D>
std::uint64_t node_count(const NodeDims<D>& n) {
  std::uint64_t t = 1;
  for (int d = 0; d < D; ++d) t *= n[d];
  return t;
}

template <int D>
std::string dims_text(const NodeDims<D>& n) {
  std::string s;
  for (int d = 0; d < D; ++d) s += (d ? " x " : "") + std::to_string(n[d]);
  return s;
}

/// D x (total node count) as text, for messages ("more than 2^64" when it overflows).
template <int D>
std::string total_values_text(const std::vector<NodeDims<D>>& dims) {
  constexpr std::uint64_t big = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t values = 0;
  for (const auto& n : dims) {
    std::uint64_t v = D;
    for (int d = 0; d < D; ++d)
      if (!mul_within(v, n[static_cast<std::size_t>(d)], big, v)) return "more than 2^64";
    if (!add_within(values, v, big, values)) return "more than 2^64";
  }
  return std::to_string(values);
}

template <int D>
mesh::StructuredGrid<D> make_grid(const NodeDims<D>& n) {
  std::array<Index, D> cells;
  for (int d = 0; d < D; ++d) cells[d] = static_cast<Index>(n[d]) - 1;
  return mesh::StructuredGrid<D>(cells);
}

/// Calls f(offset) for every coordinate of a block in Plot3D order (coordinate slowest, then k, j,
/// and i fastest), where offset is the position of that value in StructuredGrid's storage.
template <int D, class F>
void for_each_plot3d_value(const NodeDims<D>& n, F&& f) {
  const auto ni = static_cast<std::size_t>(n[0]), nj = static_cast<std::size_t>(n[1]);
  const std::size_t nk = D == 3 ? static_cast<std::size_t>(n[D - 1]) : 1;
  for (std::size_t c = 0; c < D; ++c)
    for (std::size_t k = 0; k < nk; ++k)
      for (std::size_t j = 0; j < nj; ++j)
        for (std::size_t i = 0; i < ni; ++i) f(((i * nj + j) * nk + k) * D + c);
}

template <int D>
NodeDims<D> checked_node_dims(const mesh::StructuredGrid<D>& g, std::size_t b) {
  NodeDims<D> n;
  for (int d = 0; d < D; ++d) {
    if (g.cells(d) < 1)
      throw std::invalid_argument("write_plot3d: block " + std::to_string(b + 1) + " has no cells along axis " +
                                  std::to_string(d));
    if (g.nodes(d) > std::numeric_limits<std::int32_t>::max())
      throw std::invalid_argument("write_plot3d: block " + std::to_string(b + 1) +
                                  " has too many nodes for a 4-byte Plot3D dimension");
    n[static_cast<std::size_t>(d)] = static_cast<std::uint64_t>(g.nodes(d));
  }
  const Real* x = g.coordinates().data();
  for (std::size_t k = 0, e = g.coordinates().size(); k < e; ++k)
    if (!std::isfinite(x[k]))
      throw std::invalid_argument("write_plot3d: block " + std::to_string(b + 1) + " has a non-finite coordinate");
  return n;
}

inline void put_real_text(std::string& s, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest form that reads back exactly
  s.append(buf, r.ptr);
}

}  // namespace hilde::io::detail
