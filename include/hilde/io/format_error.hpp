// Error thrown by hilde's file readers when the content of a file is malformed: it names the
// file (or the in-memory source), where the problem is (byte offset or line) and what was
// expected there. Failing to open a file is a plain std::runtime_error, not a FormatError.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace hilde::io {

/// Malformed input. what() reads "<source>: <location>: <detail>", e.g.
/// "grid.x: byte offset 12: block dimensions record: leading marker says 20 bytes, expected 16".
class FormatError : public std::runtime_error {
 public:
  FormatError(std::string source, std::string location, const std::string& detail)
      : std::runtime_error(compose(source, location, detail)),
        m_source(std::move(source)),
        m_location(std::move(location)),
        m_detail(detail) {}

  /// File name, or the name given to an in-memory buffer.
  [[nodiscard]] const std::string& source() const { return m_source; }
  /// "byte offset N" or "line N" (may be empty when the whole file is at fault).
  [[nodiscard]] const std::string& location() const { return m_location; }
  /// What is wrong, without source and location.
  [[nodiscard]] const std::string& detail() const { return m_detail; }

 private:
  static std::string compose(const std::string& source, const std::string& location, const std::string& detail) {
    std::string s = source + ": ";
    if (!location.empty()) s += location + ": ";
    return s + detail;
  }
  std::string m_source;
  std::string m_location;
  std::string m_detail;
};

}  // namespace hilde::io
