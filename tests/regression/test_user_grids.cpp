// Users' own grids through the steady_airfoil driver: a one-block C-grid round the 12 % ellipse
// from a Plot3D file (the driver splits it at the ends of its wake cut and finds the interfaces from
// the nodes), the same pieces with two of them rotated (the same forces), the symmetric grid's zero
// lift at zero incidence; a multi-block file with grid.blocks and a grid without a body are refused.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "hilde/io/plot3d.hpp"
#include "hilde/mesh/connect.hpp"
#include "steady_airfoil/steady_airfoil.hpp"
#include "support/driver_files.hpp"
#include "support/ellipse_ogrid.hpp"
#include "support/orientations.hpp"

using namespace hilde;
namespace ex = hilde::examples;

namespace {

std::filesystem::path scratch() { return test_support::scratch_folder("hilde_user_grid_tests"); }

std::string write_case(const std::string& name, const std::string& text) {
  return test_support::write_text(scratch(), name, text);
}

}  // namespace

TEST_CASE("steady_airfoil: a user's one-block C-grid and the same blocks rotated run from Plot3D",
          "[regression][airfoil][implicit][orientation]") {
  // the 12 % ellipse at M = 0.5: its one-block C-grid (16 + 64 + 16 x 24 cells, split by the driver
  // at the ends of the wake cut), the same three pieces as separate blocks in a file with two of
  // them rotated; implicit Euler
  auto run = [](const std::string& name, const std::vector<mesh::StructuredGrid<2>>& blocks, Real alpha_deg,
                std::vector<std::string>* said = nullptr) {
    const std::string grid = (scratch() / (name + ".xyz")).string();
    io::write_plot3d<2>(grid, blocks);
    auto cfg = ex::load_steady_airfoil_case(write_case(
        name + ".toml", "[geometry]\ngrid_file = \"" + grid + "\"\n[flow]\nmach = 0.5\nalpha_deg = " +
                            std::to_string(alpha_deg) + "\nvortex_correction = false\n[solver]\ncfl = 50\ncfl_ramp = 20\n" +
                            "sweeps = 2\nmax_iterations = 800\nresidual_drop_orders = 10\n[output]\nevery = 0\n"));
    cfg.directory.clear();
    ex::AirfoilHooks hooks;
    hooks.message = [&](const std::string& m) {
      if (said) said->push_back(m);
    };
    return ex::run_steady_airfoil(cfg, hooks);
  };
  const auto c_grid = testing::ellipse_cgrid(16, 64, 24);
  std::vector<std::string> said;
  const auto c2 = run("cgrid_a2", {c_grid}, 2.0, &said);
  INFO(c2.stop_detail << ": " << c2.drop_orders << " orders in " << c2.iterations << " iterations, cl " << c2.cl << ", cd "
                      << c2.cd << ", cm " << c2.cm);
  CHECK(c2.stop == ex::StopReason::converged);
  CHECK(c2.blocks == 3);
  CHECK(c2.cells == (16 + 64 + 16) * 24);
  CHECK(c2.chord == Approx(1.0).epsilon(1e-12));
  bool named = false, counted = false;
  for (const auto& m : said) {
    named = named || m.find("1 block(s) in the file, 3 after splitting") != std::string::npos;
    counted = counted || m.rfind("3 blocks, 2304 cells;", 0) == 0;
  }
  CHECK(named);
  CHECK(counted);
  // the same pieces, the lower wake turned by 180 deg and the upper by 90 deg: the same flow
  mesh::MultiBlockGrid<2> pieces = mesh::connect_blocks<2>({c_grid}).grid;
  mesh::reorient<2>(pieces, 0, testing::quarter_turn(2));
  mesh::reorient<2>(pieces, 2, testing::quarter_turn(3));
  const auto r2 = run("cgrid_rotated", pieces.blocks, 2.0);
  INFO("rotated pieces: " << r2.drop_orders << " orders in " << r2.iterations << " iterations, cl " << r2.cl);
  CHECK(r2.stop == ex::StopReason::converged);
  CHECK(r2.blocks == 3);
  CHECK(std::abs(r2.cl - c2.cl) < 1e-8);
  CHECK(std::abs(r2.cd - c2.cd) < 1e-8);
  CHECK(std::abs(r2.cm - c2.cm) < 1e-8);
  // (no comparison with the O-grid's lift: the ellipse has no sharp trailing edge, so its inviscid
  // circulation is set by the grid's dissipation, 0.171 here, 0.147 on the 64 x 24 O-grid)
  // the C-grid is mirror-symmetric about the wake cut: no lift at zero incidence
  const auto c0 = run("cgrid_a0", {c_grid}, 0.0);
  CHECK(c0.stop == ex::StopReason::converged);
  CHECK(std::abs(c0.cl) < 1e-10);
  CHECK(std::abs(c0.cm) < 1e-10);
}

TEST_CASE("steady_airfoil: a multi-block grid file refuses grid.blocks and a grid without a body", "[regression][airfoil][case]") {
  const auto g = testing::ellipse_cgrid(8, 32, 12);
  const std::string grid = (scratch() / "cgrid_small.xyz").string();
  io::write_plot3d<2>(grid, g);
  auto cfg = ex::load_steady_airfoil_case(
      write_case("cgrid_blocks.toml", "[geometry]\ngrid_file = \"" + grid + "\"\n[grid]\nblocks = [4, 2]\n[output]\nevery = 0\n"));
  cfg.directory.clear();
  CHECK_THROWS_WITH(ex::run_steady_airfoil(cfg), Catch::Contains("grid.blocks splits a one-block O-grid") &&
                                                     Catch::Contains("remove grid.blocks"));
  // a block with no body inside: one boundary curve
  mesh::StructuredGrid<2> box({8, 8});
  for (Index i = 0; i <= 8; ++i)
    for (Index j = 0; j <= 8; ++j) box.set_node({i, j}, Eigen::Vector2d(Real(i), Real(j)));
  const std::string box_file = (scratch() / "box.xyz").string();
  io::write_plot3d<2>(box_file, box);
  auto bc = ex::load_steady_airfoil_case(
      write_case("box.toml", "[geometry]\ngrid_file = \"" + box_file + "\"\n[output]\nevery = 0\n"));
  bc.directory.clear();
  CHECK_THROWS_WITH(ex::run_steady_airfoil(bc), Catch::Contains(box_file) && Catch::Contains("no body inside the far field"));
  // an O-grid whose seam is off by 1e-6: not taken for an O-grid, and the message says why
  auto o = testing::ellipse_ogrid(32, 12);
  for (Index j = 0; j <= 12; ++j) o.set_node({32, j}, o.node({32, j}) + Eigen::Vector2d(0, 1e-6));
  const std::string o_file = (scratch() / "ogrid_open_seam.xyz").string();
  io::write_plot3d<2>(o_file, o);
  auto oc = ex::load_steady_airfoil_case(
      write_case("ogrid_open_seam.toml", "[geometry]\ngrid_file = \"" + o_file + "\"\n[output]\nevery = 0\n"));
  oc.directory.clear();
  CHECK_THROWS_WITH(ex::run_steady_airfoil(oc), Catch::Contains("no body inside the far field") &&
                                                    Catch::Contains("i = 0 and i = ni-1 differ by up to 1e-06"));
}
