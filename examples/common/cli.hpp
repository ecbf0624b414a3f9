// Minimal command-line parsing shared by the example drivers: --name value pairs and flags,
// with errors that name the option and what was expected. Non-generic on purpose (docs/contributing.md, "Edges stay non-generic").
#pragma once

#include <csignal>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace hilde::examples {

/// Parsed command line. Every option must be declared; unknown ones are errors.
class CommandLine {
 public:
  /// \param valued  options that take a value (without the leading --)
  /// \param flags   options without a value
  CommandLine(int argc, char** argv, std::set<std::string> valued, std::set<std::string> flags,
              std::string usage);

  [[nodiscard]] bool has(const std::string& name) const;
  [[nodiscard]] std::optional<std::string> value(const std::string& name) const;
  [[nodiscard]] std::string string_or(const std::string& name, const std::string& fallback) const;
  /// Integer value; throws std::invalid_argument naming the option when it is not an integer in [lo, hi].
  [[nodiscard]] long integer_or(const std::string& name, long fallback, long lo, long hi) const;
  /// Real value; throws when not a finite number in [lo, hi].
  [[nodiscard]] double real_or(const std::string& name, double fallback, double lo, double hi) const;
  /// Comma-separated integer list, each in [lo, hi].
  [[nodiscard]] std::vector<long> integers_or(const std::string& name, std::vector<long> fallback, long lo,
                                              long hi) const;
  [[nodiscard]] const std::string& usage() const { return m_usage; }

 private:
  std::map<std::string, std::string> m_values;
  std::set<std::string> m_flags_given;
  std::string m_usage;
};

/// Writes `text` to the file at `path` (replacing it); throws std::runtime_error naming the file
/// when it cannot be opened or written.
void write_text_file(const std::string& path, const std::string& text);

/// Installs a SIGINT handler that sets the returned flag (the driver stops after the current step
/// or iteration and writes its outputs); a second Ctrl-C ends the program at once.
const volatile std::sig_atomic_t* install_stop_on_sigint();

/// Runs `body` and turns exceptions into a message on stderr and exit code 2 (bad input) or 1.
int guarded_main(const char* program, int (*body)(int, char**), int argc, char** argv);

}  // namespace hilde::examples
