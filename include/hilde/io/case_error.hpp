// Error of the case-file reader (io/case_file.hpp), in a header of its own without toml11, so that
// code which only reports errors (a driver's main, examples/common/cli.cpp) can catch it by type
// without pulling in the TOML parser.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace hilde::io {

/// A case file that cannot be used: TOML syntax, wrong type, value out of range, missing required
/// key, unknown key. what() reads "<file>:<line>: <key>: <detail>"; line and key are left out
/// when they do not apply (e.g. "case.toml: flow.mach: required key is missing ...").
class CaseError : public std::runtime_error {
 public:
  CaseError(std::string file, std::size_t line, std::string key, const std::string& detail)
      : std::runtime_error(compose(file, line, key, detail)),
        m_file(std::move(file)),
        m_line(line),
        m_key(std::move(key)),
        m_detail(detail) {}

  /// Path of the case file, or the name given to an in-memory text.
  [[nodiscard]] const std::string& file() const { return m_file; }
  /// 1-based line of the offending value; 0 when no single line applies (a missing key).
  [[nodiscard]] std::size_t line() const { return m_line; }
  /// Dotted key ("flow.mach", "sweep.alpha0[2]"); empty when none or several are at fault.
  [[nodiscard]] const std::string& key() const { return m_key; }
  /// What is wrong, without file, line and key.
  [[nodiscard]] const std::string& detail() const { return m_detail; }

 private:
  static std::string compose(const std::string& file, std::size_t line, const std::string& key,
                             const std::string& detail) {
    std::string s = file;
    if (line > 0) s += ":" + std::to_string(line);
    s += ": ";
    if (!key.empty()) s += key + ": ";
    return s + detail;
  }
  std::string m_file;
  std::size_t m_line;
  std::string m_key;
  std::string m_detail;
};

}  // namespace hilde::io
