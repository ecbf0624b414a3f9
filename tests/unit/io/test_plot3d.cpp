// Plot3D grid files: round trips (2D/3D, multi-block, ASCII, Fortran unformatted and raw binary,
// both byte orders), files built byte by byte here independently of the writer (single precision,
// big-endian, Fortran exponents), and malformed files that must fail with a FormatError naming the
// file, the location and what was expected.
#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "hilde/io/plot3d.hpp"

using namespace hilde;
using Catch::Contains;

namespace {

/// Curved 2D block with irregular coordinates (every double digit matters).
mesh::StructuredGrid<2> curved_2d(Index n0, Index n1, unsigned seed) {
  mesh::StructuredGrid<2> g({n0, n1});
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> u(-1e-3, 1e-3);
  for (Index i = 0; i <= n0; ++i)
    for (Index j = 0; j <= n1; ++j) {
      const Real r = 1.0 + 0.37 * j + u(rng), t = 2.1 * i / n0;
      g.set_node({i, j}, Eigen::Vector2d(r * std::cos(t), r * std::sin(t) - 1.0 / 3.0));
    }
  return g;
}

mesh::StructuredGrid<3> curved_3d(Index n0, Index n1, Index n2, unsigned seed) {
  mesh::StructuredGrid<3> g({n0, n1, n2});
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> u(-1e-3, 1e-3);
  for (Index i = 0; i <= n0; ++i)
    for (Index j = 0; j <= n1; ++j)
      for (Index k = 0; k <= n2; ++k) {
        const Real r = 1.0 + 0.29 * j + u(rng), t = 1.7 * i / n0;
        g.set_node({i, j, k}, Eigen::Vector3d(r * std::cos(t), r * std::sin(t), 0.1 * k + u(rng)));
      }
  return g;
}

template <int D>
bool same_grids(const std::vector<mesh::StructuredGrid<D>>& a, const std::vector<mesh::StructuredGrid<D>>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].cells() != b[k].cells()) return false;
    const auto& xa = a[k].coordinates();
    const auto& xb = b[k].coordinates();
    for (std::size_t m = 0; m < xa.size(); ++m)
      if (xa.data()[m] != xb.data()[m]) return false;  // exact: double written, double read
  }
  return true;
}

/// Independent byte builder for crafting Plot3D files by hand.
struct Bytes {
  bool big = false;
  std::string s;
  void u32(std::uint32_t v) {
    for (int k = 0; k < 4; ++k) s += static_cast<char>((v >> (big ? 8 * (3 - k) : 8 * k)) & 0xffu);
  }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  void f64(double v) {
    const auto u = std::bit_cast<std::uint64_t>(v);
    for (int k = 0; k < 8; ++k) s += static_cast<char>((u >> (big ? 8 * (7 - k) : 8 * k)) & 0xffu);
  }
  void real(double v, int prec) { prec == 8 ? f64(v) : f32(static_cast<float>(v)); }
};

/// A Plot3D file built from node() (independent of the writer's and reader's index maps).
template <int D>
std::string build(const std::vector<mesh::StructuredGrid<D>>& blocks, bool fortran, bool big, int prec) {
  Bytes b{big, {}};
  const auto nb = static_cast<std::int32_t>(blocks.size());
  if (fortran) b.i32(4);
  b.i32(nb);
  if (fortran) b.i32(4);
  if (fortran) b.i32(nb * D * 4);
  for (const auto& g : blocks)
    for (int d = 0; d < D; ++d) b.i32(static_cast<std::int32_t>(g.nodes(d)));
  if (fortran) b.i32(nb * D * 4);
  for (const auto& g : blocks) {
    const auto n = static_cast<std::int32_t>(D == 2 ? g.nodes(0) * g.nodes(1) : g.nodes(0) * g.nodes(1) * g.nodes(D - 1));
    if (fortran) b.i32(n * D * prec);
    for (int c = 0; c < D; ++c)
      for (Index k = 0; k < (D == 3 ? g.nodes(D - 1) : 1); ++k)
        for (Index j = 0; j < g.nodes(1); ++j)
          for (Index i = 0; i < g.nodes(0); ++i) {
            typename mesh::StructuredGrid<D>::NodeIndex idx;
            idx[0] = i;
            idx[1] = j;
            if constexpr (D == 3) idx[2] = k;
            b.real(g.node(idx)[c], prec);
          }
    if (fortran) b.i32(n * D * prec);
  }
  return b.s;
}

template <int D>
std::string error_of(const std::string& bytes, const std::string& name = "case.xyz") {
  try {
    (void)io::read_plot3d_bytes<D>(bytes, name);
  } catch (const io::FormatError& e) {
    CHECK(e.source() == name);
    return e.what();
  }
  FAIL("no FormatError for a malformed file");
  return {};
}

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::random_device rd;
    path = std::filesystem::temp_directory_path() / ("hilde_plot3d_" + std::to_string(rd()));
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  [[nodiscard]] std::string file(const std::string& name) const { return (path / name).string(); }
};

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

const io::Plot3dEncoding all_encodings[] = {io::Plot3dEncoding::ascii, io::Plot3dEncoding::fortran_binary,
                                            io::Plot3dEncoding::raw_binary};
const io::ByteOrder both_orders[] = {io::ByteOrder::little, io::ByteOrder::big};

}  // namespace

TEST_CASE("Plot3D round trip, 2D multi-block, every encoding and byte order", "[io][plot3d]") {
  TempDir dir;
  const std::vector<mesh::StructuredGrid<2>> blocks{curved_2d(8, 5, 1), curved_2d(3, 7, 2), curved_2d(1, 1, 3)};
  for (auto enc : all_encodings)
    for (auto order : both_orders) {
      const std::string path = dir.file("grid2d.xyz");
      io::write_plot3d(path, blocks, io::Plot3dFormat{enc, order});
      io::Plot3dFileInfo info;
      const auto back = io::read_plot3d_2d(path, &info);
      INFO(io::to_string(enc) << " " << io::to_string(order));
      CHECK(same_grids(blocks, back));
      CHECK(info.encoding == enc);
      CHECK(info.n_blocks == 3);
      if (enc != io::Plot3dEncoding::ascii) {
        CHECK(info.byte_order == order);
        CHECK(info.precision_bytes == 8);
        // the writer's bytes are those of the independent builder
        CHECK(slurp(path) == build(blocks, enc == io::Plot3dEncoding::fortran_binary, order == io::ByteOrder::big, 8));
      }
    }
}

TEST_CASE("Plot3D round trip, 3D multi-block, every encoding and byte order", "[io][plot3d]") {
  TempDir dir;
  const std::vector<mesh::StructuredGrid<3>> blocks{curved_3d(4, 3, 2, 4), curved_3d(2, 5, 3, 5)};
  for (auto enc : all_encodings)
    for (auto order : both_orders) {
      std::stringstream ss;
      io::write_plot3d(ss, blocks, io::Plot3dFormat{enc, order});
      io::Plot3dFileInfo info;
      const auto back = io::read_plot3d<3>(ss, "stream", &info);
      INFO(io::to_string(enc) << " " << io::to_string(order));
      CHECK(same_grids(blocks, back));
      CHECK(info.encoding == enc);
      if (enc != io::Plot3dEncoding::ascii) {
        CHECK(info.byte_order == order);
        CHECK(ss.str() == build(blocks, enc == io::Plot3dEncoding::fortran_binary, order == io::ByteOrder::big, 8));
      }
    }
  // single-block overload writes the same as a one-element list
  const std::string path = dir.file("one.xyz");
  io::write_plot3d(path, blocks[1]);
  CHECK(same_grids({blocks[1]}, io::read_plot3d_3d(path)));
}

TEST_CASE("Plot3D single precision, hand-built files in both byte orders, with and without markers",
          "[io][plot3d]") {
  const std::vector<mesh::StructuredGrid<2>> b2{curved_2d(4, 3, 7), curved_2d(2, 2, 8)};
  const std::vector<mesh::StructuredGrid<3>> b3{curved_3d(3, 2, 2, 9)};
  for (bool fortran : {true, false})
    for (bool big : {false, true})
      for (int prec : {4, 8}) {
        INFO("fortran " << fortran << " big " << big << " prec " << prec);
        io::Plot3dFileInfo info;
        const auto r2 = io::read_plot3d_bytes<2>(build(b2, fortran, big, prec), "mem", &info);
        CHECK(info.precision_bytes == prec);
        CHECK(info.byte_order == (big ? io::ByteOrder::big : io::ByteOrder::little));
        CHECK(info.encoding == (fortran ? io::Plot3dEncoding::fortran_binary : io::Plot3dEncoding::raw_binary));
        const auto r3 = io::read_plot3d_bytes<3>(build(b3, fortran, big, prec), "mem", &info);
        REQUIRE(r2.size() == 2);
        REQUIRE(r3.size() == 1);
        for (std::size_t k = 0; k < 2; ++k) {
          REQUIRE(r2[k].cells() == b2[k].cells());
          for (Index i = 0; i <= b2[k].cells(0); ++i)
            for (Index j = 0; j <= b2[k].cells(1); ++j)
              for (int c = 0; c < 2; ++c) {
                const double want = prec == 8 ? b2[k].node({i, j})[c]
                                              : static_cast<double>(static_cast<float>(b2[k].node({i, j})[c]));
                CHECK(r2[k].node({i, j})[c] == want);
              }
        }
        for (Index i = 0; i <= 3; ++i)
          for (Index j = 0; j <= 2; ++j)
            for (Index k = 0; k <= 2; ++k)
              for (int c = 0; c < 3; ++c) {
                const double x = b3[0].node({i, j, k})[c];
                CHECK(r3[0].node({i, j, k})[c] == (prec == 8 ? x : static_cast<double>(static_cast<float>(x))));
              }
      }
}

TEST_CASE("Plot3D ASCII as other programs write it", "[io][plot3d]") {
  // Fortran D exponents, signs, tabs, CRLF line ends, values split across lines at random.
  const std::string text =
      " 1\r\n 3\t2\r\n"
      "  0.0D+00  5.0D-01 +1.0E+00\r\n 0.0 0.5 1.0\n"
      "0 0 0 2.5d0 2.5D0 +2.5\n";
  const auto g = io::read_plot3d_bytes<2>(text, "text");
  REQUIRE(g.size() == 1);
  REQUIRE(g[0].cells() == std::array<Index, 2>{2, 1});
  CHECK(g[0].node({1, 0}) == Eigen::Vector2d(0.5, 0.0));
  CHECK(g[0].node({2, 1}) == Eigen::Vector2d(1.0, 2.5));
  CHECK(g[0].node({0, 1}) == Eigen::Vector2d(0.0, 2.5));
}

TEST_CASE("Plot3D malformed files fail with a clear message", "[io][plot3d]") {
  const std::vector<mesh::StructuredGrid<2>> blocks{curved_2d(4, 3, 11), curved_2d(2, 2, 12)};
  const std::string fortran = build(blocks, true, false, 8);
  const std::string raw = build(blocks, false, true, 8);
  std::stringstream ascii_ss;
  io::write_plot3d(ascii_ss, blocks, io::Plot3dFormat{io::Plot3dEncoding::ascii});
  const std::string ascii = ascii_ss.str();

  SECTION("empty and whitespace-only files") {
    CHECK_THAT(error_of<2>(""), Contains("case.xyz: byte offset 0: empty file"));
    CHECK_THAT(error_of<2>(" \n\n "), Contains("line 3") && Contains("only whitespace"));
  }
  SECTION("truncated files") {
    CHECK_THAT(error_of<2>(fortran.substr(0, fortran.size() - 5)),
               Contains("case.xyz: byte offset ") && Contains("Fortran unformatted little-endian") &&
                   Contains("coordinate record of block 2") && Contains("truncated"));
    CHECK_THAT(error_of<2>(fortran.substr(0, 30)), Contains("truncated"));
    CHECK_THAT(error_of<2>(raw.substr(0, raw.size() - 8)),
               Contains("raw binary big-endian") && Contains("expected exactly"));
    CHECK_THAT(error_of<2>(ascii.substr(0, ascii.size() - 30)),
               Contains("ASCII Plot3D") && Contains("the file ends after") && Contains("block 2"));
    CHECK_THAT(error_of<2>(std::string("\x04\x00", 2)), Contains("too short"));
  }
  SECTION("trailing data") {
    CHECK_THAT(error_of<2>(fortran + "junk"), Contains("4 bytes of trailing data") && Contains("byte offset " + std::to_string(fortran.size())));
    CHECK_THAT(error_of<2>(ascii + "\n 1.0\n"), Contains("trailing data '1.0'"));
    CHECK_THAT(error_of<2>(raw + std::string(8, '\0')), Contains("expected exactly"));
  }
  SECTION("wrong and absurd sizes") {
    Bytes b{false, {}};
    b.i32(4), b.i32(1), b.i32(4), b.i32(8), b.i32(2147483647), b.i32(2147483647), b.i32(8);
    CHECK_THAT(error_of<2>(b.s + std::string(64, '\0')), Contains("call for 9223372028264841218 coordinate values") && Contains("byte offset 28"));
    // ASCII with dimensions of 1e18 nodes: rejected before allocating
    CHECK_THAT(error_of<2>("1\n1000000000 1000000000\n0 0 0 0\n"), Contains("call for 2000000000000000000 coordinate values"));
    // block count absurdly large for the file
    CHECK_THAT(error_of<2>("2000000000\n3 3\n"), Contains("block count 2000000000 is implausible"));
    Bytes c{false, {}};
    c.i32(4), c.i32(100000), c.i32(4);
    CHECK_THAT(error_of<2>(c.s + std::string(64, '\0')), Contains("block count 100000 is implausible"));
    // dimensions record of a 3D file read as 2D
    const std::vector<mesh::StructuredGrid<3>> b3{curved_3d(2, 2, 2, 13)};
    CHECK_THAT(error_of<2>(build(b3, true, true, 8)), Contains("looks like a 3D file"));
    std::stringstream s3;
    io::write_plot3d(s3, b3, io::Plot3dFormat{io::Plot3dEncoding::ascii});
    CHECK_THAT(error_of<2>(s3.str()), Contains("reads consistently as a 3D grid"));
    CHECK_THAT(error_of<3>(ascii), Contains("reads consistently as a 2D grid"));
    // coordinate record length that fits neither precision
    std::string bad = fortran;
    bad[36] = 0x11;  // leading marker of block 1 (offset 12 + 4 + 16 + 4 = 36)
    CHECK_THAT(error_of<2>(bad), Contains("byte offset 36") && Contains("coordinate record of block 1"));
  }
  SECTION("negative, zero and one-node dimensions") {
    CHECK_THAT(error_of<2>("1\n-3 4\n"), Contains("line 2") && Contains("dimension ni of block 1 is -3"));
    CHECK_THAT(error_of<2>("1\n3 1\n 0 0 0 0 0 0\n"), Contains("dimension nj of block 1 is 1") && Contains("at least 2 nodes"));
    CHECK_THAT(error_of<2>("0\n"), Contains("block count 0 must be >= 1"));
    CHECK_THAT(error_of<2>("-2\n3 3\n"), Contains("block count -2 must be >= 1"));
    Bytes b{true, {}};
    b.i32(4), b.i32(1), b.i32(4), b.i32(8), b.i32(3), b.i32(-5), b.i32(8);
    CHECK_THAT(error_of<2>(b.s + std::string(200, '\0')),
               Contains("Fortran unformatted big-endian") && Contains("byte offset 20") && Contains("nj of block 1 is -5"));
  }
  SECTION("garbage") {
    CHECK_THAT(error_of<2>("hello world\n"), Contains("line 1") && Contains("expected the block count (an integer), found 'hello'"));
    CHECK_THAT(error_of<2>("1\n2 2\n0 0 zero 0 0 0 0 0\n"), Contains("line 3") && Contains("found 'zero'"));
    CHECK_THAT(error_of<2>("1\n2 2\n4*0.0 4*1.0 0 0 0 0 0 0\n"), Contains("repeat counts are not supported"));
    CHECK_THAT(error_of<2>("1\n2 2\n0 0 0 nan 0 0 0 0\n"), Contains("line 3") && Contains("x of node 4 of block 1 is 'nan', not a finite number"));
    CHECK_THAT(error_of<2>("1\n2 2\n0 0 \x01\x02 0 0 0 0 0 0\n"), Contains("byte 0x01") && Contains("not text"));
    CHECK_THAT(error_of<2>(std::string("\xff\xfe\xfd\xfc garbage", 12)), Contains("not a Plot3D grid") && Contains("ff fe fd fc"));
    std::string nan_file = build(blocks, false, false, 8);
    const double nan = std::nan("");
    std::memcpy(nan_file.data() + 4 + 16 + 8 * 7, &nan, 8);
    CHECK_THAT(error_of<2>(nan_file), Contains("coordinate x of node 8 of block 1 is not a finite number"));
    // mismatched trailing record marker
    std::string bad = fortran;
    bad[8] = 5;
    CHECK_THAT(error_of<2>(bad), Contains("byte offset 8") && Contains("does not match the leading marker"));
    // a gfortran subrecord (negative marker)
    Bytes neg{false, {}};
    neg.i32(4), neg.i32(1), neg.i32(4), neg.i32(8), neg.i32(2), neg.i32(2), neg.i32(8), neg.i32(-64);
    CHECK_THAT(error_of<2>(neg.s + std::string(68, '\0')), Contains("negative"));
  }
  SECTION("iblank files are recognised and refused") {
    Bytes b{false, {}};
    b.i32(4), b.i32(1), b.i32(4), b.i32(8), b.i32(2), b.i32(2), b.i32(8);
    b.i32(4 * 2 * 8 + 4 * 4);
    for (int k = 0; k < 8; ++k) b.f64(k);
    for (int k = 0; k < 4; ++k) b.i32(1);
    b.i32(4 * 2 * 8 + 4 * 4);
    CHECK_THAT(error_of<2>(b.s), Contains("iblank files are not supported"));
  }
  SECTION("files that cannot be opened are not format errors") {
    CHECK_THROWS_WITH(io::read_plot3d_2d("/nonexistent/dir/grid.xyz"),
                      Contains("cannot open Plot3D file '/nonexistent/dir/grid.xyz'"));
    CHECK_THROWS_WITH(io::read_plot3d_2d(std::filesystem::temp_directory_path().string()), Contains("directory"));
    CHECK_THROWS_WITH(io::write_plot3d(std::string("/nonexistent/dir/grid.xyz"), blocks),
                      Contains("cannot open Plot3D file"));
  }
  SECTION("the message names the file for path reads") {
    TempDir dir;
    const std::string path = dir.file("broken.x");
    std::ofstream(path, std::ios::binary) << fortran.substr(0, 50);
    try {
      (void)io::read_plot3d_2d(path);
      FAIL("no error");
    } catch (const io::FormatError& e) {
      CHECK(e.source() == path);
      CHECK_THAT(std::string(e.what()), Contains(path + ": byte offset"));
    }
  }
}

TEST_CASE("Plot3D writer refuses what it cannot represent", "[io][plot3d]") {
  std::stringstream ss;
  CHECK_THROWS_AS(io::write_plot3d(ss, std::vector<mesh::StructuredGrid<2>>{}), std::invalid_argument);
  CHECK_THROWS_WITH(io::write_plot3d(ss, std::vector<mesh::StructuredGrid<2>>{mesh::StructuredGrid<2>{}}),
                    Contains("block 1 has no cells"));
  auto g = curved_2d(2, 2, 1);
  g.set_node({1, 1}, Eigen::Vector2d(std::nan(""), 0.0));
  CHECK_THROWS_WITH(io::write_plot3d(ss, std::vector<mesh::StructuredGrid<2>>{curved_2d(1, 1, 0), g}),
                    Contains("block 2 has a non-finite coordinate"));
}
