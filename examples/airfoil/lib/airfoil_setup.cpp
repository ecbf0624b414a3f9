// What steady_airfoil, lco2d and lco3d share about an airfoil case: the scheme and model labels,
// the grid keys of a case file, and the discrete problem (the O-grid generated or read, split into
// blocks, the free stream and the moment reference). With the viscous solver configurations of this
// folder it is the library lco2d links, so the main job builds without steady_airfoil's Euler
// configurations. Non-generic (docs/contributing.md, "Edges stay non-generic").
#include <algorithm>
#include <array>
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "common/cli.hpp"
#include "common/data.hpp"
#include "hilde/io/case_file.hpp"
#include "hilde/io/plot3d.hpp"
#include "hilde/mesh/connect.hpp"
#include "hilde/mesh/airfoil.hpp"
#include "hilde/mesh/ogrid.hpp"
#include "steady_airfoil/lib/run_airfoil_impl.hpp"
#include "steady_airfoil/steady_airfoil.hpp"

namespace hilde::examples {

std::string airfoil_scheme_label(AirfoilScheme s) {
  switch (s) {
    case AirfoilScheme::weno5_lde: return "WENO5+LDE";
    case AirfoilScheme::weno5_roe: return "WENO5+Roe";
    case AirfoilScheme::muscl_roe: return "MUSCL(vanLeer)+Roe";
  }
  return "?";
}

std::string flow_model_key(FlowModel m) {
  switch (m) {
    case FlowModel::euler: return "euler";
    case FlowModel::laminar: return "laminar";
    case FlowModel::sa: return "sa";
  }
  return "?";
}

void read_airfoil_grid_keys(io::CaseFile& cf, SteadyAirfoilConfig& c) {
  // [geometry]
  const bool has_coords = cf.present("geometry.coordinates"), has_grid = cf.present("geometry.grid_file");
  const auto coords = cf.path("geometry.coordinates", "",
                              "airfoil coordinates, Selig or Lednicer format; when neither this nor "
                              "geometry.grid_file is given: the NLR 7301 of test case 77 shipped in the "
                              "repository, examples/data/nlr7301.dat [file]");
  const auto grid_file = cf.path("geometry.grid_file", "",
                                 "2D Plot3D grid instead of coordinates: one O-grid block (wall at j = 0, far field "
                                 "at j = nj-1, i clockwise with the O-cut i = 0 == i = ni-1), or any blocks in any "
                                 "orientation whose interfaces are found from coinciding nodes (a one-block C-grid "
                                 "is split at its wake cut); the curve that encloses the rest is the far field, "
                                 "the others walls (docs/grids.md) [file]");
  if (has_coords) c.coordinates = coords.string();
  if (has_grid) c.grid_file = grid_file.string();
  if (has_coords && has_grid)
    cf.fail("geometry.grid_file", "give either geometry.coordinates or geometry.grid_file, not both");
  // [grid]
  const char* generated = " (generated grids only)";
  c.ni = cf.integer("grid.ni", io::IntRange::closed(17, 20001), 193,
                    std::string("nodes around the airfoil, the O-cut node counted twice") + generated + " [-]");
  c.nj = cf.integer("grid.nj", io::IntRange::closed(9, 20001), 97,
                    std::string("nodes from the wall to the far field") + generated + " [-]");
  c.y_plus = cf.real("grid.y_plus", io::Range{.low = 1e-3, .high = 1e3}, c.viscous() ? 1.0 : 10.0,
                     std::string("target y+ of the first node off the wall (sets the first spacing; a turbulent "
                                 "skin-friction estimate); default 1 for flow.model = \"sa\" and \"laminar\", 10 for "
                                 "Euler (docs/validation.md, section 4)") +
                         generated + " [-]");
  c.reynolds = cf.real("grid.reynolds", io::Range{.low = 1e2, .high = 1e10}, c.flow_reynolds,
                       std::string("chord Reynolds number of the y+ estimate; default flow.reynolds") + generated +
                           " [-]");
  c.first_spacing = cf.real("grid.first_spacing", io::Range::closed(0, 0.1), 0.0,
                            std::string("first layer height; > 0 overrides grid.y_plus") + generated + " [chord]");
  c.farfield = cf.real("grid.farfield", io::Range::closed(1, 1e4), 20.0,
                       std::string("smallest distance of the far-field boundary from the airfoil") + generated +
                           " [chord]");
  c.le_spacing = cf.real("grid.le_spacing", io::Range{.low = 0, .high = 0.5, .open_low = true, .open_high = true}, 0.002,
                         std::string("surface interval at the leading edge, an upper bound (the curvature limit may "
                                     "refine it)") + generated + " [chord]");
  c.te_spacing = cf.real("grid.te_spacing", io::Range{.low = 0, .high = 0.5, .open_low = true, .open_high = true}, 0.0005,
                         std::string("surface interval at the trailing edge (a smooth closed contour such as a circle: at "
                                     "its point of largest x)") + generated + " [chord]");
  const auto blocks = cf.real_list("grid.blocks", io::Range::closed(1, 1000), io::ListLength::exactly(2), {8, 2},
                                   "blocks around x blocks off the wall of the split grid (generated grids and "
                                   "one-block O-grid files) [-]");
  c.blocks_given = cf.present("grid.blocks");
  for (int a = 0; a < 2; ++a) {
    const double b = blocks[std::size_t(a)];
    if (b != std::floor(b)) cf.fail("grid.blocks", "entries must be whole numbers");
    c.blocks[std::size_t(a)] = static_cast<int>(b);
  }
  if (has_grid)
    for (const char* k : {"grid.ni", "grid.nj", "grid.y_plus", "grid.reynolds", "grid.first_spacing", "grid.farfield",
                          "grid.le_spacing", "grid.te_spacing"})
      if (cf.present(k)) cf.fail(k, "applies to generated grids only, not to geometry.grid_file");
}

namespace {

void say(const AirfoilHooks& hooks, const std::string& s) {
  if (hooks.message) hooks.message(s);
}

mesh::BlockSides<2> ogrid_sides(bool rans) {
  return mesh::o_grid_sides(rans ? mesh::SideKind::no_slip_wall : mesh::SideKind::slip_wall);
}

/// The largest distance between the nodes i = 0 and i = ni - 1 of a block, and the largest wall
/// interval: an O-grid's seam coincides to 1e-9 of that.
std::array<Real, 2> seam_gap(const mesh::StructuredGrid<2>& grid) {
  const Index ni = grid.nodes(0), nj = grid.nodes(1);
  Real gap = 0, size = 0;
  for (Index j = 0; j < nj; ++j) gap = std::max(gap, (grid.node({0, j}) - grid.node({ni - 1, j})).norm());
  for (Index i = 0; i + 1 < ni; ++i) size = std::max(size, (grid.node({i + 1, 0}) - grid.node({i, 0})).norm());
  return {gap, std::max(size, Real(1e-300))};
}

/// One block whose nodes i = 0 and i = ni - 1 coincide: the O-grid of the file format's first form.
bool is_o_grid(const mesh::StructuredGrid<2>& grid) {
  const auto [gap, size] = seam_gap(grid);
  return gap <= 1e-9 * size;
}

void set_reference(detail::AirfoilProblem& pb, const SteadyAirfoilConfig& cfg, const Eigen::Vector2d& le,
                   const Eigen::Vector2d& te) {
  pb.chord = (te - le).norm();
  const Eigen::Vector2d ref = le + cfg.moment_x * (te - le);
  pb.x_ref = ref[0];
  pb.y_ref = ref[1];
  pb.quarter_chord = le + 0.25 * (te - le);
  const Real alpha = cfg.alpha_deg * 3.14159265358979323846 / 180.0;
  pb.free_stream.rho = 1;
  pb.free_stream.u << std::cos(alpha), std::sin(alpha);
  pb.free_stream.p = 1.0 / (cfg.gamma * cfg.mach * cfg.mach);
}

/// A user's multi-block grid (or one block that is not an O-grid): interfaces from coinciding nodes
/// (mesh::connect_blocks, any orientation; a one-block C-grid split at its wake cut), left-handed
/// blocks mirrored, the enclosing boundary curve the far field and the others walls; the chord from
/// the wall nodes (trailing edge: the one of largest x; leading edge: the one farthest from it).
detail::AirfoilProblem multiblock_problem(const SteadyAirfoilConfig& cfg, std::vector<mesh::StructuredGrid<2>> blocks,
                                          const AirfoilHooks& hooks) {
  if (cfg.blocks_given)
    throw std::invalid_argument(fmt::format("grid.blocks splits a one-block O-grid; {} has {} block(s) that are used as "
                                            "they are: remove grid.blocks", cfg.grid_file, blocks.size()));
  detail::AirfoilProblem pb;
  mesh::MultiBlockGrid<2> raw;
  raw.blocks = std::move(blocks);
  raw.sides.resize(raw.blocks.size());
  const auto mirrored = mesh::make_right_handed(raw);
  const std::array<Real, 2> single_seam = raw.blocks.size() == 1 ? seam_gap(raw.blocks.front()) : std::array<Real, 2>{0, 0};
  mesh::Connection<2> c;
  try {
    c = mesh::connect_blocks<2>(std::move(raw.blocks));
    mesh::name_body_and_far_field(c, cfg.viscous() ? mesh::SideKind::no_slip_wall : mesh::SideKind::slip_wall);
  } catch (const std::invalid_argument& e) {
    // one block whose i = 0 and i = ni - 1 lines nearly meet: most likely an O-grid with a seam that is off
    std::string hint;
    if (single_seam[1] > 0 && single_seam[0] < 0.1 * single_seam[1])
      hint = fmt::format(" (if this is an O-grid: its nodes i = 0 and i = ni-1 differ by up to {:.3g}, more than 1e-9 "
                         "of the largest wall interval {:.3g}, so the seam was not taken for one)",
                         single_seam[0], single_seam[1]);
    throw std::invalid_argument(fmt::format("{}: {}{}", cfg.grid_file, e.what(), hint));
  }
  Index cells = 0;
  Eigen::Vector2d te(-std::numeric_limits<Real>::infinity(), 0), le = te;
  std::vector<Eigen::Vector2d> wall, far;
  for (const auto& b : c.boundaries) {
    const auto& g = c.grid.blocks[std::size_t(b.block)];
    const int t = 1 - b.axis;
    const bool is_wall = c.grid.sides[std::size_t(b.block)](b.axis, b.side).kind != mesh::SideKind::far_field;
    for (Index k = 0; k <= g.cells(t); ++k) {
      std::array<Index, 2> i{};
      i[std::size_t(b.axis)] = b.side == mesh::Side::high ? g.cells(b.axis) : 0;
      i[std::size_t(t)] = k;
      (is_wall ? wall : far).push_back(g.node(i));
    }
  }
  for (const auto& x : wall)
    if (x[0] > te[0]) te = x;
  le = te;
  for (const auto& x : wall)
    if ((x - te).norm() > (le - te).norm()) le = x;
  for (const auto& g : c.grid.blocks) cells += g.total_cells();
  set_reference(pb, cfg, le, te);
  pb.farfield_distance = std::numeric_limits<Real>::infinity();
  for (const auto& x : far) pb.farfield_distance = std::min(pb.farfield_distance, (x - pb.quarter_chord).norm() / pb.chord);
  pb.line_axes = mesh::wall_normal_axes<2>(c.grid, 1);
  say(hooks, fmt::format("grid: {} ({} block(s) in the file, {} after splitting at partial interfaces{}; {} cells; "
                         "chord {:.4g} from the wall nodes, far field {:.1f} c)",
                         cfg.grid_file, c.grid.size() - c.splits, c.grid.size(),
                         mirrored.empty() ? "" : fmt::format(", {} mirrored to right-handed", mirrored.size()), cells,
                         pb.chord, pb.farfield_distance));
  pb.grid = std::move(c.grid);
  return pb;
}

}  // namespace

detail::AirfoilProblem detail::make_airfoil_problem(const SteadyAirfoilConfig& cfg, const AirfoilHooks& hooks) {
  detail::AirfoilProblem pb;
  mesh::StructuredGrid<2> grid({1, 1});
  Eigen::Vector2d le, te;
  if (!cfg.grid_file.empty()) {
    std::vector<mesh::StructuredGrid<2>> blocks;
    try {
      blocks = io::read_plot3d_2d(cfg.grid_file);
    } catch (const io::FormatError&) {
      throw;
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(e.what());
    }
    if (blocks.size() != 1 || !is_o_grid(blocks.front())) return multiblock_problem(cfg, std::move(blocks), hooks);
    grid = std::move(blocks.front());
    const Index ni = grid.nodes(0), nj = grid.nodes(1);
    // trailing edge: the seam node on the wall; leading edge: the wall node farthest from it
    te = grid.node({0, 0});
    le = te;
    for (Index i = 0; i < ni; ++i)
      if ((grid.node({i, 0}) - te).norm() > (le - te).norm()) le = grid.node({i, 0});
    say(hooks, fmt::format("grid: {} ({} x {} nodes, Plot3D)", cfg.grid_file, ni, nj));
  } else {
    const std::string path = cfg.coordinates.empty() ? default_nlr7301_coordinates("set geometry.coordinates in a case file") : cfg.coordinates;
    const auto coords = mesh::read_airfoil(path);
    mesh::OGridOptions opt;
    opt.ni = cfg.ni;
    opt.nj = cfg.nj;
    opt.y_plus = cfg.y_plus;
    opt.reynolds = cfg.reynolds;
    opt.first_spacing = cfg.first_spacing;
    opt.farfield = cfg.farfield;
    opt.le_spacing = cfg.le_spacing;
    opt.te_spacing = cfg.te_spacing;
    auto o = mesh::generate_ogrid(coords, opt);
    le = o.contour.le_point;
    te = o.contour.te_point;
    const auto& q = o.quality;
    say(hooks, fmt::format("grid: O-grid around '{}'{}: {} x {} nodes, first spacing {:.3e} c, far field {:.1f} c, "
                           "max skewness {:.1f} deg, max growth {:.3f}",
                           path, coords.name.empty() ? "" : " (" + coords.name + ")", q.ni, q.nj, o.first_spacing,
                           q.farfield_min, q.max_skewness_deg, q.max_growth_j));
    grid = std::move(o.grid);
  }
  pb.ni = grid.nodes(0);
  pb.nj = grid.nodes(1);
  for (int a = 0; a < 2; ++a)
    if (cfg.blocks[std::size_t(a)] > grid.cells(a) / 3)
      throw std::invalid_argument(fmt::format("grid.blocks = [{}, {}]: blocks along axis {} would be thinner than the "
                                              "3 ghost layers of the {} x {} cell grid",
                                              cfg.blocks[0], cfg.blocks[1], a, grid.cells(0), grid.cells(1)));
  set_reference(pb, cfg, le, te);
  pb.grid = mesh::split_block<2>(grid, ogrid_sides(cfg.viscous()), cfg.blocks);
  pb.farfield_distance = std::numeric_limits<Real>::infinity();
  for (Index i = 0; i < pb.ni; ++i)
    pb.farfield_distance = std::min(pb.farfield_distance, (grid.node({i, pb.nj - 1}) - pb.quarter_chord).norm() / pb.chord);
  return pb;
}

}  // namespace hilde::examples
