// Strict reader for the TOML case files of the drivers: a thin, non-generic layer over toml11 3.x
// (Debian's libtoml11-dev). Each typed accessor takes a dotted key, a range or a list of choices,
// a default or io::required, and a description. Errors name the file, the line and the key;
// finish() rejects every key that no accessor read, and documented_keys() lists what was read.
// Conventions (units, keys, strictness): docs/cases.md. Link hilde::toml to use this header.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <new>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <toml.hpp>

#include "hilde/io/case_error.hpp"
#include "hilde/io/case_keys.hpp"
#include "hilde/io/detail/case_file_text.hpp"

namespace hilde::io {

/// A parsed TOML case file with strict typed accessors.
///
/// A driver reads every key it knows through one accessor call each (value, range, default and
/// description in one place), then calls finish(), which throws if the file holds any key that
/// was not read. Accessors throw CaseError for input errors and std::logic_error for mistakes of
/// the driver itself (a default outside its own range, a malformed key).
class CaseFile {
 public:
  /// Reads and parses `path`. Relative paths read by path() are resolved against its directory.
  [[nodiscard]] static CaseFile open(const std::filesystem::path& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw CaseError(path.string(), 0, "", "cannot open the case file");
    std::ostringstream ss;
    ss << f.rdbuf();
    if (f.bad()) throw CaseError(path.string(), 0, "", "error while reading the case file");
    return CaseFile(ss.str(), path.string(), path.parent_path());
  }

  /// Parses in-memory TOML text; `name` stands for the file in messages, `base_dir` is where
  /// relative paths point to (empty: left relative, i.e. to the working directory).
  [[nodiscard]] static CaseFile from_string(std::string_view text, std::string name,
                                            std::filesystem::path base_dir = {}) {
    return CaseFile(text, std::move(name), std::move(base_dir));
  }

  /// An empty case for `--list-keys`: every accessor returns its default, required keys return
  /// a placeholder inside their range instead of throwing, and fail() does nothing.
  [[nodiscard]] static CaseFile documentation_only(std::string name = "<documentation>") {
    CaseFile cf("", std::move(name), {});
    cf.m_documentation_only = true;
    return cf;
  }

  [[nodiscard]] const std::string& name() const { return m_name; }
  [[nodiscard]] bool documentation_mode() const { return m_documentation_only; }

  /// A real number (TOML float or integer) in `range`.
  double real(std::string_view key, Range range, double default_value, std::string_view description) {
    check_default(key, range.contains(default_value), "default " + detail::format_real(default_value) +
                                                          " outside " + range.describe());
    return real_impl(key, range, &default_value, description);
  }
  double real(std::string_view key, Range range, Required, std::string_view description) {
    return real_impl(key, range, nullptr, description);
  }

  /// An integer (TOML integer only: 2.0 is refused) in `range`.
  std::int64_t integer(std::string_view key, IntRange range, std::int64_t default_value,
                       std::string_view description) {
    check_default(key, range.contains(default_value),
                  "default " + std::to_string(default_value) + " outside " + range.describe());
    return integer_impl(key, range, &default_value, description);
  }
  std::int64_t integer(std::string_view key, IntRange range, Required, std::string_view description) {
    return integer_impl(key, range, nullptr, description);
  }

  /// true or false (TOML boolean only).
  bool boolean(std::string_view key, bool default_value, std::string_view description) {
    return boolean_impl(key, &default_value, description);
  }
  bool boolean(std::string_view key, Required, std::string_view description) {
    return boolean_impl(key, nullptr, description);
  }

  /// One of `choices` (exact, case-sensitive match).
  std::string string_choice(std::string_view key, std::initializer_list<std::string_view> choices,
                            std::string_view default_value, std::string_view description) {
    const std::string d(default_value);
    check_default(key, is_choice(choices, d), "default \"" + d + "\" is not among its choices");
    return choice_impl(key, choices, &d, description);
  }
  std::string string_choice(std::string_view key, std::initializer_list<std::string_view> choices, Required,
                            std::string_view description) {
    return choice_impl(key, choices, nullptr, description);
  }

  /// Any string (a title, a label). For file names use path().
  std::string string(std::string_view key, std::string_view default_value, std::string_view description) {
    const std::string d(default_value);
    return string_impl(key, "string", &d, description, false);
  }
  std::string string(std::string_view key, Required, std::string_view description) {
    return string_impl(key, "string", nullptr, description, false);
  }

  /// A non-empty file or directory name; relative names are resolved against the case file's
  /// directory (see open() and from_string()). Existence is not checked.
  std::filesystem::path path(std::string_view key, std::string_view default_value, std::string_view description) {
    const std::string d(default_value);
    return resolve(string_impl(key, "path", &d, description, true));
  }
  std::filesystem::path path(std::string_view key, Required, std::string_view description) {
    return resolve(string_impl(key, "path", nullptr, description, true));
  }

  /// A list of reals, each in `each`, with a length in `length`.
  std::vector<double> real_list(std::string_view key, Range each, ListLength length,
                                std::vector<double> default_value, std::string_view description) {
    bool ok = length.contains(default_value.size());
    for (const double x : default_value) ok = ok && each.contains(x);
    check_default(key, ok, "default list violates its own length or range");
    return real_list_impl(key, each, length, &default_value, description);
  }
  std::vector<double> real_list(std::string_view key, Range each, ListLength length, Required,
                                std::string_view description) {
    return real_list_impl(key, each, length, nullptr, description);
  }

  /// Whether the file sets `key` (not counted as reading it).
  [[nodiscard]] bool present(std::string_view key) const {
    try {
      return lookup(key) != nullptr;
    } catch (const CaseError&) {
      return false;
    }
  }

  /// Throws a CaseError about `key` (at its line when the file sets it), for checks that involve
  /// several keys: `if (dt >= t_end) cf.fail("time.dt", "must be smaller than time.end")`.
  /// Does nothing in documentation mode.
  void fail(std::string_view key, const std::string& detail) const {
    if (m_documentation_only) return;
    std::size_t line = 0;
    try {
      if (const toml::value* v = lookup(key)) line = line_of(*v);
    } catch (const CaseError&) {
    }
    throw CaseError(m_name, line, std::string(key), detail);
  }

  /// Throws one CaseError listing every key of the file that no accessor read (misspelt keys,
  /// keys of another driver), each with its line and a suggestion when a documented key is
  /// close. With one such key, key() and line() name it; with several, what() lists them.
  void finish() const {
    struct Unknown {
      std::size_t line;
      std::string key;
    };
    std::vector<Unknown> unknown;
    struct Item {
      const toml::value* table;
      std::string prefix;
    };
    std::vector<Item> todo{{&m_root, ""}};  // iterative: deep nesting must not exhaust the stack
    while (!todo.empty()) {
      const Item item = todo.back();
      todo.pop_back();
      for (const auto& entry : item.table->as_table(std::nothrow)) {
        const std::string full = item.prefix + detail::key_component(entry.first);
        const toml::value& v = entry.second;
        if (v.is_table() && !v.as_table(std::nothrow).empty()) {
          todo.push_back({&v, full + "."});
        } else if (v.is_table() ? !is_documented_prefix(full) : m_read.count(full) == 0) {
          unknown.push_back({line_of(v), full});
        }
      }
    }
    if (unknown.empty()) return;
    std::sort(unknown.begin(), unknown.end(), [](const Unknown& a, const Unknown& b) {
      return a.line != b.line ? a.line < b.line : a.key < b.key;
    });
    const char* const why = "misspelt, or not read by this driver; --list-keys shows the known ones";
    if (unknown.size() == 1) {
      const std::string near = suggestion(unknown.front().key);
      throw CaseError(m_name, unknown.front().line, unknown.front().key,
                      std::string("unknown key (") + why + ")" + (near.empty() ? "" : "; did you mean '" + near + "'?"));
    }
    std::string detail = std::to_string(unknown.size()) + " unknown keys (" + why + "):";
    for (const Unknown& u : unknown) {
      // appends only: g++ 12 warns falsely (-Wrestrict, GCC bug 105329) on literal + std::string&&
      detail += "\n  ";
      detail += m_name;
      if (u.line > 0) {
        detail += ':';
        detail += std::to_string(u.line);
      }
      detail += ": ";
      detail += u.key;
      const std::string near = suggestion(u.key);
      if (!near.empty()) detail += " (did you mean '" + near + "'?)";
    }
    throw CaseError(m_name, 0, "", detail);
  }

  /// Every key read so far, in the order of first reading, with its declaration.
  [[nodiscard]] const std::vector<KeyDoc>& documented_keys() const { return m_docs; }

 private:
  CaseFile(std::string_view text, std::string name, std::filesystem::path base_dir)
      : m_name(std::move(name)), m_base_dir(std::move(base_dir)) {
    if (const std::size_t bad = detail::first_invalid_utf8(text); bad != std::string_view::npos) {
      const std::string_view before = text.substr(0, bad);
      const auto line = 1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
      throw CaseError(m_name, line, "", "invalid UTF-8 at byte offset " + std::to_string(bad) +
                                            "; a TOML file must be UTF-8 text");
    }
    // toml11 parses arrays and inline tables recursively; refuse absurd nesting up front.
    const detail::NestingScan scan = detail::scan_nesting(text, max_nesting);
    if (scan.too_deep)
      throw CaseError(m_name, scan.line, "",
                      "arrays and inline tables nested deeper than " + std::to_string(max_nesting) + " levels");
    try {
      std::istringstream is{std::string(text)};
      m_root = toml::parse(is, m_name);
    } catch (const toml::exception& e) {
      throw CaseError(m_name, e.location().line(), "", std::string("TOML syntax error\n") + e.what());
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const std::exception& e) {
      throw CaseError(m_name, 0, "", std::string("TOML syntax error: ") + e.what());
    }
    if (!m_root.is_table()) m_root = toml::table{};
    // Tables nested by dotted keys are not recursive in toml11, but bound them like the rest.
    std::vector<std::pair<const toml::value*, std::size_t>> todo{{&m_root, 0}};
    while (!todo.empty()) {
      const auto item = todo.back();
      todo.pop_back();
      if (item.second > max_nesting)
        throw CaseError(m_name, line_of(*item.first), "",
                        "tables nested deeper than " + std::to_string(max_nesting) + " levels");
      for (const auto& entry : item.first->as_table(std::nothrow))
        if (entry.second.is_table()) todo.push_back({&entry.second, item.second + 1});
    }
  }

  static constexpr std::size_t max_nesting = 32;

  static std::size_t line_of(const toml::value& v) { return static_cast<std::size_t>(v.location().line()); }

  static void check_default(std::string_view key, bool ok, const std::string& what) {
    if (!ok) throw std::logic_error("case-file key '" + std::string(key) + "': " + what);
  }

  static bool is_choice(std::initializer_list<std::string_view> choices, const std::string& s) {
    for (const std::string_view c : choices)
      if (c == s) return true;
    return false;
  }

  /// The value at a dotted key, nullptr when absent; CaseError when a parent is not a table.
  const toml::value* lookup(std::string_view key) const {
    const std::vector<std::string> parts = detail::split_key(key);
    const toml::value* node = &m_root;
    std::string walked;
    for (const std::string& part : parts) {
      if (!node->is_table())
        throw CaseError(m_name, line_of(*node), walked,
                        "expected a table (to hold '" + std::string(key) + "'), got " + detail::type_phrase(*node));
      const auto& table = node->as_table(std::nothrow);
      const auto it = table.find(part);
      if (it == table.end()) return nullptr;
      node = &it->second;
      walked += (walked.empty() ? "" : ".") + part;
    }
    return node;
  }

  /// Records the declaration (first reading wins; a second reading must agree on the type),
  /// marks the key as read and returns its value or nullptr.
  const toml::value* declare(std::string_view key, const char* type, const std::string* default_text,
                             std::string constraint, std::string_view description) {
    (void)detail::split_key(key);  // a malformed key is refused before it is documented
    const std::string k(key);
    const auto found = m_doc_index.find(k);
    if (found == m_doc_index.end()) {
      m_doc_index.emplace(k, m_docs.size());
      m_docs.push_back(KeyDoc{k, type, default_text == nullptr, default_text ? *default_text : std::string(),
                              std::move(constraint), std::string(description)});
    } else if (m_docs[found->second].type != type) {
      throw std::logic_error("case-file key '" + k + "' read as " + type + " and as " + m_docs[found->second].type);
    }
    const toml::value* v = lookup(key);
    if (v != nullptr) m_read.insert(k);
    return v;
  }

  [[noreturn]] void missing(std::string_view key, const std::string& expected, std::string_view description) const {
    std::string d = "required key is missing; expected " + expected;
    if (!description.empty()) d += " (" + std::string(description) + ")";
    throw CaseError(m_name, 0, std::string(key), d);
  }

  [[noreturn]] void wrong(const toml::value& v, std::string_view key, const std::string& expected) const {
    throw CaseError(m_name, line_of(v), std::string(key),
                    "expected " + expected + ", got " + detail::type_phrase(v) + detail::value_suffix(v));
  }

  /// Number from a value that must be a float or an integer; throws on other types.
  double number(const toml::value& v, std::string_view key, Range range) const {
    const std::string expected = range.unbounded() ? "a number" : "a number in " + range.describe();
    if (v.is_floating()) return v.as_floating(std::nothrow);
    if (v.is_integer()) return static_cast<double>(v.as_integer(std::nothrow));
    wrong(v, key, expected);
  }

  double checked_real(const toml::value& v, std::string_view key, Range range) const {
    const double x = number(v, key, range);
    if (!std::isfinite(x))
      throw CaseError(m_name, line_of(v), std::string(key), "expected a finite number, got " + detail::format_real(x));
    if (!range.contains(x))
      throw CaseError(m_name, line_of(v), std::string(key),
                      detail::format_real(x) + " is outside the allowed range " + range.describe());
    return x;
  }

  double real_impl(std::string_view key, Range range, const double* def, std::string_view description) {
    if (range.low > range.high) check_default(key, false, "empty range " + range.describe());
    const std::string dt = def ? detail::format_real(*def) : std::string();
    const toml::value* v = declare(key, "real", def ? &dt : nullptr, range.describe(), description);
    if (v == nullptr) {
      if (def) return *def;
      if (m_documentation_only) return detail::sample_in(range.low, range.high, range.open_low, range.open_high);
      missing(key, range.unbounded() ? "a number" : "a number in " + range.describe(), description);
    }
    return checked_real(*v, key, range);
  }

  std::int64_t integer_impl(std::string_view key, IntRange range, const std::int64_t* def,
                            std::string_view description) {
    if (range.low > range.high) check_default(key, false, "empty range " + range.describe());
    const std::string dt = def ? std::to_string(*def) : std::string();
    const toml::value* v = declare(key, "integer", def ? &dt : nullptr, range.describe(), description);
    const std::string expected = range.unbounded() ? "an integer" : "an integer in " + range.describe();
    if (v == nullptr) {
      if (def) return *def;
      if (m_documentation_only) return range.low > 0 || range.high < 0 ? (range.low > 0 ? range.low : range.high) : 0;
      missing(key, expected, description);
    }
    if (!v->is_integer()) wrong(*v, key, expected);
    const std::int64_t x = v->as_integer(std::nothrow);
    if (!range.contains(x))
      throw CaseError(m_name, line_of(*v), std::string(key),
                      std::to_string(x) + " is outside the allowed range " + range.describe());
    return x;
  }

  bool boolean_impl(std::string_view key, const bool* def, std::string_view description) {
    const std::string dt = def ? (*def ? "true" : "false") : "";
    const toml::value* v = declare(key, "boolean", def ? &dt : nullptr, "true or false", description);
    if (v == nullptr) {
      if (def) return *def;
      if (m_documentation_only) return false;
      missing(key, "a boolean (true or false)", description);
    }
    if (!v->is_boolean()) wrong(*v, key, "a boolean (true or false)");
    return v->as_boolean(std::nothrow);
  }

  std::string choice_impl(std::string_view key, std::initializer_list<std::string_view> choices,
                          const std::string* def, std::string_view description) {
    if (choices.size() == 0) check_default(key, false, "no choices");
    std::string list;
    for (const std::string_view c : choices) list += (list.empty() ? "\"" : ", \"") + std::string(c) + "\"";
    const std::string dt = def ? detail::quote(*def) : std::string();
    const toml::value* v = declare(key, "choice", def ? &dt : nullptr, "one of " + list, description);
    const std::string expected = "one of " + list;
    if (v == nullptr) {
      if (def) return *def;
      if (m_documentation_only) return std::string(*choices.begin());
      missing(key, expected, description);
    }
    if (!v->is_string()) wrong(*v, key, "a string, " + expected);
    const std::string s = v->as_string(std::nothrow).str;
    if (!is_choice(choices, s))
      throw CaseError(m_name, line_of(*v), std::string(key),
                      detail::quote(s) + " is not allowed; expected " + expected);
    return s;
  }

  std::string string_impl(std::string_view key, const char* type, const std::string* def,
                          std::string_view description, bool non_empty) {
    const std::string dt = def ? detail::quote(*def) : std::string();
    const toml::value* v = declare(key, type, def ? &dt : nullptr, non_empty ? "non-empty" : "", description);
    const std::string expected = non_empty ? "a non-empty string" : "a string";
    if (v == nullptr) {
      if (def) return *def;
      if (m_documentation_only) return non_empty ? "placeholder" : "";
      missing(key, expected, description);
    }
    if (!v->is_string()) wrong(*v, key, expected);
    std::string s = v->as_string(std::nothrow).str;
    if (non_empty && s.empty()) throw CaseError(m_name, line_of(*v), std::string(key), "expected " + expected);
    if (s.find('\0') != std::string::npos)
      throw CaseError(m_name, line_of(*v), std::string(key), "expected a string without NUL characters");
    return s;
  }

  std::vector<double> real_list_impl(std::string_view key, Range each, ListLength length,
                                     const std::vector<double>* def, std::string_view description) {
    if (each.low > each.high || length.low > length.high) check_default(key, false, "empty range");
    std::string dt;
    if (def) {
      for (const double x : *def) dt += (dt.empty() ? "" : ", ") + detail::format_real(x);
      dt = "[" + dt + "]";
    }
    const std::string constraint = length.describe() + (each.unbounded() ? "" : ", each in " + each.describe());
    const toml::value* v = declare(key, "real list", def ? &dt : nullptr, constraint, description);
    const std::string expected = "a list of " + constraint;
    if (v == nullptr) {
      if (def) return *def;
      if (m_documentation_only) return std::vector<double>(length.low, detail::sample_in(each.low, each.high, each.open_low, each.open_high));
      missing(key, expected, description);
    }
    if (!v->is_array()) wrong(*v, key, expected);
    const auto& array = v->as_array(std::nothrow);
    if (!length.contains(array.size()))
      throw CaseError(m_name, line_of(*v), std::string(key),
                      "has " + std::to_string(array.size()) + (array.size() == 1 ? " entry" : " entries") +
                          "; expected " + length.describe());
    std::vector<double> out;
    out.reserve(array.size());
    for (std::size_t i = 0; i < array.size(); ++i)
      out.push_back(checked_real(array[i], std::string(key) + "[" + std::to_string(i) + "]", each));
    return out;
  }

  std::filesystem::path resolve(const std::string& s) const {
    std::filesystem::path p(s);
    if (p.is_relative() && !m_base_dir.empty()) p = m_base_dir / p;
    return p;
  }

  /// Whether some documented key lies inside the table `prefix` (an empty [flow] is not unknown
  /// when the driver reads flow.mach with its default).
  bool is_documented_prefix(const std::string& prefix) const {
    for (const KeyDoc& d : m_docs)
      if (d.key.size() > prefix.size() && d.key.compare(0, prefix.size(), prefix) == 0 && d.key[prefix.size()] == '.')
        return true;
    return false;
  }

  /// The documented key closest to an unknown one: the same last component in another table,
  /// or an edit distance of at most 2; empty when nothing is close.
  std::string suggestion(const std::string& unknown) const {
    std::string best;
    std::size_t best_distance = 3;
    const auto leaf = [](const std::string& k) {
      const std::size_t dot = k.rfind('.');
      return dot == std::string::npos ? k : k.substr(dot + 1);
    };
    for (const KeyDoc& d : m_docs) {
      std::size_t dist = detail::edit_distance(unknown, d.key, best_distance);
      if (dist > 2 && leaf(unknown) == leaf(d.key)) dist = 2;
      if (dist < best_distance) {
        best_distance = dist;
        best = d.key;
      }
    }
    return best;
  }

  std::string m_name;
  std::filesystem::path m_base_dir;
  toml::value m_root;
  bool m_documentation_only = false;
  std::set<std::string> m_read;
  std::vector<KeyDoc> m_docs;
  std::map<std::string, std::size_t> m_doc_index;
};

}  // namespace hilde::io
