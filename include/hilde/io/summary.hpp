// Flat JSON summary of a driver run: one object of key -> number | string | bool, written with
// fmt. Every example accepts --summary FILE.json and writes its key figures through this.
#pragma once

#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <variant>

#include <fmt/format.h>

namespace hilde::io {

/// Ordered flat key/value record that serializes to one JSON object.
class Summary {
 public:
  using Value = std::variant<double, long long, bool, std::string>;

  void set(const std::string& key, double v) { m_values[key] = v; }
  void set(const std::string& key, int v) { m_values[key] = static_cast<long long>(v); }
  void set(const std::string& key, long v) { m_values[key] = static_cast<long long>(v); }
  void set(const std::string& key, long long v) { m_values[key] = v; }
  void set(const std::string& key, bool v) { m_values[key] = v; }
  void set(const std::string& key, const std::string& v) { m_values[key] = v; }
  void set(const std::string& key, const char* v) { m_values[key] = std::string(v); }

  [[nodiscard]] const std::map<std::string, Value>& values() const { return m_values; }

  [[nodiscard]] std::string to_json() const {
    std::string out = "{\n";
    bool first = true;
    for (const auto& [k, v] : m_values) {
      out += first ? "  " : ",\n  ";
      first = false;
      out += quote(k) + ": " + std::visit([](const auto& x) { return render(x); }, v);
    }
    out += "\n}\n";
    return out;
  }

  /// Writes the JSON to `path`; throws std::runtime_error naming the path on failure.
  void write(const std::string& path) const {
    std::ofstream f(path);
    if (!f) throw std::runtime_error("cannot open summary file '" + path + "' for writing");
    f << to_json();
    if (!f) throw std::runtime_error("error while writing summary file '" + path + "'");
  }

 private:
  static std::string render(double x) {
    if (!std::isfinite(x)) return "null";  // JSON has no NaN/Inf
    return fmt::format("{:.17g}", x);
  }
  static std::string render(long long x) { return fmt::format("{}", x); }
  static std::string render(bool x) { return x ? "true" : "false"; }
  static std::string render(const std::string& s) { return quote(s); }
  static std::string quote(const std::string& s) {
    std::string o = "\"";
    for (char c : s) {
      switch (c) {
        case '"': o += "\\\""; break;
        case '\\': o += "\\\\"; break;
        case '\n': o += "\\n"; break;
        case '\t': o += "\\t"; break;
        default:
          if (static_cast<unsigned char>(c) < 0x20) o += fmt::format("\\u{:04x}", static_cast<int>(c));
          else o += c;
      }
    }
    return o + "\"";
  }
  std::map<std::string, Value> m_values;
};

}  // namespace hilde::io
