// Internals of the Plot3D reader and writer: binary files, Fortran unformatted (4-byte record
// markers around the block count, the dimensions, and each block's coordinates) and raw C-style
// streams, in either byte order, single or double precision on read. Every length is checked
// against the bytes left in the file before anything is allocated.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "hilde/core/types.hpp"
#include "hilde/io/detail/plot3d_common.hpp"
#include "hilde/io/format_error.hpp"
#include "hilde/io/plot3d_format.hpp"
#include "hilde/mesh/structured_grid.hpp"

namespace hilde::io::detail {

/// Bounds-checked reader of 4-byte integers and 4/8-byte reals in one byte order.
class BinaryCursor {
 public:
  BinaryCursor(std::string_view data, const std::string& source, ByteOrder order, Plot3dEncoding enc)
      : m_data(data), m_source(source), m_swap(order != native_byte_order),
        m_layout("as " + to_string(enc) + " " + to_string(order) + ": ") {}

  [[nodiscard]] std::size_t pos() const { return m_pos; }
  [[nodiscard]] std::size_t remaining() const { return m_data.size() - m_pos; }

  [[noreturn]] void fail(std::size_t offset, const std::string& detail) const {
    throw FormatError(m_source, at_offset(offset), m_layout + detail);
  }
  void need(std::size_t bytes, const std::string& what) const {
    if (remaining() < bytes)
      fail(m_pos, "expected " + what + " (" + std::to_string(bytes) + " bytes), but the file ends after " +
                      std::to_string(m_data.size()) + " bytes (truncated?)");
  }
  std::int32_t i32(const std::string& what) {
    need(4, what);
    std::uint32_t u;
    std::memcpy(&u, m_data.data() + m_pos, 4);
    m_pos += 4;
    if (m_swap) u = byteswap32(u);
    return static_cast<std::int32_t>(u);
  }
  /// A real of `bytes` (4 or 8) bytes; the caller has checked that it is there.
  double real(int bytes) {
    double v;
    if (bytes == 8) {
      std::uint64_t u;
      std::memcpy(&u, m_data.data() + m_pos, 8);
      if (m_swap) u = byteswap64(u);
      v = std::bit_cast<double>(u);
    } else {
      std::uint32_t u;
      std::memcpy(&u, m_data.data() + m_pos, 4);
      if (m_swap) u = byteswap32(u);
      v = static_cast<double>(std::bit_cast<float>(u));
    }
    m_pos += static_cast<std::size_t>(bytes);
    return v;
  }

  /// Opens a Fortran record: reads the leading marker and checks that payload and trailing
  /// marker fit in the file. Returns the payload length.
  std::size_t begin_record(const std::string& what) {
    const std::size_t at = m_pos;
    const std::int32_t m = i32("the leading record marker of the " + what);
    if (m < 0)
      fail(at, what + ": record marker " + std::to_string(m) +
                   " is negative (records split into subrecords, over 2 GiB, are not supported)");
    if (static_cast<std::size_t>(m) + 4 > remaining())
      fail(at, what + ": the record marker announces " + std::to_string(m) + " bytes, but only " +
                   std::to_string(remaining()) + " bytes follow it (truncated?)");
    return static_cast<std::size_t>(m);
  }
  void end_record(std::size_t length, std::size_t start, const std::string& what) {
    const std::size_t at = m_pos;
    const std::int32_t m = i32("the trailing record marker of the " + what);
    if (m < 0 || static_cast<std::size_t>(m) != length)
      fail(at, what + ": trailing record marker " + std::to_string(m) + " does not match the leading marker " +
                   std::to_string(length) + " at " + at_offset(start));
  }

 private:
  std::string_view m_data;
  const std::string& m_source;
  bool m_swap;
  std::string m_layout;
  std::size_t m_pos = 0;
};

/// Reads nb x D node dimensions (4-byte integers), each >= 2.
template <int D>
std::vector<NodeDims<D>> read_binary_dims(BinaryCursor& cur, std::size_t nb) {
  std::vector<NodeDims<D>> dims(nb);
  for (std::size_t b = 0; b < nb; ++b)
    for (int d = 0; d < D; ++d) {
      const std::size_t at = cur.pos();
      const std::string what = std::string("dimension n") + axis_letter(d) + " of block " + std::to_string(b + 1);
      const std::int32_t v = cur.i32(what);
      if (v < 2)
        cur.fail(at, what + " is " + std::to_string(v) +
                         "; every axis needs at least 2 nodes (one cell) in a structured block");
      dims[b][static_cast<std::size_t>(d)] = static_cast<std::uint64_t>(v);
    }
  return dims;
}

/// Checks that the coordinates of all blocks, at `min_bytes` per real plus `per_block` bytes of
/// record overhead, can fit in what is left of the file, before anything is allocated. Returns
/// the total node count.
template <int D>
std::uint64_t check_total_size(const BinaryCursor& cur, const std::vector<NodeDims<D>>& dims, std::uint64_t per_block) {
  const std::uint64_t limit = cur.remaining();
  std::uint64_t total_nodes = 0, need = 0;
  bool ok = true;
  for (const auto& n : dims) {
    std::uint64_t nodes = 1, bytes = 0;
    for (int d = 0; d < D && ok; ++d) ok = mul_within(nodes, n[static_cast<std::size_t>(d)], limit, nodes);
    ok = ok && mul_within(nodes, 4u * D, limit, bytes) && add_within(bytes, per_block, limit, bytes) &&
         add_within(need, bytes, limit, need);
    if (!ok) break;
    total_nodes += nodes;
  }
  if (!ok)
    cur.fail(cur.pos(), "the block dimensions call for " + total_values_text<D>(dims) +
                            " coordinate values, more than fit (even in single precision) in the " + std::to_string(limit) +
                            " bytes left in the file (truncated, or dimensions wrong?)");
  return total_nodes;
}

/// Reads the coordinates of one block stored at `prec` bytes per real.
template <int D>
mesh::StructuredGrid<D> read_binary_block(BinaryCursor& cur, const NodeDims<D>& n, int prec, std::size_t block) {
  mesh::StructuredGrid<D> g = make_grid<D>(n);
  Real* x = g.coordinates().data();
  const std::uint64_t nodes = node_count<D>(n);
  std::uint64_t index = 0;
  for_each_plot3d_value<D>(n, [&](std::size_t off) {
    const std::size_t at = cur.pos();
    const double v = cur.real(prec);
    if (!std::isfinite(v)) {
      const char xyz[] = {'x', 'y', 'z'};
      cur.fail(at, std::string("coordinate ") + xyz[index / nodes] + " of node " + std::to_string(index % nodes + 1) +
                       " of block " + std::to_string(block + 1) + " is not a finite number");
    }
    x[off] = v;
    ++index;
  });
  return g;
}

template <int D>
std::vector<mesh::StructuredGrid<D>> parse_fortran(std::string_view data, const std::string& source, ByteOrder order,
                                                   Plot3dFileInfo& info) {
  BinaryCursor cur(data, source, order, Plot3dEncoding::fortran_binary);
  std::size_t start = cur.pos();
  std::size_t len = cur.begin_record("block count record");
  if (len != 4)
    cur.fail(start, "the block count record holds " + std::to_string(len) + " bytes, expected 4 (one 4-byte integer)");
  const std::size_t at_nb = cur.pos();
  const std::int32_t nb = cur.i32("the block count");
  cur.end_record(len, start, "block count record");
  const std::uint64_t dims_bytes = static_cast<std::uint64_t>(nb > 0 ? nb : 0) * D * 4;
  if (nb < 1) cur.fail(at_nb, "block count " + std::to_string(nb) + " must be >= 1");
  if (dims_bytes + 8 > cur.remaining())
    cur.fail(at_nb, "block count " + std::to_string(nb) + " is implausible: the dimensions alone need " +
                        std::to_string(dims_bytes + 8) + " bytes, but only " + std::to_string(cur.remaining()) +
                        " bytes follow (truncated?)");
  const auto n_blocks = static_cast<std::size_t>(nb);

  start = cur.pos();
  len = cur.begin_record("block dimensions record");
  if (len != dims_bytes) {
    std::string hint;
    if (len == n_blocks * (5 - D) * 4)
      hint = "; this looks like a " + std::to_string(5 - D) + "D file (use read_plot3d_" + std::to_string(5 - D) + "d)";
    cur.fail(start, "the block dimensions record holds " + std::to_string(len) + " bytes, expected " +
                        std::to_string(dims_bytes) + " (" + std::to_string(nb) + " blocks x " + std::to_string(D) +
                        " dimensions x 4 bytes)" + hint);
  }
  const std::vector<NodeDims<D>> dims = read_binary_dims<D>(cur, n_blocks);
  cur.end_record(len, start, "block dimensions record");
  check_total_size<D>(cur, dims, 8);

  std::vector<mesh::StructuredGrid<D>> blocks;
  blocks.reserve(n_blocks);
  int precision = 0;
  for (std::size_t b = 0; b < n_blocks; ++b) {
    const std::string what = "coordinate record of block " + std::to_string(b + 1);
    start = cur.pos();
    len = cur.begin_record(what);
    const std::uint64_t nodes = node_count<D>(dims[b]);
    const std::uint64_t single = nodes * D * 4;  // bounded by the file size (check_total_size)
    int prec = 0;
    if (len == 2 * single) prec = 8;
    else if (len == single) prec = 4;
    else if (len == 2 * single + 4 * nodes || len == single + 4 * nodes)
      cur.fail(start, what + " holds " + std::to_string(len) +
                          " bytes, room for coordinates plus iblank; iblank files are not supported");
    else
      cur.fail(start, what + " (" + dims_text<D>(dims[b]) + " nodes) holds " + std::to_string(len) +
                          " bytes, expected " + std::to_string(single) + " (single) or " + std::to_string(2 * single) +
                          " (double precision)");
    if (precision != 0 && prec != precision)
      cur.fail(start, what + " is in " + (prec == 8 ? "double" : "single") + " precision, block 1 in " +
                          (precision == 8 ? "double" : "single") + "; mixed precision is not supported");
    precision = prec;
    blocks.push_back(read_binary_block<D>(cur, dims[b], prec, b));
    cur.end_record(len, start, what);
  }
  if (cur.remaining() != 0)
    cur.fail(cur.pos(), std::to_string(cur.remaining()) + " bytes of trailing data after the last block (expected end of file)");
  info = {Plot3dEncoding::fortran_binary, order, precision, n_blocks};
  return blocks;
}

template <int D>
std::vector<mesh::StructuredGrid<D>> parse_raw(std::string_view data, const std::string& source, ByteOrder order,
                                               Plot3dFileInfo& info) {
  BinaryCursor cur(data, source, order, Plot3dEncoding::raw_binary);
  const std::int32_t nb = cur.i32("the block count");
  if (nb < 1) cur.fail(0, "block count " + std::to_string(nb) + " must be >= 1");
  const std::uint64_t dims_bytes = static_cast<std::uint64_t>(nb) * D * 4;
  if (dims_bytes > cur.remaining())
    cur.fail(0, "block count " + std::to_string(nb) + " is implausible: the dimensions alone need " +
                    std::to_string(dims_bytes) + " bytes, but only " + std::to_string(cur.remaining()) + " bytes follow (truncated?)");
  const auto n_blocks = static_cast<std::size_t>(nb);
  const std::vector<NodeDims<D>> dims = read_binary_dims<D>(cur, n_blocks);
  const std::uint64_t nodes = check_total_size<D>(cur, dims, 0);
  const std::uint64_t single = nodes * D * 4, rest = cur.remaining();
  int prec = 0;
  if (rest == 2 * single) prec = 8;
  else if (rest == single) prec = 4;
  else if (rest == 2 * single + 4 * nodes || rest == single + 4 * nodes)
    cur.fail(cur.pos(), std::to_string(rest) + " bytes follow the dimensions, room for coordinates plus iblank; "
                        "iblank files are not supported");
  else
    cur.fail(cur.pos(), std::to_string(rest) + " bytes follow the block dimensions, expected exactly " +
                            std::to_string(single) + " (single) or " + std::to_string(2 * single) +
                            " (double precision) for " + std::to_string(nodes) + " nodes x " + std::to_string(D) +
                            " coordinates");
  std::vector<mesh::StructuredGrid<D>> blocks;
  blocks.reserve(n_blocks);
  for (std::size_t b = 0; b < n_blocks; ++b) blocks.push_back(read_binary_block<D>(cur, dims[b], prec, b));
  info = {Plot3dEncoding::raw_binary, order, prec, n_blocks};
  return blocks;
}

class BinarySink {
 public:
  explicit BinarySink(ByteOrder order) : m_swap(order != native_byte_order) {}
  void i32(std::int64_t v) {
    auto u = static_cast<std::uint32_t>(static_cast<std::int32_t>(v));
    if (m_swap) u = byteswap32(u);
    append(&u, 4);
  }
  void f64(double v) {
    auto u = std::bit_cast<std::uint64_t>(v);
    if (m_swap) u = byteswap64(u);
    append(&u, 8);
  }
  void flush_to(std::ostream& out) {
    out.write(m_buf.data(), static_cast<std::streamsize>(m_buf.size()));
    m_buf.clear();
  }

 private:
  void append(const void* p, std::size_t n) { m_buf.append(static_cast<const char*>(p), n); }
  bool m_swap;
  std::string m_buf;
};

}  // namespace hilde::io::detail
