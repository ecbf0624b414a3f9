// The ellipse O-grid case split 4 x 2 and distributed over however many ranks mpirun starts
// (ctest runs 1, 2 and 4): the states are bitwise those of a single-block run computed on every
// rank, the residual history is that run's to round-off and bitwise that of the 4 x 2 split in one
// process, forces and surface data agree, and 1 or 2 OpenMP threads change nothing. Also the
// distributed halo exchange against the serial one (aligned and oriented blocks), and a
// non-physical state failing alike on every rank; in 3D, the exchange of coordinates across a
// translated periodic span; and the 3D RANS/DDES composition of lco3d (WENO5 + LDE + Central4 +
// SA-DDES) on the NLR 7301 section extruded into 24 blocks, implicit and dual time, bitwise against
// the same 24 blocks in one process, and with 1 and 2 threads (the 3D DES issue's verification iv).
// Every check is a CHECK, never a REQUIRE: a rank leaving a test case early would leave the others
// waiting in a collective.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/mesh/airfoil.hpp"
#include "hilde/mesh/extrude.hpp"
#include "hilde/mesh/metrics.hpp"
#include "hilde/mesh/ogrid.hpp"
#include "hilde/parallel/block_partition.hpp"
#include "hilde/parallel/communicator.hpp"
#include "hilde/parallel/mpi_communicator.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/halo.hpp"
#include "hilde/solver/halo_exchange.hpp"
#include "hilde/solver/multiblock_solver.hpp"
#include "hilde/solver/physics.hpp"
#include "hilde/turbulence/des.hpp"
#include "hilde/viscous/central4.hpp"
#include "support/airfoils.hpp"
#include "support/ellipse_ogrid.hpp"
#include "support/orientations.hpp"

#if defined(HILDE_USE_OPENMP) && defined(_OPENMP)
#include <omp.h>
#endif

using namespace hilde;

namespace {
using Mpi = parallel::MpiCommunicator;
using Serial = parallel::SerialCommunicator;
template <class C>
using Solver = solver::MultiBlockSolver<2, reconstruction::Weno5, flux::LowDiffusionECusp, time::SspRk3, 0, C>;
using Fields = std::vector<solver::BlockField<2>>;

constexpr Index ni = 48, nj = 24;
constexpr int steps = 20;

Solver<Mpi> distributed() {
  return Solver<Mpi>(testing::ellipse_blocks(ni, nj, {4, 2}), testing::ellipse_free_stream(0.02), {}, {}, {}, {}, {},
                     Mpi{});
}

/// Largest |difference| between the distributed blocks and the single block they came from.
template <class A, class B>
Real max_state_difference(const A& dist, const B& one) {
  Real diff = 0;
  for (int l = 0; l < dist.local_blocks(); ++l) {
    const int b = dist.partition().global_id(l);
    const auto o = dist.grid().origin[std::size_t(b)];
    solver::for_each_cell<2>(dist.geometry(b).cells(), [&](const std::array<Index, 2>& i) {
      diff = std::max(diff, (dist.cell(b, i) - one.cell(0, {i[0] + o[0], i[1] + o[1]})).cwiseAbs().maxCoeff());
    });
  }
  return diff;
}

/// Runs `pseudo` implicit pseudo iterations and then `steps` dual-time steps of dt on both solvers
/// (the same options); returns how many of them gave bitwise equal norms, and their number.
template <class A, class B>
std::pair<int, int> same_iterations(A& ref, B& dist, const time::ImplicitOptions& io, int pseudo,
                                    const time::DualTimeOptions& dt, int steps) {
  int bitwise = 0, total = 0;
  for (int it = 0; it < pseudo; ++it, ++total) {
    const auto r = ref.implicit_pseudo_step(io), d = dist.implicit_pseudo_step(io);
    bitwise += r.l2 == d.l2 && r.max == d.max;
  }
  for (int step = 0; step < steps; ++step, ++total) {
    const auto r = ref.dual_time_step(dt, io), d = dist.dual_time_step(dt, io);
    bitwise += r.inner == d.inner && r.last_l2 == d.last_l2 && r.last_max == d.last_max;
  }
  return {bitwise, total};
}

template <int D>
bool same_bits(const solver::BlockField<D>& a, const solver::BlockField<D>& b) {
  return a.size() == b.size() && std::memcmp(a.raw(), b.raw(), a.size() * sizeof(Real)) == 0;
}

/// Whether the cells of two fields (not their ghosts) hold the same bits.
template <int D>
bool same_cells(const solver::BlockField<D>& a, const solver::BlockField<D>& b) {
  bool same = a.cells() == b.cells() && a.n_vars() == b.n_vars();
  if (same)
    solver::for_each_cell<D>(a.cells(), [&](const std::array<Index, D>& i) {
      same = same && std::memcmp(a.cell(i), b.cell(i), std::size_t(a.n_vars()) * sizeof(Real)) == 0;
    });
  return same;
}
}  // namespace

TEST_CASE("the blocks are spread over all ranks", "[mpi]") {
  Mpi comm;
  const auto s = distributed();
  CHECK(comm.allreduce_sum(Real(s.local_blocks())) == 8.0);
  CHECK(comm.allreduce_sum(Real(s.local_cells())) == Real(ni * nj));
  CHECK(s.local_blocks() == (comm.size() >= 8 ? (comm.rank() < 8 ? 1 : 0) : 8 / comm.size() + (comm.rank() < 8 % comm.size())));
}

TEST_CASE("distributed halo exchange fills the ghosts of the serial one bitwise", "[mpi][halo]") {
  Mpi comm;
  // 25 x 13 cells: blocks of 7 or 6 cells, so neighbours differ in size (and strides) along the interface
  const auto size = GENERATE(std::pair<Index, Index>{24, 12}, std::pair<Index, Index>{25, 13});
  // aligned, then every block re-indexed by another of the 8 orientations of two axes (the message
  // of a rotated or mirrored neighbour is packed in the receiver's order)
  const bool oriented = GENERATE(false, true);
  auto mb = testing::ellipse_blocks(size.first, size.second, {4, 2});
  if (oriented)
    for (int b = 0; b < mb.size(); ++b) mesh::reorient<2>(mb, b, testing::all_orientations<2>()[std::size_t(b)]);
  mb.validate();
  Fields global;
  for (int b = 0; b < mb.size(); ++b) {
    solver::BlockField<2> f(mb.blocks[std::size_t(b)].cells(), 3, 4);
    for (std::size_t m = 0; m < f.size(); ++m) f.raw()[m] = 1000.0 * b + 1e-3 * static_cast<Real>(m) + 1e-9;
    global.push_back(f);
  }
  std::vector<Index> cells;
  for (const auto& g : mb.blocks) cells.push_back(g.total_cells());
  const parallel::BlockPartition part(parallel::partition_blocks(cells, comm.size()), comm.rank(), comm.size());
  Fields local;
  for (int l = 0; l < part.local_blocks(); ++l) local.push_back(global[std::size_t(part.global_id(l))]);
  solver::HaloExchange<2, Mpi> halo(mb, part);

  solver::exchange_halos<2>(global, mb);
  halo(local, comm);
  for (int l = 0; l < part.local_blocks(); ++l)
    CHECK(same_bits(local[std::size_t(l)], global[std::size_t(part.global_id(l))]));

  // corners read the neighbours' transverse ghosts: equal once those are final (2 calls in 2D)
  for (int call = 0; call < 2; ++call) {
    solver::exchange_halos<2>(global, mb, true);
    halo(local, comm, true);
  }
  for (int l = 0; l < part.local_blocks(); ++l)
    CHECK(same_bits(local[std::size_t(l)], global[std::size_t(part.global_id(l))]));
}

TEST_CASE("3D: the distributed exchange of coordinates across a periodic span fills the serial one's ghosts",
          "[mpi][halo][3d]") {
  // the ellipse O-grid in 2 x 2 blocks extruded over 6 span cells in 2 blocks (periodic ends, offset
  // +-0.6 along z): 8 blocks; the fields hold each cell's centroid (coordinates, shifted across the
  // periodic ends) and, separately, arbitrary values (the state: not shifted)
  Mpi comm;
  mesh::Extrusion e;
  e.span = 0.6;
  e.nodes = 7;
  e.blocks = 2;
  const auto mb = mesh::extrude(testing::ellipse_blocks(24, 12, {2, 2}), e);
  std::vector<solver::BlockField<3>> coords, values;
  for (int b = 0; b < mb.size(); ++b) {
    const mesh::CurvilinearGeometry<3> geo(mb.blocks[std::size_t(b)]);
    solver::BlockField<3> c(geo.cells(), 3, 3), v(geo.cells(), 3, 3);
    solver::for_each_cell<3>(geo.cells(), [&](const std::array<Index, 3>& i) {
      for (int d = 0; d < 3; ++d) c.cell(i)[d] = geo.centroid(i)[d];
    });
    for (std::size_t m = 0; m < v.size(); ++m) v.raw()[m] = 1000.0 * b + 1e-3 * static_cast<Real>(m) + 1e-9;
    coords.push_back(c);
    values.push_back(v);
  }
  std::vector<Index> cells;
  for (const auto& g : mb.blocks) cells.push_back(g.total_cells());
  const parallel::BlockPartition part(parallel::partition_blocks(cells, comm.size()), comm.rank(), comm.size()),
      whole(parallel::partition_blocks(cells, 1), 0, 1);
  solver::HaloExchange<3, Mpi> halo(mb, part);
  solver::HaloExchange<3, Serial> serial(mb, whole);
  Serial one;
  for (const bool translate : {true, false}) {
    auto global = translate ? coords : values;
    std::vector<solver::BlockField<3>> local;
    for (int l = 0; l < part.local_blocks(); ++l) local.push_back(global[std::size_t(part.global_id(l))]);
    serial(global, one, false, translate);
    halo(local, comm, false, translate);
    for (int l = 0; l < part.local_blocks(); ++l)
      CHECK(same_bits(local[std::size_t(l)], global[std::size_t(part.global_id(l))]));
    // corners read the neighbours' transverse ghosts: equal once those are final (3 calls in 3D)
    for (int call = 0; call < 3; ++call) {
      serial(global, one, true, translate);
      halo(local, comm, true, translate);
    }
    for (int l = 0; l < part.local_blocks(); ++l)
      CHECK(same_bits(local[std::size_t(l)], global[std::size_t(part.global_id(l))]));
  }
  // the low span ghosts of a first span block are the periodic images: z below 0
  if (part.owns(0)) {
    auto global = coords;
    serial(global, one, false, true);
    CHECK(global[0].cell({0, 0, -1})[2] < 0);
  }
}

TEST_CASE("4 x 2 blocks on any number of ranks reproduce the single-block run", "[mpi][multiblock]") {
  Mpi comm;
  Solver<Serial> one(testing::ellipse_blocks(ni, nj, {1, 1}), testing::ellipse_free_stream(0.02));
  Solver<Serial> eight(testing::ellipse_blocks(ni, nj, {4, 2}), testing::ellipse_free_stream(0.02));
  auto dist = distributed();
  Real worst_rel = 0;
  int history_bitwise = 0;
  for (int it = 0; it < steps; ++it) {
    const Real r1 = one.pseudo_step(), r8 = eight.pseudo_step(), rd = dist.pseudo_step();
    worst_rel = std::max(worst_rel, std::abs(rd - r1) / std::abs(r1));
    history_bitwise += rd == r8;
    CHECK(rd == Approx(r1).epsilon(1e-13));
  }
  INFO("rank " << comm.rank() << " of " << comm.size() << ": largest relative residual difference " << worst_rel);
  CHECK(history_bitwise == steps);  // the same sums in the same order as the 4 x 2 split in one process
  CHECK(max_state_difference(dist, one) == 0.0);
  CHECK(dist.min_time_step() == one.min_time_step());

  // the blocks' force sums are added in global block order on every rank: the 4 x 2 split in one
  // process bit for bit, the single block to round-off (another grouping of the same face loads)
  const auto fd = dist.forces(), f8 = eight.forces(), f1 = one.forces();
  CHECK(fd.cl == f8.cl);
  CHECK(fd.cd == f8.cd);
  CHECK(fd.cm == f8.cm);
  CHECK(std::abs(fd.cl - f1.cl) < 1e-15);
  CHECK(std::abs(fd.cm - f1.cm) < 1e-15);
  const auto sd = dist.surface(), s8 = eight.surface();
  CHECK(sd.size() == std::size_t(ni));
  CHECK(sd.size() == s8.size());
  bool same_surface = sd.size() == s8.size();
  for (std::size_t m = 0; same_surface && m < sd.size(); ++m)
    same_surface = sd[m].x == s8[m].x && sd[m].y == s8[m].y && sd[m].nx == s8[m].nx && sd[m].ny == s8[m].ny &&
                   sd[m].area == s8[m].area && sd[m].p == s8[m].p && sd[m].cp == s8[m].cp &&
                   sd[m].block == s8[m].block && sd[m].index == s8[m].index;
  CHECK(same_surface);
}

TEST_CASE("implicit line Gauss-Seidel and dual time: any number of ranks gives the one-process history",
          "[mpi][implicit]") {
  // the sweeps relax each block with its neighbours' dQ from the halo of the previous half sweep
  // (Jacobi across blocks), so the 4 x 2 split differs from one block, but not from itself
  Mpi comm;
  Solver<Serial> eight(testing::ellipse_blocks(ni, nj, {4, 2}), testing::ellipse_free_stream(0.02));
  auto dist = distributed();
  time::ImplicitOptions io;
  io.cfl = 50;
  io.cfl_ramp = 5;
  time::DualTimeOptions dt;
  dt.dt = 0.5;
  dt.max_inner = 4;
  const auto [bitwise, total] = same_iterations(eight, dist, io, 8, dt, 3);
  CHECK(bitwise == total);
  bool same = true;
  for (int l = 0; l < dist.local_blocks(); ++l) {
    const int b = dist.partition().global_id(l);
    same = same && same_bits(dist.state()[std::size_t(l)], eight.state()[std::size_t(b)]);
  }
  CHECK(same);
}

TEST_CASE("1 and 2 OpenMP threads give the same history and states", "[mpi][openmp]") {
#if defined(HILDE_USE_OPENMP) && defined(_OPENMP)
  const int saved = omp_get_max_threads();
  auto run = [](int threads, std::vector<Real>& history) {
    omp_set_num_threads(threads);
    auto s = distributed();
    for (int it = 0; it < steps; ++it) history.push_back(s.pseudo_step());
    time::ImplicitOptions io;
    io.cfl = 20;
    for (int it = 0; it < 5; ++it) history.push_back(s.implicit_pseudo_step(io).l2);
    return s.state();
  };
  std::vector<Real> h1, h2;
  const Fields u1 = run(1, h1), u2 = run(2, h2);
  omp_set_num_threads(saved);
  CHECK(h1 == h2);
  CHECK(u1.size() == u2.size());
  for (std::size_t l = 0; l < std::min(u1.size(), u2.size()); ++l) CHECK(same_bits(u1[l], u2[l]));
#else
  WARN("built without OpenMP: nothing to compare");
#endif
}

TEST_CASE("a non-physical state fails on every rank as in one process", "[mpi][multiblock]") {
  Mpi comm;
  Solver<Serial> eight(testing::ellipse_blocks(ni, nj, {4, 2}), testing::ellipse_free_stream(0.02));
  auto dist = distributed();
  for (int it = 0; it < 3; ++it) {
    (void)eight.pseudo_step();
    (void)dist.pseudo_step();
  }
  // negative pressure in the middle of block 5
  auto spoil = [](auto& s) {
    if (!s.owns(5)) return;
    Real* q = s.state()[std::size_t(s.partition().local_index(5))].cell({6, 6});
    q[3] = 0.1 * (q[1] * q[1] + q[2] * q[2]) / q[0];
  };
  spoil(eight);
  spoil(dist);
  Fields before = dist.state();
  std::string serial_what, dist_what;
  try {
    (void)eight.pseudo_step();
  } catch (const solver::NonPhysicalState& e) {
    serial_what = e.what();
  }
  try {
    (void)dist.pseudo_step();
  } catch (const solver::NonPhysicalState& e) {
    dist_what = e.what();
  }
  INFO("rank " << comm.rank() << ": " << dist_what);
  CHECK_FALSE(serial_what.empty());
  CHECK(dist_what == serial_what);
  bool restored = before.size() == dist.state().size();
  for (std::size_t l = 0; restored && l < before.size(); ++l) restored = same_bits(before[l], dist.state()[l]);
  CHECK(restored);
}

namespace {
using Des3d = solver::Rans<viscous::Central4, turbulence::SpalartAllmarasHybrid>;
template <class C>
using DesSolver = solver::MultiBlockSolver<3, reconstruction::Weno5, flux::LowDiffusionECusp, time::SspRk3, 1, C, Des3d>;

/// The NLR 7301 O-grid at 65 x 33 nodes (y+ 1 at Re 1.727e6), 4 x 2 blocks, extruded over 0.3 c in
/// 9 cells and 3 span blocks with periodic ends: 24 blocks of 16 x 16 x 3 cells, as lco3d builds them.
const mesh::MultiBlockGrid<3>& des_grid() {
  static const mesh::MultiBlockGrid<3> g = [] {
    mesh::OGridOptions o;
    o.ni = 65;
    o.nj = 33;
    const auto og = mesh::generate_ogrid(mesh::read_airfoil(test_support::nlr7301_path()), o);
    mesh::Extrusion e;
    e.span = 0.3;
    e.nodes = 10;
    e.blocks = 3;
    return mesh::extrude(mesh::split_block<2>(og.grid, mesh::o_grid_sides(mesh::SideKind::no_slip_wall), {4, 2}), e);
  }();
  return g;
}

template <class C>
DesSolver<C> des_solver(C comm = C{}) {
  const Des3d physics{viscous::Transport<>(1.727e6, 0.5, 1.4, gas::Sutherland(273.0)),
                      turbulence::SpalartAllmarasHybrid(turbulence::HybridMode::ddes)};
  gas::IdealGas<3, 1>::Primitive w;
  const Real alpha = 2.0 * 3.14159265358979323846 / 180.0;
  w.rho = 1;
  w.u << std::cos(alpha), std::sin(alpha), 0;
  w.p = 1.0 / (1.4 * 0.25);
  w.phi = physics.model.far_field_values();
  return DesSolver<C>(des_grid(), w, {}, {}, {}, {}, {}, std::move(comm), physics);
}
}  // namespace

TEST_CASE("3D DDES (lco3d's composition): 24 blocks on any number of ranks give the one-process run bit for bit",
          "[mpi][3d][des]") {
  Mpi comm;
  auto one = des_solver<Serial>();
  auto dist = des_solver<Mpi>(Mpi{});
  CHECK(dist.blocks() == 24);
  time::ImplicitOptions io;
  io.cfl = 20;
  io.cfl_ramp = 4;
  time::DualTimeOptions dt;
  dt.dt = 0.05;
  dt.max_inner = 3;
  const auto [bitwise, total] = same_iterations(one, dist, io, 4, dt, 2);
  INFO("rank " << comm.rank() << " of " << comm.size());
  CHECK(bitwise == total);
  // the cells bit for bit; not the ghosts: in 3D the edge and corner ghosts that no stencil reads
  // are left from different exchange orders (measured: about 2 % of the ghost values differ)
  bool same = true;
  for (int l = 0; l < dist.local_blocks(); ++l)
    same = same && same_cells(dist.state()[std::size_t(l)], one.state()[std::size_t(dist.partition().global_id(l))]);
  CHECK(same);
  const auto fd = dist.forces(), f1 = one.forces();
  CHECK(fd.cl == f1.cl);
  CHECK(fd.cd == f1.cd);
  CHECK(fd.cm == f1.cm);
  CHECK(fd.cz == f1.cz);
  CHECK(std::isfinite(fd.cl));
  CHECK(fd.cl > 0);  // a cambered section at 2 deg lifts
  // the RANS/LES switch of DDES, per local block, is the one-process one
  bool same_switch = dist.des_switch().size() == std::size_t(dist.local_blocks());
  for (int l = 0; same_switch && l < dist.local_blocks(); ++l)
    same_switch = dist.des_switch()[std::size_t(l)] == one.des_switch()[std::size_t(dist.partition().global_id(l))];
  CHECK(same_switch);
}

TEST_CASE("3D DDES: 1 and 2 OpenMP threads give the same norms and cells", "[mpi][3d][des][openmp]") {
#if defined(HILDE_USE_OPENMP) && defined(_OPENMP)
  const int saved = omp_get_max_threads();
  auto run = [](int threads, std::vector<Real>& history) {
    omp_set_num_threads(threads);
    auto s = des_solver<Mpi>(Mpi{});
    time::ImplicitOptions io;
    io.cfl = 20;
    io.cfl_ramp = 4;
    for (int it = 0; it < 3; ++it) {
      const auto r = s.implicit_pseudo_step(io);
      history.push_back(r.l2);
      history.push_back(r.max);
    }
    return s;
  };
  std::vector<Real> h1, h2;
  const auto s1 = run(1, h1), s2 = run(2, h2);
  omp_set_num_threads(saved);
  CHECK(h1 == h2);
  bool same = s1.local_blocks() == s2.local_blocks();
  for (int l = 0; same && l < s1.local_blocks(); ++l)
    same = same_cells(s1.state()[std::size_t(l)], s2.state()[std::size_t(l)]);
  CHECK(same);
#else
  WARN("built without OpenMP: nothing to compare");
#endif
}

int main(int argc, char* argv[]) {
  const parallel::MpiSession session(argc, argv);
  const int failed = Catch::Session().run(argc, argv);
  // the program fails if any rank failed
  Mpi world;
  return world.allreduce_max(Real(failed)) > 0 ? 1 : 0;
}
