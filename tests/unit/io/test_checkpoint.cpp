// The checkpoint pieces (io/binary_archive.hpp, io/checkpoint.hpp): a round trip returns every
// value bit for bit, the write is atomic (the target appears only on commit), and damaged or
// mismatched files fail with the file's name and what was being read.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "hilde/io/checkpoint.hpp"

using namespace hilde;

namespace {
struct Levels {  // the shape of solver::MultiBlockSolver::TimeLevels
  std::vector<field::BlockField<2>> u, qn, qnm1;
  Real time = 0;
  Index steps = 0, iterations = 0;
};
struct Row {
  Index step;
  Real t, h;
  bool converged;
};
constexpr io::Magic magic = "hilde-test-ck01";

std::vector<field::BlockField<2>> fields(Real seed) {
  std::vector<field::BlockField<2>> st;
  st.emplace_back(std::array<Index, 2>{4, 3}, 3, 5);
  st.emplace_back(std::array<Index, 2>{2, 5}, 3, 5);
  Real v = seed;
  for (auto& f : st)
    for (std::size_t k = 0; k < f.size(); ++k) f.raw()[k] = (v += 0.1234567890123);
  return st;
}
std::string scratch(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / "hilde_checkpoint_tests";
  std::filesystem::create_directories(d);
  return (d / name).string();
}
bool same(const std::vector<field::BlockField<2>>& a, const std::vector<field::BlockField<2>>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t l = 0; l < a.size(); ++l) {
    if (a[l].size() != b[l].size() || a[l].cells() != b[l].cells()) return false;
    for (std::size_t k = 0; k < a[l].size(); ++k)
      if (a[l].raw()[k] != b[l].raw()[k]) return false;
  }
  return true;
}
void write_file(const std::string& path, const Levels& lv, const structure::PitchPlunge2Dof::Checkpoint& ck,
                const std::vector<Row>& rows) {
  io::BinaryWriter w(path);
  io::put_magic(w, magic);
  w.put_string("fingerprint of the case");
  io::put_time_levels(w, lv);
  io::put_structure(w, ck);
  io::put_records(w, rows);
  io::put_magic(w, magic);
  REQUIRE_FALSE(std::filesystem::exists(path));  // nothing at the target before commit
  w.commit();
}
}  // namespace

TEST_CASE("checkpoint pieces: a round trip is exact", "[io][checkpoint]") {
  const std::string path = scratch("round_trip.bin");
  std::filesystem::remove(path);
  Levels lv{fields(1), fields(2), {}, 12.34, 1234, 56789};
  structure::PitchPlunge2Dof::Checkpoint ck;
  ck.state << 1e-3, 0.0123, -2e-4, 3.5e-3;
  ck.state_n = ck.state * 0.5;
  ck.state_nm1 = ck.state * 0.25;
  ck.bdf2_available = true;
  ck.steps = 77;
  ck.time = 0.77;
  ck.dt = 0.01;
  const std::vector<Row> rows{{1, 0.01, 1e-4, true}, {2, 0.02, 2e-4, false}};
  write_file(path, lv, ck, rows);
  REQUIRE_FALSE(std::filesystem::exists(path + ".tmp"));

  io::BinaryReader r(path);
  io::expect_magic(r, magic, "magic", "wrong magic");
  CHECK(r.get_string("fingerprint") == "fingerprint of the case");
  Levels back{fields(0), {}, {}, 0, 0, 0};  // u gives the shape
  io::get_time_levels(r, back);
  CHECK(same(back.u, lv.u));
  CHECK(same(back.qn, lv.qn));
  CHECK(back.qnm1.empty());
  CHECK(back.time == lv.time);
  CHECK(back.steps == lv.steps);
  CHECK(back.iterations == lv.iterations);
  const auto ck2 = io::get_structure(r);
  CHECK(ck2.state == ck.state);
  CHECK(ck2.state_n == ck.state_n);
  CHECK(ck2.state_nm1 == ck.state_nm1);
  CHECK(ck2.bdf2_available);
  CHECK(ck2.steps == 77);
  CHECK(ck2.time == 0.77);
  CHECK(ck2.dt == 0.01);
  const auto rows2 = io::get_records<Row>(r, "history");
  REQUIRE(rows2.size() == 2);
  CHECK(rows2[1].step == 2);
  CHECK(rows2[1].h == 2e-4);
  CHECK_FALSE(rows2[1].converged);
  CHECK_NOTHROW(io::expect_magic(r, magic, "end marker", "damaged"));
}

TEST_CASE("checkpoint pieces: damaged and mismatched files name the file and the part", "[io][checkpoint]") {
  const std::string path = scratch("damaged.bin");
  std::filesystem::remove(path);
  const Levels lv{fields(1), {}, {}, 1, 2, 3};
  write_file(path, lv, {}, {});
  SECTION("another shape") {
    io::BinaryReader r(path);
    io::expect_magic(r, magic, "magic", "wrong magic");
    (void)r.get_string("fingerprint");
    Levels other;
    other.u.emplace_back(std::array<Index, 2>{4, 3}, 3, 5);  // one block where the file has two
    CHECK_THROWS_WITH(io::get_time_levels(r, other),
                      Catch::Contains(path) && Catch::Contains("state: 2 blocks, this case has 1"));
  }
  SECTION("truncated") {
    const auto n = std::filesystem::file_size(path);
    std::filesystem::resize_file(path, n - 10);  // into the 16-byte end marker
    io::BinaryReader r(path);
    io::expect_magic(r, magic, "magic", "wrong magic");
    (void)r.get_string("fingerprint");
    Levels back{fields(0), {}, {}, 0, 0, 0};
    io::get_time_levels(r, back);
    (void)io::get_structure(r);
    (void)io::get_records<Row>(r, "history");
    CHECK_THROWS_WITH(io::expect_magic(r, magic, "end marker", "damaged"),
                      Catch::Contains(path) && Catch::Contains("truncated at end marker"));
  }
  SECTION("another file") {
    io::BinaryReader r(path);
    constexpr io::Magic other = "something-else1";
    CHECK_THROWS_WITH(io::expect_magic(r, other, "magic", "not a checkpoint of this kind"),
                      Catch::Contains(path) && Catch::Contains("not a checkpoint of this kind"));
  }
  CHECK_THROWS_WITH(io::BinaryReader(scratch("does_not_exist.bin")), Catch::Contains("does_not_exist.bin"));
}
