// Binary archives for checkpoints: trivially copyable values, length-prefixed arrays of reals and
// strings, in native byte order. A BinaryWriter writes to `<path>.tmp` and commit() renames it
// over `path`, so a crash or Ctrl-C during the write leaves the previous file intact. A
// BinaryReader's errors name the file and what was being read ("truncated at ...").
// The checkpoint contents built on it: io/checkpoint.hpp.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "hilde/core/types.hpp"

namespace hilde::io {

/// Writes a binary file atomically: the data go to `<path>.tmp`, commit() renames it to `path`.
class BinaryWriter {
 public:
  explicit BinaryWriter(std::string path) : m_path(std::move(path)), m_tmp(m_path + ".tmp") {
    m_out.open(m_tmp, std::ios::binary | std::ios::trunc);
    if (!m_out) throw std::runtime_error("cannot open '" + m_tmp + "' for writing");
  }
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>, "BinaryWriter::put: only trivially copyable values");
    m_out.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  /// n reals after their count (std::uint64_t).
  void put_reals(const Real* p, std::size_t n) {
    put<std::uint64_t>(n);
    m_out.write(reinterpret_cast<const char*>(p), static_cast<std::streamsize>(n * sizeof(Real)));
  }
  /// The characters after their count (std::uint64_t).
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    m_out.write(s.data(), static_cast<std::streamsize>(s.size()));
  }
  /// Flushes, closes and renames the temporary file over the target. Throws if any write failed.
  void commit() {
    m_out.flush();
    if (!m_out) throw std::runtime_error("writing '" + m_tmp + "' failed (disk full?)");
    m_out.close();
    std::filesystem::rename(m_tmp, m_path);
  }
  [[nodiscard]] const std::string& path() const { return m_path; }

 private:
  std::string m_path, m_tmp;
  std::ofstream m_out;
};

/// Reads what a BinaryWriter wrote. Every error is std::invalid_argument naming the file.
class BinaryReader {
 public:
  explicit BinaryReader(std::string path) : m_path(std::move(path)), m_in(m_path, std::ios::binary) {
    if (!m_in) throw std::invalid_argument("cannot open the checkpoint '" + m_path + "'");
  }
  template <class T>
  T get(const char* what) {
    static_assert(std::is_trivially_copyable_v<T>, "BinaryReader::get: only trivially copyable values");
    T v{};
    m_in.read(reinterpret_cast<char*>(&v), sizeof(T));
    if (!m_in) fail(std::string("truncated at ") + what);
    return v;
  }
  /// Exactly n reals; fails when the file holds another count.
  void get_reals(Real* p, std::size_t n, const char* what) {
    const auto m = get<std::uint64_t>(what);
    if (m != n) fail(std::string(what) + ": " + std::to_string(m) + " values, this case needs " + std::to_string(n));
    m_in.read(reinterpret_cast<char*>(p), static_cast<std::streamsize>(n * sizeof(Real)));
    if (!m_in) fail(std::string("truncated in ") + what);
  }
  /// A string of at most max_length characters.
  std::string get_string(const char* what, std::size_t max_length = std::size_t(1) << 20) {
    const auto n = get<std::uint64_t>(what);
    if (n > max_length) fail(std::string("implausible length of ") + what);
    std::string s(n, '\0');
    m_in.read(s.data(), static_cast<std::streamsize>(n));
    if (!m_in) fail(std::string("truncated in ") + what);
    return s;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw std::invalid_argument("checkpoint '" + m_path + "': " + why);
  }
  [[nodiscard]] const std::string& path() const { return m_path; }

 private:
  std::string m_path;
  std::ifstream m_in;
};

}  // namespace hilde::io
