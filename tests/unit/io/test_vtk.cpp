// VTK XML output read back by an independent reader: Debian's python3-vtk9 through
// tests/support/read_vts.py (run with /usr/bin/python3). Point and cell counts, bounds, array
// ranges and order-sensitive checksums must match what was written, for ASCII and appended raw
// binary .vts, a .vtm multiblock and a .pvd collection. A missing python3-vtk9 is a failure.
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

#include "hilde/gas/state_layout.hpp"
#include "hilde/io/vtk.hpp"
#include "hilde/solver/block_field.hpp"

using namespace hilde;
using Catch::Contains;

namespace {

struct ArrayFacts {
  std::string kind;
  int components = 0;
  long long tuples = 0;
  double min = 0, max = 0, sum = 0;
};
struct DatasetFacts {
  std::string type;
  long long points = -1, cells = -1;
  std::array<long long, 3> dims{};
  std::array<double, 6> bounds{};
  double pointsum = 0;
  std::map<std::string, ArrayFacts> arrays;
};
struct ReaderOutput {
  int status = -1;
  std::string text;
  std::vector<DatasetFacts> datasets;
  std::vector<double> timesteps;
};

std::string script_path() {
  return (std::filesystem::path(__FILE__).parent_path() / ".." / ".." / "support" / "read_vts.py")
      .lexically_normal()
      .string();
}

/// Runs the independent reader; REQUIREs that it ran (python3-vtk9 present) and succeeded.
ReaderOutput read_back(const std::vector<std::string>& files) {
  const std::string script = script_path();
  INFO("independent VTK reader script: " << script);
  REQUIRE(std::filesystem::exists(script));
  REQUIRE(std::filesystem::exists("/usr/bin/python3"));
  std::string cmd = "/usr/bin/python3 '" + script + "'";
  for (const auto& f : files) cmd += " '" + f + "'";
  cmd += " 2>&1";
  ReaderOutput r;
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.text.append(buf, n);
  const int raw = pclose(p);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  INFO("command: " << cmd << "\noutput:\n" << r.text);
  if (r.status == 3)
    FAIL("python3-vtk9 is not installed; the VTK output cannot be checked. Install it: apt-get install python3-vtk9 "
         "(it is listed in .ci/install-deps)");
  REQUIRE(r.status == 0);
  std::istringstream in(r.text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "timestep") {
      double t;
      ls >> t;
      r.timesteps.push_back(t);
    } else if (key == "dataset") {
      std::string label;
      r.datasets.emplace_back();
      ls >> label >> r.datasets.back().type;
    } else if (!r.datasets.empty()) {
      DatasetFacts& d = r.datasets.back();
      if (key == "points") ls >> d.points;
      else if (key == "cells") ls >> d.cells;
      else if (key == "dims") ls >> d.dims[0] >> d.dims[1] >> d.dims[2];
      else if (key == "bounds")
        for (double& b : d.bounds) ls >> b;
      else if (key == "pointsum") ls >> d.pointsum;
      else if (key == "array") {
        ArrayFacts a;
        std::string name;
        ls >> a.kind >> a.components >> a.tuples >> a.min >> a.max >> a.sum;
        std::getline(ls >> std::ws, name);  // the rest of the line: names may hold spaces
        d.arrays[name] = a;
      }
    }
  }
  return r;
}

/// The facts read_vts.py prints, computed here from what was written.
template <int D>
DatasetFacts expected(const mesh::StructuredGrid<D>& g, const std::vector<io::VtkArray>& cells,
                      const std::vector<io::VtkArray>& points) {
  DatasetFacts f;
  f.type = "vtkStructuredGrid";
  f.points = 1;
  for (int d = 0; d < 3; ++d) {
    f.dims[static_cast<std::size_t>(d)] = d < D ? g.nodes(d) : 1;
    f.points *= f.dims[static_cast<std::size_t>(d)];
    f.bounds[2 * d] = d < D ? 1e300 : 0.0;
    f.bounds[2 * d + 1] = d < D ? -1e300 : 0.0;
  }
  f.cells = g.total_cells();
  std::array<Index, D> nodes;
  for (int d = 0; d < D; ++d) nodes[d] = g.nodes(d);
  double p = 0;
  io::detail::for_each_vtk_index<D>(nodes, [&](const std::array<Index, D>& i) {
    const auto x = g.node(i);
    double w = 0;
    for (int d = 0; d < D; ++d) {
      f.bounds[2 * d] = std::min(f.bounds[2 * d], x[d]);
      f.bounds[2 * d + 1] = std::max(f.bounds[2 * d + 1], x[d]);
      w += (d + 1) * x[d];
    }
    f.pointsum += (++p) * w;
  });
  auto add = [&](const io::VtkArray& a, const char* kind) {
    ArrayFacts af{kind, a.n_components, static_cast<long long>(a.values.size()) / a.n_components, 1e300, -1e300, 0};
    for (std::size_t k = 0; k < a.values.size(); ++k) {
      af.min = std::min(af.min, a.values[k]);
      af.max = std::max(af.max, a.values[k]);
      const auto t = static_cast<double>(k / static_cast<std::size_t>(a.n_components) + 1);
      const auto c = static_cast<double>(k % static_cast<std::size_t>(a.n_components) + 1);
      af.sum += t * c * a.values[k];
    }
    f.arrays[a.name] = af;
  };
  for (const auto& a : cells) add(a, "cell");
  for (const auto& a : points) add(a, "point");
  return f;
}

void compare(const DatasetFacts& got, const DatasetFacts& want) {
  CHECK(got.type == want.type);
  CHECK(got.points == want.points);
  CHECK(got.cells == want.cells);
  CHECK(got.dims == want.dims);
  for (std::size_t k = 0; k < 6; ++k) CHECK(got.bounds[k] == Approx(want.bounds[k]).epsilon(1e-14).margin(1e-300));
  CHECK(got.pointsum == Approx(want.pointsum).epsilon(1e-12));
  for (const auto& [name, w] : want.arrays) {
    INFO("array " << name);
    REQUIRE(got.arrays.count(name) == 1);
    const ArrayFacts& a = got.arrays.at(name);
    CHECK(a.kind == w.kind);
    CHECK(a.components == w.components);
    CHECK(a.tuples == w.tuples);
    CHECK(a.min == w.min);  // exact: binary is bit-exact, ASCII uses round-trip digits
    CHECK(a.max == w.max);
    CHECK(a.sum == Approx(w.sum).epsilon(1e-12));
  }
}

template <int D>
mesh::StructuredGrid<D> curved(const std::array<Index, D>& n) {
  mesh::StructuredGrid<D> g(n);
  std::array<Index, D> nodes;
  for (int d = 0; d < D; ++d) nodes[d] = n[d] + 1;
  io::detail::for_each_vtk_index<D>(nodes, [&](const std::array<Index, D>& i) {
    typename mesh::StructuredGrid<D>::Vector x;
    const double r = 1.0 + 0.3 * i[1], t = 1.9 * i[0] / n[0];
    x[0] = r * std::cos(t);
    x[1] = r * std::sin(t) - 1.0 / 7.0;
    if constexpr (D == 3) x[2] = 0.25 * i[2] + 0.01 * i[0];
    g.set_node(i, x);
  });
  return g;
}

/// A smooth physical conserved field on the cells.
template <int D>
solver::BlockField<D> flow_field(const std::array<Index, D>& n) {
  using L = gas::StateLayout<D>;
  solver::BlockField<D> q(n, 2, L::n_vars);
  solver::for_each_cell<D>(n, [&](const std::array<Index, D>& i) {
    Real* c = q.cell(i);
    const Real rho = 1.0 + 0.1 * i[0] + 0.03 * i[1], p = 1.0 / (1.4 * 0.7 * 0.7) + 0.05 * i[D - 1];
    Real ke = 0;
    for (int d = 0; d < D; ++d) {
      const Real u = 0.6 - 0.2 * d + 0.01 * i[0] * (d + 1);
      c[L::mom(d)] = rho * u;
      ke += 0.5 * rho * u * u;
    }
    c[L::rho] = rho;
    c[L::energy] = p / 0.4 + ke;
  });
  return q;
}

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::random_device rd;
    path = std::filesystem::temp_directory_path() / ("hilde_vtk_" + std::to_string(rd()));
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  [[nodiscard]] std::string file(const std::string& name) const { return (path / name).string(); }
};

}  // namespace

TEST_CASE("VTK .vts 2D, ASCII and appended binary, read back by python3-vtk9", "[io][vtk]") {
  TempDir dir;
  const std::array<Index, 2> n{6, 4};
  const auto g = curved<2>(n);
  const auto q = flow_field<2>(n);
  std::vector<io::VtkArray> cells = io::flow_cell_arrays<2>(q, 1.4);
  cells.push_back(io::cell_variable<2>("rho E", q, gas::StateLayout<2>::energy));  // a name with a space
  const std::vector<io::VtkArray> points{io::make_point_array<2>(
      "radius", 1, g, [&](const std::array<Index, 2>& i, Real* o) { o[0] = g.node(i).norm(); })};
  std::vector<std::string> files;
  for (auto enc : {io::VtkEncoding::ascii, io::VtkEncoding::appended_raw}) {
    files.push_back(dir.file(enc == io::VtkEncoding::ascii ? "a2.vts" : "b2.vts"));
    io::write_vts<2>(files.back(), g, cells, points, io::VtkOptions{enc, std::nullopt});
  }
  const ReaderOutput r = read_back(files);
  REQUIRE(r.datasets.size() == 2);
  const DatasetFacts want = expected<2>(g, cells, points);
  for (const auto& d : r.datasets) compare(d, want);
  // what a user looks at in ParaView: the velocity is a 3-vector, w = 0 in 2D; Mach is plausible
  CHECK(r.datasets[0].arrays.at("velocity").components == 3);
  CHECK(r.datasets[0].arrays.at("Mach").min > 0.5);
  CHECK(r.datasets[0].arrays.at("Mach").max < 1.0);
}

TEST_CASE("VTK .vts 3D with a time value, read back by python3-vtk9", "[io][vtk]") {
  TempDir dir;
  const std::array<Index, 3> n{3, 4, 2};
  const auto g = curved<3>(n);
  const auto q = flow_field<3>(n);
  const std::vector<io::VtkArray> cells = io::flow_cell_arrays<3>(q, 1.4);
  const std::string a = dir.file("a3.vts"), b = dir.file("b3.vts");
  io::write_vts<3>(a, g, cells, {}, io::VtkOptions{io::VtkEncoding::ascii, 0.125});
  io::write_vts<3>(b, g, cells, {}, io::VtkOptions{io::VtkEncoding::appended_raw, 0.25});
  const ReaderOutput r = read_back({a, b});
  REQUIRE(r.datasets.size() == 2);
  const DatasetFacts want = expected<3>(g, cells, {});
  for (const auto& d : r.datasets) compare(d, want);
  CHECK(r.datasets[0].arrays.at("TimeValue").min == 0.125);
  CHECK(r.datasets[1].arrays.at("TimeValue").kind == "field");
  CHECK(r.datasets[1].arrays.at("TimeValue").max == 0.25);
}

TEST_CASE("VTK .vtm multiblock and .pvd collection, read back by python3-vtk9", "[io][vtk]") {
  TempDir dir;
  const std::vector<mesh::StructuredGrid<2>> grids{curved<2>({5, 3}), curved<2>({2, 6})};
  const std::vector<std::vector<io::VtkArray>> data{io::flow_cell_arrays<2>(flow_field<2>({5, 3}), 1.4),
                                                    io::flow_cell_arrays<2>(flow_field<2>({2, 6}), 1.4)};
  const std::string vtm = dir.file("step0.vtm");
  const auto files = io::write_multiblock<2>(vtm, grids, data);
  CHECK(files == std::vector<std::string>{"step0_0.vts", "step0_1.vts"});
  io::write_multiblock<2>(dir.file("step1.vtm"), grids, data, io::VtkOptions{io::VtkEncoding::ascii, 1.5});
  const std::string pvd = dir.file("run.pvd");
  io::write_pvd(pvd, {{0.0, "step0.vtm", 0}, {1.5, "step1.vtm", 0}});

  const ReaderOutput r = read_back({vtm});
  REQUIRE(r.datasets.size() == 2);
  compare(r.datasets[0], expected<2>(grids[0], data[0], {}));
  compare(r.datasets[1], expected<2>(grids[1], data[1], {}));

  const ReaderOutput t = read_back({pvd});
  CHECK(t.timesteps == std::vector<double>{0.0, 1.5});
  REQUIRE(t.datasets.size() == 4);
  for (std::size_t k = 0; k < 4; ++k) compare(t.datasets[k], expected<2>(grids[k % 2], data[k % 2], {}));
}

TEST_CASE("VTK writer refuses inconsistent arrays", "[io][vtk]") {
  const auto g = curved<2>({3, 2});
  std::ostringstream out;
  io::VtkArray short_array{"p", 1, std::vector<Real>(5, 1.0)};
  CHECK_THROWS_WITH(io::write_vts<2>(out, g, {short_array}), Contains("cell array 'p' holds 5 values, expected 6 x 1"));
  io::VtkArray ok{"p", 1, std::vector<Real>(6, 1.0)};
  CHECK_THROWS_WITH(io::write_vts<2>(out, g, {ok, ok}), Contains("two cell arrays are named 'p'"));
  CHECK_THROWS_WITH(io::write_vts<2>(out, g, {io::VtkArray{"", 1, std::vector<Real>(6, 1.0)}}), Contains("no name"));
  io::VtkArray nan_array{"q", 1, std::vector<Real>(6, std::nan(""))};
  CHECK_THROWS_WITH(io::write_vts<2>(out, g, {nan_array}, {}, io::VtkOptions{io::VtkEncoding::ascii, std::nullopt}),
                    Contains("non-finite") && Contains("appended_raw"));
  CHECK_NOTHROW(io::write_vts<2>(out, g, {nan_array}));  // binary keeps NaN (diverged runs stay inspectable)
  CHECK_THROWS_WITH(io::write_vts<2>(std::string("/nonexistent/dir/x.vts"), g, {ok}), Contains("cannot open VTK file"));
  CHECK_THROWS_AS(io::write_vtm("/tmp/x.vtm", {"a.vts"}, {"a", "b"}), std::invalid_argument);
}
