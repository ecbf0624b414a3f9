// The value types of the case-file accessors (io/case_file.hpp): the allowed range of a real or an
// integer, the allowed length of a list, the `required` marker, and the documentation of one key
// with its Markdown table (what `<driver> --list-keys` prints and docs/cases.md holds).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "hilde/io/detail/case_file_text.hpp"

namespace hilde::io {

/// Allowed interval of a real value; infinite bounds mean "unbounded". Values must be finite in
/// any case. Written with designated initializers: `Range{.low = 0, .high = 5, .open_low = true}`.
struct Range {
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  bool open_low = false;
  bool open_high = false;

  [[nodiscard]] static Range any() { return {}; }
  [[nodiscard]] static Range positive() { return {.low = 0.0, .open_low = true}; }
  [[nodiscard]] static Range non_negative() { return {.low = 0.0}; }
  [[nodiscard]] static Range closed(double lo, double hi) { return {.low = lo, .high = hi}; }

  [[nodiscard]] bool contains(double x) const {
    if (!std::isfinite(x)) return false;
    const bool above = open_low ? x > low : x >= low;
    const bool below = open_high ? x < high : x <= high;
    return above && below;
  }
  [[nodiscard]] bool unbounded() const {
    return low == -std::numeric_limits<double>::infinity() && high == std::numeric_limits<double>::infinity();
  }
  /// Interval notation, e.g. "(0, 5]" or "[0, inf)".
  [[nodiscard]] std::string describe() const {
    return std::string(open_low || low == -std::numeric_limits<double>::infinity() ? "(" : "[") +
           detail::format_real(low) + ", " + detail::format_real(high) +
           (open_high || high == std::numeric_limits<double>::infinity() ? ")" : "]");
  }
};

/// Allowed closed interval of an integer value.
struct IntRange {
  std::int64_t low = std::numeric_limits<std::int64_t>::min();
  std::int64_t high = std::numeric_limits<std::int64_t>::max();

  [[nodiscard]] static IntRange any() { return {}; }
  [[nodiscard]] static IntRange at_least(std::int64_t lo) { return {.low = lo}; }
  [[nodiscard]] static IntRange closed(std::int64_t lo, std::int64_t hi) { return {.low = lo, .high = hi}; }

  [[nodiscard]] bool contains(std::int64_t x) const { return x >= low && x <= high; }
  [[nodiscard]] bool unbounded() const {
    return low == std::numeric_limits<std::int64_t>::min() && high == std::numeric_limits<std::int64_t>::max();
  }
  /// "[1, 100]", "[1, inf)", or "any".
  [[nodiscard]] std::string describe() const {
    const bool no_low = low == std::numeric_limits<std::int64_t>::min();
    const bool no_high = high == std::numeric_limits<std::int64_t>::max();
    if (no_low && no_high) return "any";
    return (no_low ? std::string("(-inf") : "[" + std::to_string(low)) + ", " +
           (no_high ? std::string("inf)") : std::to_string(high) + "]");
  }
};

/// Allowed number of entries of a list.
struct ListLength {
  std::size_t low = 0;
  std::size_t high = std::numeric_limits<std::size_t>::max();

  [[nodiscard]] static ListLength any() { return {}; }
  [[nodiscard]] static ListLength exactly(std::size_t n) { return {.low = n, .high = n}; }
  [[nodiscard]] static ListLength at_least(std::size_t n) { return {.low = n}; }

  [[nodiscard]] bool contains(std::size_t n) const { return n >= low && n <= high; }
  [[nodiscard]] std::string describe() const {
    if (low == high) return std::to_string(low) + (low == 1 ? " entry" : " entries");
    if (high == std::numeric_limits<std::size_t>::max())
      return "at least " + std::to_string(low) + (low == 1 ? " entry" : " entries");
    return std::to_string(low) + " to " + std::to_string(high) + " entries";
  }
};

/// Marker for a key without default: `cf.real("flow.mach", Range::positive(), io::required, ...)`.
/// Only constructible from its tag, so that `{}` means "empty default list", never "required".
struct Required {
  struct Tag {};
  explicit constexpr Required(Tag) {}
};
inline constexpr Required required{Required::Tag{}};

/// One key as an accessor declared it: what --list-keys prints and docs/cases.md tabulates.
struct KeyDoc {
  std::string key;            ///< dotted key, e.g. "flow.mach"
  std::string type;           ///< "real", "integer", "boolean", "string", "path", "choice", "real list"
  bool required = false;      ///< true: no default
  std::string default_value;  ///< the default as TOML text ("0.7", "\"lde\"", "[]"); empty if required
  std::string constraint;     ///< range, allowed choices or list length; empty if none
  std::string description;    ///< what the key means, unit last in brackets: "chord length [m]"
};

/// The keys as a Markdown table (key | type | default | allowed | description), one row per key.
[[nodiscard]] inline std::string key_table_markdown(const std::vector<KeyDoc>& keys) {
  const auto cell = [](const std::string& s) {
    std::string o;
    for (const char c : s) {
      if (c == '|') o += "\\|";
      else if (c == '\n') o += ' ';
      else o += c;
    }
    return o;
  };
  std::string out = "| key | type | default | allowed | description |\n|---|---|---|---|---|\n";
  for (const KeyDoc& k : keys) {
    out += "| `" + k.key + "` | " + k.type + " | " + (k.required ? std::string("required") : "`" + cell(k.default_value) + "`") +
           " | " + cell(k.constraint) + " | " + cell(k.description) + " |\n";
  }
  return out;
}

}  // namespace hilde::io
