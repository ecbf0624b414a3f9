// Internals of the Plot3D reader: ASCII (formatted) files, whitespace-separated numbers with line
// tracking for error messages; Fortran "1.0D+00" exponents are accepted, repeat counts ("3*0.0")
// and non-finite values are not.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "hilde/core/types.hpp"
#include "hilde/io/detail/plot3d_common.hpp"
#include "hilde/io/format_error.hpp"
#include "hilde/io/plot3d_format.hpp"
#include "hilde/mesh/structured_grid.hpp"

namespace hilde::io::detail {

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }
inline bool is_text(char c) {
  const auto u = static_cast<unsigned char>(c);
  return is_space(c) || (u >= 0x20 && u < 0x7f);
}

/// Whitespace tokenizer that keeps line numbers and refuses non-text bytes.
class TextCursor {
 public:
  struct Token {
    std::string_view text;
    std::size_t line = 0;
  };
  TextCursor(std::string_view data, const std::string& source) : m_data(data), m_source(source) {}

  [[noreturn]] void fail(std::size_t line, const std::string& detail) const {
    throw FormatError(m_source, at_line(line), "ASCII Plot3D: " + detail);
  }
  [[nodiscard]] std::size_t line() const { return m_line; }
  [[nodiscard]] std::size_t remaining() const { return m_data.size() - m_pos; }

  /// Next whitespace-separated token; false at the end of the data.
  bool next(Token& t) {
    while (m_pos < m_data.size() && is_space(m_data[m_pos])) {
      if (m_data[m_pos] == '\n') ++m_line;
      ++m_pos;
    }
    if (m_pos == m_data.size()) return false;
    const std::size_t start = m_pos;
    while (m_pos < m_data.size() && !is_space(m_data[m_pos])) {
      const auto u = static_cast<unsigned char>(m_data[m_pos]);
      if (u < 0x20 || u >= 0x7f) {
        const char hex[] = "0123456789abcdef";
        fail(m_line, std::string("byte 0x") + hex[u >> 4] + hex[u & 15] + " at " + at_offset(m_pos) +
                         " is not text (binary data in an ASCII file?)");
      }
      ++m_pos;
    }
    t.text = m_data.substr(start, m_pos - start);
    t.line = m_line;
    return true;
  }

  static std::string shown(std::string_view s) {
    return "'" + std::string(s.substr(0, 40)) + (s.size() > 40 ? "...'" : "'");
  }

  std::int64_t integer(const Token& t, const std::string& what) const {
    std::string_view s = t.text;
    if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
    long long v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size())
      fail(t.line, "expected " + what + " (an integer), found " + shown(t.text));
    return v;
  }

  /// The finite number in t; what() names the value for an error message (built only then).
  template <class What>
  double real(const Token& t, const What& what) const {
    char buf[64];
    if (t.text.size() >= sizeof buf) fail(t.line, "expected " + what() + " (a number), found " + shown(t.text));
    std::size_t n = 0;
    for (char c : t.text) buf[n++] = (c == 'd' || c == 'D') ? 'e' : c;  // Fortran 1.0D+00
    const char* b = buf;
    if (n > 1 && buf[0] == '+' && buf[1] != '-' && buf[1] != '+') ++b;
    double v = 0;
    const auto r = std::from_chars(b, buf + n, v, std::chars_format::general);
    if (r.ec != std::errc() || r.ptr != buf + n) {
      const bool repeat = t.text.find('*') != std::string_view::npos;
      fail(t.line, "expected " + what() + " (a number), found " + shown(t.text) +
                       (repeat ? " (Fortran repeat counts are not supported)" : ""));
    }
    if (!std::isfinite(v)) fail(t.line, what() + " is " + shown(t.text) + ", not a finite number");
    return v;
  }

 private:
  std::string_view m_data;
  const std::string& m_source;
  std::size_t m_pos = 0;
  std::size_t m_line = 1;
};

/// " (...reads consistently as a <d>D file...)" when the text parses as a grid of the other
/// dimension; used only to improve an error message.
inline std::string ascii_dimension_hint(std::string_view data, int d) {
  const std::string name = "hint";
  TextCursor cur(data, name);
  TextCursor::Token t;
  try {
    if (!cur.next(t)) return {};
    const std::int64_t nb = cur.integer(t, "");
    if (nb < 1 || static_cast<std::uint64_t>(nb) > data.size()) return {};
    std::uint64_t values = 0;
    for (std::int64_t b = 0; b < nb; ++b) {
      std::uint64_t nodes = 1;
      for (int k = 0; k < d; ++k) {
        if (!cur.next(t)) return {};
        const std::int64_t n = cur.integer(t, "");
        if (n < 1 || !mul_within(nodes, static_cast<std::uint64_t>(n), data.size(), nodes)) return {};
      }
      if (!add_within(values, nodes * static_cast<std::uint64_t>(d), data.size(), values)) return {};
    }
    std::uint64_t count = 0;
    while (cur.next(t)) ++count;
    if (count != values) return {};
  } catch (const FormatError&) {
    return {};
  }
  return " (the file reads consistently as a " + std::to_string(d) + "D grid; use read_plot3d_" + std::to_string(d) +
         "d)";
}

template <int D>
std::vector<mesh::StructuredGrid<D>> parse_ascii(std::string_view data, const std::string& source, Plot3dFileInfo& info) {
  TextCursor cur(data, source);
  TextCursor::Token t;
  if (!cur.next(t)) cur.fail(cur.line(), "the file holds only whitespace, expected the block count");
  const std::int64_t nb = cur.integer(t, "the block count");
  if (nb < 1) cur.fail(t.line, "block count " + std::to_string(nb) + " must be >= 1");
  // k more tokens need at least 2k more bytes (a separator and a character each).
  if (static_cast<std::uint64_t>(nb) > cur.remaining() / (2 * D))
    cur.fail(t.line, "block count " + std::to_string(nb) + " is implausible: its " + std::to_string(D) +
                         " dimensions per block cannot fit in the " + std::to_string(cur.remaining()) +
                         " bytes that follow (truncated?)");
  const auto n_blocks = static_cast<std::size_t>(nb);
  std::vector<NodeDims<D>> dims(n_blocks);
  try {
    for (std::size_t b = 0; b < n_blocks; ++b)
      for (int d = 0; d < D; ++d) {
        const std::string what = std::string("dimension n") + axis_letter(d) + " of block " + std::to_string(b + 1);
        if (!cur.next(t))
          cur.fail(cur.line(), "the file ends where " + what + " was expected (" + std::to_string(D) +
                                   " integers per block: " + dimension_letters(D) + ")");
        const std::int64_t v = cur.integer(t, what);
        if (v < 2)
          cur.fail(t.line, what + " is " + std::to_string(v) +
                               "; every axis needs at least 2 nodes (one cell) in a structured block");
        dims[b][static_cast<std::size_t>(d)] = static_cast<std::uint64_t>(v);
      }
  } catch (const FormatError& e) {  // a 3D file read as 2D or vice versa often fails here
    const std::string hint = ascii_dimension_hint(data, 5 - D);
    if (hint.empty()) throw;
    throw FormatError(e.source(), e.location(), e.detail() + hint);
  }
  // Plausibility before allocating: every value needs >= 2 bytes.
  {
    const std::uint64_t limit = cur.remaining() / 2;
    std::uint64_t values = 0;
    bool ok = true;
    for (const auto& n : dims) {
      std::uint64_t v = D;
      for (int d = 0; d < D && ok; ++d) ok = mul_within(v, n[static_cast<std::size_t>(d)], limit, v);
      ok = ok && add_within(values, v, limit, values);
      if (!ok) break;
    }
    if (!ok)
      cur.fail(cur.line(), "the block dimensions call for " + total_values_text<D>(dims) +
                               " coordinate values, more than the " + std::to_string(cur.remaining()) +
                               " bytes left in the file can hold (truncated, or dimensions wrong?)" +
                               ascii_dimension_hint(data, 5 - D));
  }
  std::vector<mesh::StructuredGrid<D>> blocks;
  blocks.reserve(n_blocks);
  for (std::size_t b = 0; b < n_blocks; ++b) {
    mesh::StructuredGrid<D> g = make_grid<D>(dims[b]);
    Real* x = g.coordinates().data();
    const std::uint64_t nodes = node_count<D>(dims[b]);
    std::uint64_t index = 0;
    for_each_plot3d_value<D>(dims[b], [&](std::size_t off) {
      const char xyz[] = {'x', 'y', 'z'};
      if (!cur.next(t))
        cur.fail(cur.line(), "the file ends after " + std::to_string(index) + " of the " + std::to_string(D * nodes) +
                                 " coordinates of block " + std::to_string(b + 1) + " (" + dims_text<D>(dims[b]) +
                                 " nodes: all x, all y" + (D == 3 ? ", all z" : "") + ", i fastest)" +
                                 ascii_dimension_hint(data, 5 - D));
      x[off] = cur.real(t, [&] {
        return std::string(1, xyz[index / nodes]) + " of node " + std::to_string(index % nodes + 1) + " of block " +
               std::to_string(b + 1);
      });
      ++index;
    });
    blocks.push_back(std::move(g));
  }
  if (cur.next(t))
    cur.fail(t.line, "trailing data " + TextCursor::shown(t.text) + " after the last coordinate of block " +
                         std::to_string(n_blocks) + " (expected end of file)" + ascii_dimension_hint(data, 5 - D));
  info = {Plot3dEncoding::ascii, native_byte_order, 0, n_blocks};
  return blocks;
}

}  // namespace hilde::io::detail
