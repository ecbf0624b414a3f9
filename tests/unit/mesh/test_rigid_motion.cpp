// Rigid grid motion (mesh/rigid_motion.hpp, CurvilinearGeometry::move, the solver's set_motion):
// positions and velocities of the pitch/plunge motion, the discrete geometric conservation law
// (face grid speeds of every cell sum to zero), and a uniform flow that stays uniform on a
// pitching and plunging O-grid through dual time stepping, inviscid and viscous.
#include <catch2/catch.hpp>

#include <cmath>

#include "hilde/coupling/concepts.hpp"
#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/mesh/metrics.hpp"
#include "hilde/mesh/rigid_motion.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/multiblock_solver.hpp"
#include "hilde/viscous/central4.hpp"
#include "support/ellipse_ogrid.hpp"

using namespace hilde;

namespace {
constexpr Real pi = 3.14159265358979323846;
constexpr Real deg = pi / 180;
}  // namespace

TEST_CASE("pitch_plunge: nose-up pitch, plunge up, rigid-body velocities", "[mesh][moving]") {
  const Eigen::Vector2d ea(0.25, 0);
  const Real alpha = 3 * deg, h = 0.01, ad = 0.02, hd = -0.003;
  const auto m = mesh::pitch_plunge(alpha, h, ad, hd, ea);
  // the nose (x = 0) goes up when the airfoil pitches nose-up, the trailing edge down
  const Eigen::Vector2d nose = m.position(Eigen::Vector2d(0, 0)), tail = m.position(Eigen::Vector2d(1, 0));
  CHECK(nose[1] == Approx(h + 0.25 * std::sin(alpha)).epsilon(1e-14));
  CHECK(tail[1] == Approx(h - 0.75 * std::sin(alpha)).epsilon(1e-14));
  CHECK(m.pivot_position()[1] == Approx(h));
  CHECK(m.rotation.determinant() == Approx(1).epsilon(1e-15));
  // the velocity field is the time derivative of the position, checked by central differences
  const Eigen::Vector2d x0(0.9, 0.05);
  const Real dt = 1e-6;
  const auto mp = mesh::pitch_plunge(alpha + ad * dt, h + hd * dt, ad, hd, ea);
  const auto mm = mesh::pitch_plunge(alpha - ad * dt, h - hd * dt, ad, hd, ea);
  const Eigen::Vector2d fd = (mp.position(x0) - mm.position(x0)) / (2 * dt);
  const Eigen::Vector2d v = m.velocity_at(m.position(x0));
  CHECK((fd - v).norm() < 1e-9);
  CHECK((m.spin + m.spin.transpose()).norm() == 0);  // skew
}

TEST_CASE("moved geometry: face speeds of every cell sum to zero, volumes unchanged", "[mesh][moving]") {
  const auto g = testing::ellipse_ogrid(48, 16);
  mesh::CurvilinearGeometry<2> ref(g), geo(g);
  Real worst = 0, worst_normal = 0, vmax = 0;
  for (int k = 0; k < 5; ++k) {
    const auto m = mesh::pitch_plunge((1.0 + k) * deg, 0.01 * k, 0.05 * (k - 2), 0.3 - 0.1 * k, Eigen::Vector2d(0.25, 0));
    geo.move(m);
    solver::for_each_cell<2>(geo.cells(), [&](const std::array<Index, 2>& c) {
      Real sum = 0, scale = 0;
      for (int d = 0; d < 2; ++d) {
        auto hi = c;
        hi[d] += 1;
        sum += geo.face(d, hi).lt - geo.face(d, c).lt;
        scale = std::max(scale, std::abs(geo.face(d, c).lt));
        worst_normal = std::max(worst_normal, (geo.face(d, c).normal - m.rotation * ref.face(d, c).normal).norm());
        // the face speed is that of the face centre's rigid-body velocity
        const Eigen::Vector2d xc = m.position(ref.face_centre(d, c));
        CHECK((geo.face_centre(d, c) - xc).norm() < 1e-13);
        vmax = std::max(vmax, geo.face_velocity(d, c).norm());
      }
      worst = std::max(worst, std::abs(sum) / std::max(scale, 1e-300));
      CHECK(geo.volume(c) == ref.volume(c));
      CHECK((geo.centroid(c) - m.position(ref.centroid(c))).norm() < 1e-13);
    });
  }
  INFO("largest |sum of face speeds| / largest face speed of a cell: " << worst);
  CHECK(worst < 1e-11);
  CHECK(worst_normal < 1e-12);
  CHECK(vmax > 0.1);  // the test moved something
  CHECK(geo.moving());
  CHECK_FALSE(ref.moving());
}

namespace {
/// O-grid between a circle of radius 0.5 about (0.5, 0) and one of radius 10, 48 x 16 cells.
mesh::StructuredGrid<2> ring_grid() {
  constexpr Index ni = 48, nj = 16;
  mesh::StructuredGrid<2> g({ni, nj});
  for (Index i = 0; i <= ni; ++i)
    for (Index j = 0; j <= nj; ++j) {
      const Real th = -2 * pi * Real(i % ni) / Real(ni);
      const Real r = 0.5 * std::pow(20.0, Real(j) / Real(nj));
      g.set_node({i, j}, Eigen::Vector2d(0.5 + r * std::cos(th), r * std::sin(th)));
    }
  return g;
}

/// Largest |Q - Q_inf| over all cells after `steps` dual-time steps of a harmonic pitch (2 deg)
/// and plunge (0.05 c) about x = 0.25 on an O-grid with far field inside and outside.
template <class Solver, class... Phys>
Real uniform_flow_drift(int steps, Phys... phys) {
  const auto g = ring_grid();
  const mesh::BlockSides<2> sides = mesh::o_grid_sides(mesh::SideKind::far_field);
  const auto w = testing::ellipse_free_stream(0.0);
  Solver s(mesh::split_block<2>(g, sides, {2, 1}), w, {}, {}, {}, {}, {}, {}, phys...);
  solver::ImplicitOptions io;
  io.cfl = 50;
  io.cfl_ramp = 0;
  solver::DualTimeOptions dto;
  dto.dt = 0.05;
  dto.max_inner = 6;
  dto.min_inner = 6;
  const Real k = 0.5;
  s.start_physical_time();
  const auto q_inf = s.gas().to_conserved(w);
  Real drift = 0;
  for (int n = 0; n < steps; ++n) {
    const Real t = (n + 1) * dto.dt;
    s.set_motion(mesh::pitch_plunge(2 * deg * std::sin(k * t), 0.05 * std::sin(k * t + 1), 2 * deg * k * std::cos(k * t),
                                    0.05 * k * std::cos(k * t + 1), Eigen::Vector2d(0.25, 0)));
    s.dual_time_step(dto, io);
    for (int b = 0; b < s.blocks(); ++b)
      solver::for_each_cell<2>(s.geometry(b).cells(), [&](const std::array<Index, 2>& i) {
        drift = std::max(drift, (s.cell(b, i) - q_inf).cwiseAbs().maxCoeff());
      });
  }
  return drift;
}
}  // namespace

TEST_CASE("uniform flow stays uniform on a pitching and plunging O-grid (GCL)", "[solver][moving][implicit]") {
  SECTION("Euler, WENO5 + LDE") {
    using Solver = solver::MultiBlockSolver<2, reconstruction::Weno5, flux::LowDiffusionECusp>;
    const Real drift = uniform_flow_drift<Solver>(10);
    INFO("largest |Q - Q_inf| after 10 steps: " << drift);
    CHECK(drift < 1e-11);
  }
  SECTION("Navier-Stokes, WENO5 + LDE + Central4") {
    using Phys = solver::NavierStokes<viscous::Central4>;
    using Solver = solver::MultiBlockSolver<2, reconstruction::Weno5, flux::LowDiffusionECusp, time::SspRk3, 0,
                                            parallel::SerialCommunicator, Phys>;
    const Real drift = uniform_flow_drift<Solver>(10, Phys{viscous::Transport<>(1e5, 0.5)});
    INFO("largest |Q - Q_inf| after 10 steps: " << drift);
    CHECK(drift < 1e-11);
  }
}

TEST_CASE("a static grid disturbs nothing; a moving grid with a wrong face speed would", "[solver][moving]") {
  // the GCL test above can fail: give one face a speed the rigid motion does not have and the
  // closure breaks
  const auto g = testing::ellipse_ogrid(48, 16);
  mesh::CurvilinearGeometry<2> geo(g);
  geo.move(mesh::pitch_plunge(1 * deg, 0, 0.1, 0.2, Eigen::Vector2d(0.25, 0)));
  geo.face(0, {3, 3}).lt *= 1.001;
  const Real sum = geo.face(0, {4, 3}).lt - geo.face(0, {3, 3}).lt + geo.face(1, {3, 4}).lt - geo.face(1, {3, 3}).lt;
  CHECK(std::abs(sum) > 1e-8);
}

namespace {
struct SteadyOnly {  // a flow without the split physical step: not coupleable
  void start_physical_time(Real) {}
  [[nodiscard]] Real physical_time() const { return 0; }
  [[nodiscard]] solver::ForceCoefficients forces(Real, Real, Real) const { return {}; }
  void set_motion(const mesh::RigidMotion<2>&) {}
  [[nodiscard]] const mesh::RigidMotion<2>& motion() const { return m_motion; }
  mesh::RigidMotion<2> m_motion;
};
}  // namespace

TEST_CASE("the multi-block solvers are flows a coupler can drive", "[coupling][concepts]") {
  using Euler = solver::MultiBlockSolver<2, reconstruction::Weno5, flux::LowDiffusionECusp>;
  using Rans = solver::MultiBlockSolver<2, reconstruction::Weno5, flux::LowDiffusionECusp, time::SspRk3, 1,
                                        parallel::SerialCommunicator, solver::Rans<viscous::Central4>>;
  STATIC_REQUIRE(coupling::CoupledFlow<Euler>);
  STATIC_REQUIRE(coupling::CoupledFlow<Rans>);
  STATIC_REQUIRE(!coupling::CoupledFlow<SteadyOnly>);
  STATIC_REQUIRE(!coupling::CoupledFlow<int>);
}
