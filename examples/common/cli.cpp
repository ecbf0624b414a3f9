#include "common/cli.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <stdexcept>

#include "hilde/io/case_error.hpp"
#include "hilde/io/format_error.hpp"
#include "hilde/mesh/airfoil.hpp"

namespace hilde::examples {

CommandLine::CommandLine(int argc, char** argv, std::set<std::string> valued, std::set<std::string> flags,
                         std::string usage)
    : m_usage(std::move(usage)) {
  valued.insert("summary");
  flags.insert("help");
  for (int k = 1; k < argc; ++k) {
    std::string a = argv[k];
    if (a.rfind("--", 0) != 0)
      throw std::invalid_argument("unexpected argument '" + a + "' (options start with --)\n" + m_usage);
    a = a.substr(2);
    std::string v;
    const auto eq = a.find('=');
    bool inline_value = false;
    if (eq != std::string::npos) {
      v = a.substr(eq + 1);
      a = a.substr(0, eq);
      inline_value = true;
    }
    if (flags.count(a)) {
      if (inline_value) throw std::invalid_argument("option --" + a + " takes no value\n" + m_usage);
      m_flags_given.insert(a);
    } else if (valued.count(a)) {
      if (!inline_value) {
        if (k + 1 >= argc) throw std::invalid_argument("option --" + a + " needs a value\n" + m_usage);
        v = argv[++k];
      }
      m_values[a] = v;
    } else {
      throw std::invalid_argument("unknown option --" + a + "\n" + m_usage);
    }
  }
}

bool CommandLine::has(const std::string& name) const { return m_flags_given.count(name) || m_values.count(name); }

std::optional<std::string> CommandLine::value(const std::string& name) const {
  auto it = m_values.find(name);
  if (it == m_values.end()) return std::nullopt;
  return it->second;
}

std::string CommandLine::string_or(const std::string& name, const std::string& fallback) const {
  return value(name).value_or(fallback);
}

namespace {
long parse_long(const std::string& name, const std::string& s, long lo, long hi) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || errno != 0)
    throw std::invalid_argument("option --" + name + ": expected an integer, got '" + s + "'");
  if (v < lo || v > hi) {
    std::ostringstream os;
    os << "option --" << name << ": " << v << " is out of range [" << lo << ", " << hi << "]";
    throw std::invalid_argument(os.str());
  }
  return v;
}
}  // namespace

long CommandLine::integer_or(const std::string& name, long fallback, long lo, long hi) const {
  const auto v = value(name);
  return v ? parse_long(name, *v, lo, hi) : fallback;
}

double CommandLine::real_or(const std::string& name, double fallback, double lo, double hi) const {
  const auto v = value(name);
  if (!v) return fallback;
  char* end = nullptr;
  const double x = std::strtod(v->c_str(), &end);
  if (v->empty() || *end != '\0' || !std::isfinite(x))
    throw std::invalid_argument("option --" + name + ": expected a finite number, got '" + *v + "'");
  if (x < lo || x > hi) {
    std::ostringstream os;
    os << "option --" << name << ": " << x << " is out of range [" << lo << ", " << hi << "]";
    throw std::invalid_argument(os.str());
  }
  return x;
}

std::vector<long> CommandLine::integers_or(const std::string& name, std::vector<long> fallback, long lo,
                                           long hi) const {
  const auto v = value(name);
  if (!v) return fallback;
  std::vector<long> out;
  std::stringstream ss(*v);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(parse_long(name, item, lo, hi));
  if (out.empty()) throw std::invalid_argument("option --" + name + ": expected a comma-separated list");
  return out;
}

void write_text_file(const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot open '" + path + "' for writing");
  const bool ok = std::fputs(text.c_str(), f) >= 0;
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error("error while writing '" + path + "'");
}

int guarded_main(const char* program, int (*body)(int, char**), int argc, char** argv) {
  try {
    return body(argc, argv);
  } catch (const hilde::io::CaseError& e) {  // bad input: case file
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return 2;
  } catch (const hilde::io::FormatError& e) {  // bad input: grid file
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return 2;
  } catch (const hilde::mesh::InputError& e) {  // bad input: coordinates file
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return 1;
  }
}

namespace {
volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_sigint(int) {
  g_stop = 1;
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the program at once
}
}  // namespace

const volatile std::sig_atomic_t* install_stop_on_sigint() {
  std::signal(SIGINT, on_sigint);
  return &g_stop;
}

}  // namespace hilde::examples
