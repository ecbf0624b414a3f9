// Public description of a Plot3D file's encoding (ASCII, Fortran unformatted, raw binary), byte
// order and precision: what write_plot3d produces and what read_plot3d detected (io/plot3d.hpp).
#pragma once

#include <bit>
#include <cstddef>
#include <string>

namespace hilde::io {

/// How the numbers of a Plot3D file are stored.
enum class Plot3dEncoding {
  ascii,           ///< formatted text, whitespace separated (Fortran D exponents accepted on read)
  fortran_binary,  ///< Fortran unformatted sequential: 4-byte length markers around each record
  raw_binary       ///< C-style stream of 4-byte integers and reals, no record markers
};

enum class ByteOrder { little, big };
inline constexpr ByteOrder native_byte_order =
    std::endian::native == std::endian::big ? ByteOrder::big : ByteOrder::little;

/// What write_plot3d produces (reals are always written in double precision).
struct Plot3dFormat {
  Plot3dEncoding encoding = Plot3dEncoding::fortran_binary;
  ByteOrder byte_order = native_byte_order;  ///< ignored for ASCII
};

/// What a reader detected.
struct Plot3dFileInfo {
  Plot3dEncoding encoding = Plot3dEncoding::ascii;
  ByteOrder byte_order = native_byte_order;  ///< meaningful for binary files only
  int precision_bytes = 0;                   ///< 4 or 8 for binary files, 0 for ASCII
  std::size_t n_blocks = 0;
};

[[nodiscard]] inline std::string to_string(Plot3dEncoding e) {
  switch (e) {
    case Plot3dEncoding::ascii: return "ASCII";
    case Plot3dEncoding::fortran_binary: return "Fortran unformatted";
    case Plot3dEncoding::raw_binary: return "raw binary";
  }
  return "?";
}
[[nodiscard]] inline std::string to_string(ByteOrder b) { return b == ByteOrder::big ? "big-endian" : "little-endian"; }

}  // namespace hilde::io
