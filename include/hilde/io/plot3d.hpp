// Plot3D multi-block grid files (whole format, no iblank), 2D and 3D. The layout is the one of the
// PLOT3D User's Manual (Walatka, Buning, Pierce, Elson; NASA TM-101067, 1990): the block count, the
// node dimensions of every block, then per block all x, all y (, all z), i fastest. Reading detects
// ASCII, Fortran unformatted (4-byte record markers) or raw C binary, the byte order and the
// precision, and validates every size against the file length; writing is double precision in a
// chosen encoding and byte order. Detection rules and error behaviour: docs/io.md.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <iterator>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "hilde/io/detail/plot3d_ascii.hpp"
#include "hilde/io/detail/plot3d_binary.hpp"
#include "hilde/io/detail/plot3d_common.hpp"
#include "hilde/io/format_error.hpp"
#include "hilde/io/plot3d_format.hpp"
#include "hilde/mesh/structured_grid.hpp"

namespace hilde::io {

/// Parses a whole Plot3D grid file held in memory; `source` names it in error messages.
/// \tparam D 2 or 3
/// Throws FormatError for malformed content; `info`, when given, receives what was detected.
template <int D>
std::vector<mesh::StructuredGrid<D>> read_plot3d_bytes(std::string_view data, const std::string& source,
                                                       Plot3dFileInfo* info = nullptr) {
  static_assert(D == 2 || D == 3, "Plot3D grids are 2D or 3D");
  Plot3dFileInfo found;
  if (data.empty()) throw FormatError(source, detail::at_offset(0), "empty file, expected a Plot3D grid");
  bool text = true;
  for (std::size_t k = 0; k < std::min<std::size_t>(4, data.size()); ++k) text = text && detail::is_text(data[k]);
  if (text) {
    auto blocks = detail::parse_ascii<D>(data, source, found);
    if (info) *info = found;
    return blocks;
  }
  if (data.size() < 4)
    throw FormatError(source, detail::at_offset(0),
                      "only " + std::to_string(data.size()) + " bytes of binary data, too short for a Plot3D grid");
  // Candidate layouts: a leading Fortran marker of 4 (the block count record), or a block count
  // whose dimensions fit in the file, each in either byte order. Fortran first: it is the more
  // common flavour and its markers make it unambiguous.
  struct Candidate {
    Plot3dEncoding encoding;
    ByteOrder order;
  };
  std::vector<Candidate> candidates;
  std::uint32_t first;
  std::memcpy(&first, data.data(), 4);
  const ByteOrder orders[] = {ByteOrder::little, ByteOrder::big};
  for (ByteOrder o : orders) {
    const std::uint32_t v = o == native_byte_order ? first : detail::byteswap32(first);
    if (v == 4) candidates.push_back({Plot3dEncoding::fortran_binary, o});
  }
  for (ByteOrder o : orders) {
    const std::uint32_t v = o == native_byte_order ? first : detail::byteswap32(first);
    if (v >= 1 && v <= std::numeric_limits<std::int32_t>::max() && static_cast<std::uint64_t>(v) * D * 4 <= data.size() - 4)
      candidates.push_back({Plot3dEncoding::raw_binary, o});
  }
  if (candidates.empty()) {
    const char hex[] = "0123456789abcdef";
    std::string bytes;
    for (int k = 0; k < 4; ++k) {
      const auto u = static_cast<unsigned char>(data[static_cast<std::size_t>(k)]);
      bytes += std::string(k ? " " : "") + hex[u >> 4] + hex[u & 15];
    }
    throw FormatError(source, detail::at_offset(0),
                      "not a Plot3D grid: the first 4 bytes (" + bytes +
                          ") are neither a Fortran record marker of 4 nor a block count whose " + std::to_string(D) +
                          "D dimensions fit in the file, in either byte order");
  }
  std::string errors;
  std::string location;
  for (const Candidate& c : candidates) {
    try {
      auto blocks = c.encoding == Plot3dEncoding::fortran_binary ? detail::parse_fortran<D>(data, source, c.order, found)
                                                                 : detail::parse_raw<D>(data, source, c.order, found);
      if (info) *info = found;
      return blocks;
    } catch (const FormatError& e) {
      if (errors.empty()) {
        location = e.location();
        errors = e.detail();
      } else {
        errors += "; " + e.location() + ": " + e.detail();  // the other interpretations tried
      }
    }
  }
  throw FormatError(source, location, errors);
}

/// Reads a Plot3D grid from a stream (the whole rest of it); `source` names it in errors.
template <int D>
std::vector<mesh::StructuredGrid<D>> read_plot3d(std::istream& in, const std::string& source,
                                                 Plot3dFileInfo* info = nullptr) {
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error("error while reading Plot3D data from '" + source + "'");
  return read_plot3d_bytes<D>(data, source, info);
}

/// Reads a Plot3D grid file; throws std::runtime_error if it cannot be opened, FormatError if
/// its content is not a valid D-dimensional whole-format Plot3D grid.
template <int D>
std::vector<mesh::StructuredGrid<D>> read_plot3d(const std::string& path, Plot3dFileInfo* info = nullptr) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw std::runtime_error("cannot read Plot3D file '" + path + "': it is a directory");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot open Plot3D file '" + path + "' for reading");
  return read_plot3d<D>(f, path, info);
}

inline std::vector<mesh::StructuredGrid<2>> read_plot3d_2d(const std::string& path, Plot3dFileInfo* info = nullptr) {
  return read_plot3d<2>(path, info);
}
inline std::vector<mesh::StructuredGrid<3>> read_plot3d_3d(const std::string& path, Plot3dFileInfo* info = nullptr) {
  return read_plot3d<3>(path, info);
}

/// Writes blocks as a multi-block whole-format Plot3D grid (double precision). Throws
/// std::invalid_argument for an empty block list, an empty block or a non-finite coordinate.
template <int D>
void write_plot3d(std::ostream& out, const std::vector<mesh::StructuredGrid<D>>& blocks, const Plot3dFormat& format = {}) {
  static_assert(D == 2 || D == 3, "Plot3D grids are 2D or 3D");
  if (blocks.empty()) throw std::invalid_argument("write_plot3d: no blocks to write");
  if (blocks.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max() / (D * 4)))
    throw std::invalid_argument("write_plot3d: too many blocks");
  std::vector<detail::NodeDims<D>> dims;
  for (std::size_t b = 0; b < blocks.size(); ++b) dims.push_back(detail::checked_node_dims<D>(blocks[b], b));
  const auto nb = static_cast<std::int64_t>(blocks.size());

  if (format.encoding == Plot3dEncoding::ascii) {
    std::string s = std::to_string(nb) + "\n";
    for (const auto& n : dims) {
      for (int d = 0; d < D; ++d) {
        if (d) s += ' ';
        s += std::to_string(n[static_cast<std::size_t>(d)]);  // (not "x" + string&&: g++ 12 warns -Wrestrict)
      }
      s += "\n";
    }
    out << s;
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      s.clear();
      const Real* x = blocks[b].coordinates().data();
      const std::uint64_t nodes = detail::node_count<D>(dims[b]);
      std::uint64_t k = 0;
      detail::for_each_plot3d_value<D>(dims[b], [&](std::size_t off) {
        detail::put_real_text(s, x[off]);
        ++k;
        s += (k % 4 == 0 || k % nodes == 0) ? '\n' : ' ';  // 4 per line, each coordinate on new lines
      });
      out << s;
    }
    return;
  }

  const bool fortran = format.encoding == Plot3dEncoding::fortran_binary;
  detail::BinarySink sink(format.byte_order);
  if (fortran) sink.i32(4);
  sink.i32(nb);
  if (fortran) {
    sink.i32(4);
    sink.i32(nb * D * 4);
  }
  for (const auto& n : dims)
    for (int d = 0; d < D; ++d) sink.i32(static_cast<std::int64_t>(n[static_cast<std::size_t>(d)]));
  if (fortran) sink.i32(nb * D * 4);
  sink.flush_to(out);
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const std::uint64_t bytes = detail::node_count<D>(dims[b]) * D * 8;
    if (fortran && bytes > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max()))
      throw std::invalid_argument("write_plot3d: block " + std::to_string(b + 1) +
                                  " is too large for a Fortran record with 4-byte markers; use raw_binary");
    if (fortran) sink.i32(static_cast<std::int64_t>(bytes));
    const Real* x = blocks[b].coordinates().data();
    detail::for_each_plot3d_value<D>(dims[b], [&](std::size_t off) { sink.f64(x[off]); });
    if (fortran) sink.i32(static_cast<std::int64_t>(bytes));
    sink.flush_to(out);
  }
}

/// Writes blocks to the file `path`; throws std::runtime_error naming it if that fails.
template <int D>
void write_plot3d(const std::string& path, const std::vector<mesh::StructuredGrid<D>>& blocks,
                  const Plot3dFormat& format = {}) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw std::runtime_error("cannot open Plot3D file '" + path + "' for writing");
  write_plot3d<D>(f, blocks, format);
  f.close();
  if (!f) throw std::runtime_error("error while writing Plot3D file '" + path + "'");
}

/// Single-block convenience overload.
template <int D>
void write_plot3d(const std::string& path, const mesh::StructuredGrid<D>& block, const Plot3dFormat& format = {}) {
  write_plot3d<D>(path, std::vector<mesh::StructuredGrid<D>>{block}, format);
}

}  // namespace hilde::io
