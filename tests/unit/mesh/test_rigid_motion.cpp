// Rigid grid motion (mesh/rigid_motion.hpp, CurvilinearGeometry::move, the solver's set_motion):
// positions and velocities of the pitch/plunge motion, the discrete geometric conservation law
// (face grid speeds of every cell sum to zero), and a uniform flow that stays uniform on a
// pitching and plunging O-grid through dual time stepping, inviscid and viscous.
#include <catch2/catch.hpp>

#include <cmath>

#include <Eigen/Geometry>

#include "hilde/coupling/concepts.hpp"
#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/mesh/metrics.hpp"
#include "hilde/mesh/rigid_motion.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/multiblock_solver.hpp"
#include "hilde/viscous/central4.hpp"
#include "support/ellipse_ogrid.hpp"
#include "support/uniform_flow_drift.hpp"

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
/// A randomly perturbed 3D block (non-planar, non-parallelogram faces everywhere).
mesh::StructuredGrid<3> twisted_grid(Index n, unsigned seed) {
  mesh::StructuredGrid<3> g({n, n + 1, n + 2});
  unsigned state = seed;
  auto noise = [&] {  // deterministic, in [-1, 1]
    state = state * 1664525u + 1013904223u;
    return Real(state >> 8) / Real(1u << 23) - 1.0;
  };
  for (Index i = 0; i <= n; ++i)
    for (Index j = 0; j <= n + 1; ++j)
      for (Index k = 0; k <= n + 2; ++k) {
        const Real a = Real(i) / n, b = Real(j) / n, c = Real(k) / n;
        Eigen::Vector3d x(a + 0.05 * std::sin(2 * pi * b) * std::sin(pi * c), b + 0.05 * std::sin(pi * a * c),
                          c + 0.04 * std::sin(2 * pi * a) * std::sin(pi * b));
        for (int d = 0; d < 3; ++d) x[d] += 0.15 * noise() / Real(n);
        g.set_node({i, j, k}, x);
      }
  return g;
}

/// A rigid motion of 3D space: rotation by `angle` about `axis` through `pivot`, translated by
/// `shift`, with angular velocity omega and pivot velocity v.
mesh::RigidMotion<3> motion_3d(const Eigen::Vector3d& axis, Real angle, const Eigen::Vector3d& omega,
                               const Eigen::Vector3d& v, const Eigen::Vector3d& pivot, const Eigen::Vector3d& shift) {
  mesh::RigidMotion<3> m;
  m.rotation = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  m.pivot = pivot;
  m.displacement = shift;
  m.velocity = v;
  m.spin << 0, -omega[2], omega[1], omega[2], 0, -omega[0], -omega[1], omega[0], 0;
  return m;
}

/// Largest |sum of the face speeds of a cell| over the largest |face speed| of the cell;
/// `centre_only`: the face speeds without the twist term (x_t at the face centre only).
Real gcl_defect_3d(const mesh::CurvilinearGeometry<3>& geo, const mesh::RigidMotion<3>& m, bool centre_only) {
  const Eigen::Vector3d omega(m.spin(2, 1), m.spin(0, 2), m.spin(1, 0));
  Real worst = 0;
  solver::for_each_cell<3>(geo.cells(), [&](const std::array<Index, 3>& c) {
    Real sum = 0, scale = 0;
    for (int d = 0; d < 3; ++d) {
      auto hi = c;
      hi[d] += 1;
      auto lt = [&](const std::array<Index, 3>& f) {
        const auto& face = geo.face(d, f);
        return centre_only ? -geo.face_velocity(d, f).dot(face.normal) : face.lt;
      };
      sum += lt(hi) - lt(c);
      scale = std::max({scale, std::abs(lt(hi)), std::abs(lt(c))});
    }
    worst = std::max(worst, std::abs(sum) / std::max(scale, 1e-300));
  });
  (void)omega;
  return worst;
}
}  // namespace

TEST_CASE("3D: face speeds of every cell of a twisted grid sum to zero for any rigid motion", "[mesh][moving][3d]") {
  const auto g = twisted_grid(6, 7);
  mesh::CurvilinearGeometry<3> ref(g), geo(g);
  Real worst = 0, worst_centre = 0;
  for (int k = 0; k < 4; ++k) {
    const auto m = motion_3d(Eigen::Vector3d(1, 2 - k, 3), 0.3 * (k + 1), Eigen::Vector3d(0.7, -0.4 + 0.3 * k, 1.1),
                             Eigen::Vector3d(0.2, -0.1, 0.3 * k), Eigen::Vector3d(0.5, 0.4, 0.3),
                             Eigen::Vector3d(0.01 * k, 0.2, -0.1));
    geo.move(m);
    worst = std::max(worst, gcl_defect_3d(geo, m, false));
    worst_centre = std::max(worst_centre, gcl_defect_3d(geo, m, true));
    solver::for_each_cell<3>(geo.cells(), [&](const std::array<Index, 3>& c) { CHECK(geo.volume(c) == ref.volume(c)); });
  }
  INFO("largest |sum of face speeds| / largest face speed of a cell: " << worst << " (centre formula alone: "
                                                                        << worst_centre << ")");
  CHECK(worst < 1e-13);
  // the test can fail: the face-centre formula alone, exact on planar parallelograms, is not on
  // these faces
  CHECK(worst_centre > 1e-5);
}

TEST_CASE("3D: an extruded grid in in-plane pitch and plunge has the centre formula's face speeds bit for bit",
          "[mesh][moving][3d]") {
  mesh::StructuredGrid<2> g2({12, 5});
  for (Index i = 0; i <= 12; ++i)
    for (Index j = 0; j <= 5; ++j) {
      const Real th = -2 * pi * Real(i % 12) / 12, r = 0.5 + 0.3 * j + 0.02 * std::sin(3.0 * i);
      g2.set_node({i, j}, Eigen::Vector2d(r * std::cos(th), 0.8 * r * std::sin(th)));
    }
  mesh::StructuredGrid<3> g({12, 5, 3});
  for (Index i = 0; i <= 12; ++i)
    for (Index j = 0; j <= 5; ++j)
      for (Index k = 0; k <= 3; ++k) {
        const auto x = g2.node({i, j});
        g.set_node({i, j, k}, Eigen::Vector3d(x[0], x[1], 0.1 * k));
      }
  mesh::CurvilinearGeometry<3> geo(g);
  const auto m = mesh::pitch_plunge(3 * deg, 0.02, 0.4, -0.3, Eigen::Vector3d(0.25, 0, 0));
  geo.move(m);
  int differ = 0;
  for (int d = 0; d < 3; ++d) {
    std::array<Index, 3> shape = geo.cells();
    shape[d] += 1;
    solver::for_each_cell<3>(shape, [&](const std::array<Index, 3>& f) {
      if (geo.face(d, f).lt != -geo.face_velocity(d, f).dot(geo.face(d, f).normal)) ++differ;
    });
  }
  CHECK(differ == 0);
  CHECK(gcl_defect_3d(geo, m, false) < 1e-13);
  // the 3D motion is the 2D one in every plane
  const auto m2 = mesh::pitch_plunge(3 * deg, 0.02, 0.4, -0.3, Eigen::Vector2d(0.25, 0));
  const Eigen::Vector3d x(0.7, -0.2, 0.35);
  const Eigen::Vector2d x2 = m2.position(Eigen::Vector2d(0.7, -0.2));
  CHECK((m.position(x) - Eigen::Vector3d(x2[0], x2[1], 0.35)).norm() == 0);
  const Eigen::Vector2d v2 = m2.velocity_at(x2);
  CHECK((m.velocity_at(m.position(x)) - Eigen::Vector3d(v2[0], v2[1], 0)).norm() < 1e-15);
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
  const mesh::BlockSides<2> sides = mesh::o_grid_sides(mesh::SideKind::far_field);
  const Real k = 0.5;
  auto motion = [&](Real t) {
    return mesh::pitch_plunge(2 * deg * std::sin(k * t), 0.05 * std::sin(k * t + 1), 2 * deg * k * std::cos(k * t),
                              0.05 * k * std::cos(k * t + 1), Eigen::Vector2d(0.25, 0));
  };
  return testing::uniform_flow_drift<Solver>(mesh::split_block<2>(ring_grid(), sides, {2, 1}),
                                             testing::ellipse_free_stream(0.0), motion, steps, phys...);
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
