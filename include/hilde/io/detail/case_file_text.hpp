// Text helpers of the case-file reader (io/case_file.hpp): number and string rendering for
// messages and documentation, dotted-key handling, the edit distance behind "did you mean", and
// the nesting pre-scan that keeps toml11's recursive parser away from hostile input.
#pragma once

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <toml.hpp>

namespace hilde::io::detail {

/// Shortest text that reads back to the same double ("0.7", "1e+06", "inf").
inline std::string format_real(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  return res.ec == std::errc{} ? std::string(buf, res.ptr) : std::string("?");
}

/// TOML basic-string literal of `s`: quotes, backslash-escapes and \uXXXX for control characters.
inline std::string quote(std::string_view s) {
  static constexpr char hex[] = "0123456789ABCDEF";
  std::string o = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (u < 0x20 || u == 0x7F) {
      o += "\\u00";
      o += hex[u >> 4];
      o += hex[u & 0xF];
    } else {
      o += c;
    }
  }
  return o + "\"";
}

inline bool is_bare_key(std::string_view k) {
  if (k.empty()) return false;
  return std::all_of(k.begin(), k.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

/// One component of a dotted key as written in TOML: bare when possible, quoted otherwise.
inline std::string key_component(std::string_view k) { return is_bare_key(k) ? std::string(k) : quote(k); }

/// "flow.mach" -> {"flow", "mach"}. Keys come from the driver, so a malformed one is a logic_error.
inline std::vector<std::string> split_key(std::string_view key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    const std::string_view part = key.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start);
    if (!is_bare_key(part))
      throw std::logic_error("case-file key '" + std::string(key) +
                             "' is malformed: components must be non-empty [A-Za-z0-9_-]");
    parts.emplace_back(part);
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return parts;
}

/// "a string", "an integer", ... for "expected X, got Y".
inline std::string type_phrase(const toml::value& v) {
  switch (v.type()) {
    case toml::value_t::boolean: return "a boolean";
    case toml::value_t::integer: return "an integer";
    case toml::value_t::floating: return "a floating-point number";
    case toml::value_t::string: return "a string";
    case toml::value_t::offset_datetime:
    case toml::value_t::local_datetime:
    case toml::value_t::local_date:
    case toml::value_t::local_time: return "a date/time";
    case toml::value_t::array: return "an array";
    case toml::value_t::table: return "a table";
    case toml::value_t::empty: break;
  }
  return "nothing";
}

/// " (value)" for scalars, shortened to about 60 characters; empty for arrays, tables, dates.
inline std::string value_suffix(const toml::value& v) {
  std::string text;
  if (v.is_boolean()) text = v.as_boolean(std::nothrow) ? "true" : "false";
  else if (v.is_integer()) text = std::to_string(v.as_integer(std::nothrow));
  else if (v.is_floating()) text = format_real(v.as_floating(std::nothrow));
  else if (v.is_string()) {
    std::string_view s = v.as_string(std::nothrow).str;
    bool cut = false;
    if (s.size() > 60) {
      std::size_t n = 57;
      while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;  // keep UTF-8 whole
      s = s.substr(0, n);
      cut = true;
    }
    text = quote(s) + (cut ? "..." : "");
  } else {
    return "";
  }
  return " (" + text + ")";
}

/// Levenshtein distance of a and b, or `cap` if it is at least `cap`.
inline std::size_t edit_distance(std::string_view a, std::string_view b, std::size_t cap) {
  const std::size_t diff = a.size() > b.size() ? a.size() - b.size() : b.size() - a.size();
  if (diff >= cap) return cap;
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return std::min(prev[b.size()], cap);
}

/// Offset of the first byte that is not part of well-formed UTF-8 (RFC 3629: no overlong forms,
/// no surrogates, nothing above U+10FFFF), or npos. toml11 3.7 reads out of bounds when it meets
/// invalid UTF-8 inside a string, so the reader checks the whole text first; TOML requires UTF-8.
inline std::size_t first_invalid_utf8(std::string_view t) {
  const auto byte = [&t](std::size_t i) { return static_cast<unsigned char>(t[i]); };
  const auto tail = [&](std::size_t i, unsigned lo = 0x80, unsigned hi = 0xBF) {
    return i < t.size() && byte(i) >= lo && byte(i) <= hi;
  };
  std::size_t i = 0;
  while (i < t.size()) {
    const unsigned c = byte(i);
    std::size_t n = 0;
    if (c <= 0x7F) n = 1;
    else if (c >= 0xC2 && c <= 0xDF) n = tail(i + 1) ? 2 : 0;
    else if (c >= 0xE0 && c <= 0xEF) {
      const unsigned lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;
      n = tail(i + 1, lo, hi) && tail(i + 2) ? 3 : 0;
    } else if (c >= 0xF0 && c <= 0xF4) {
      const unsigned lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;
      n = tail(i + 1, lo, hi) && tail(i + 2) && tail(i + 3) ? 4 : 0;
    }
    if (n == 0) return i;
    i += n;
  }
  return std::string_view::npos;
}

struct NestingScan {
  bool too_deep = false;
  std::size_t line = 0;  ///< 1-based line where the limit was passed
};

/// Bracket depth of arrays, inline tables and table headers outside strings and comments. It
/// follows TOML's string and comment rules closely enough that wherever toml11 would recurse,
/// this scan counts at least as deep (a disagreement is a syntax error toml11 stops at).
inline NestingScan scan_nesting(std::string_view t, std::size_t limit) {
  enum class State { normal, comment, basic, literal, ml_basic, ml_literal };
  State st = State::normal;
  std::size_t depth = 0;
  std::size_t line = 1;
  const auto run_of = [&t](std::size_t i, char q) {
    std::size_t n = 0;
    while (i + n < t.size() && t[i + n] == q) ++n;
    return n;
  };
  for (std::size_t i = 0; i < t.size(); ++i) {
    const char c = t[i];
    if (c == '\n') ++line;
    switch (st) {
      case State::normal:
        if (c == '#') {
          st = State::comment;
        } else if (c == '"' || c == '\'') {
          const bool ml = run_of(i, c) >= 3;
          st = c == '"' ? (ml ? State::ml_basic : State::basic) : (ml ? State::ml_literal : State::literal);
          if (ml) i += 2;
        } else if (c == '[' || c == '{') {
          if (++depth > limit) return {true, line};
        } else if ((c == ']' || c == '}') && depth > 0) {
          --depth;
        }
        break;
      case State::comment:
        if (c == '\n') st = State::normal;
        break;
      case State::basic:
      case State::literal:
        if (c == '\n' || c == (st == State::basic ? '"' : '\'')) st = State::normal;
        else if (st == State::basic && c == '\\' && i + 1 < t.size() && t[i + 1] != '\n') ++i;
        break;
      case State::ml_basic:
      case State::ml_literal: {
        const char q = st == State::ml_basic ? '"' : '\'';
        if (st == State::ml_basic && c == '\\' && i + 1 < t.size()) {
          if (t[i + 1] == '\n') ++line;
          ++i;
        } else if (c == q) {
          const std::size_t n = run_of(i, q);
          if (n >= 3) st = State::normal;  // up to two quotes before the closing three belong to the text
          i += n - 1;
        }
        break;
      }
    }
  }
  return {};
}

/// Some value inside the interval (the placeholder of a required key in documentation mode).
inline double sample_in(double low, double high, bool open_low, bool open_high) {
  const bool has_low = std::isfinite(low), has_high = std::isfinite(high);
  if (has_low && has_high) return open_low || open_high ? 0.5 * low + 0.5 * high : low;
  if (has_low) return open_low ? low + 1.0 : low;
  if (has_high) return open_high ? high - 1.0 : high;
  return 0.0;
}

}  // namespace hilde::io::detail
