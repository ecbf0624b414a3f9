// The geometric conservation law of the 3D solvers (issue 19): a uniform flow stays uniform to
// round-off through BDF2 dual-time steps on a randomly perturbed 3D O-grid (non-planar faces)
// that pitches and plunges in its plane and also rolls about a tilted axis, inviscid and viscous.
// Without the twist term of the face speeds (mesh/metrics.hpp) the centre formula would drift.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>

#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/mesh/extrude.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/multiblock_solver.hpp"
#include "hilde/viscous/central4.hpp"
#include "support/uniform_flow_drift.hpp"

using namespace hilde;

namespace {
constexpr Real pi = 3.14159265358979323846;

/// A ring O-grid (radii 0.5 to 10 about (0.5, 0), 24 x 8 cells) extruded over 6 cells of span
/// 0.6, every interior node moved randomly by up to 15 % of its cell size (the seam's nodes alike
/// on both sides), far field inside, outside and at both span ends; 2 x 1 x 2 blocks.
mesh::MultiBlockGrid<3> twisted_ring() {
  constexpr Index ni = 24, nj = 8, nk = 6;
  mesh::StructuredGrid<3> g({ni, nj, nk});
  auto noise = [](Index i, Index j, Index k, int c) {  // deterministic, in [-1, 1], periodic in i
    unsigned h = unsigned(i % ni) * 73856093u ^ unsigned(j) * 19349663u ^ unsigned(k) * 83492791u ^ unsigned(c) * 2654435761u;
    h = h * 1664525u + 1013904223u;
    h ^= h >> 13;
    h *= 1274126177u;
    return Real(h >> 8) / Real(1u << 23) - 1.0;
  };
  for (Index i = 0; i <= ni; ++i)
    for (Index j = 0; j <= nj; ++j)
      for (Index k = 0; k <= nk; ++k) {
        const Real th = -2 * pi * Real(i % ni) / Real(ni);
        const Real r = 0.5 * std::pow(20.0, Real(j) / Real(nj));
        Eigen::Vector3d x(0.5 + r * std::cos(th), r * std::sin(th), 0.1 * Real(k));
        if (j > 0 && j < nj && k > 0 && k < nk) {
          const Real h = std::min(r * 2 * pi / Real(ni), 0.1);
          for (int c = 0; c < 3; ++c) x[c] += 0.15 * h * noise(i, j, k, c);
        }
        g.set_node({i, j, k}, x);
      }
  mesh::BlockSides<3> sides;
  sides(0, mesh::Side::low) = {mesh::SideKind::interface, 0};
  sides(0, mesh::Side::high) = {mesh::SideKind::interface, 0};
  for (int a : {1, 2})
    for (auto s : {mesh::Side::low, mesh::Side::high}) sides(a, s) = {mesh::SideKind::far_field, -1};
  return mesh::split_block<3>(g, sides, {2, 1, 2});
}

gas::IdealGas<3>::Primitive free_stream() {
  gas::IdealGas<3>::Primitive w;
  w.rho = 1;
  w.u << 1, 0.1, -0.05;
  w.p = 1 / (1.4 * 0.5 * 0.5);
  return w;
}

/// Pitch (2 deg) and plunge (0.05) about x = 0.25 in the x-y plane, and a roll of 1 deg about a
/// tilted axis, harmonic with reduced frequency 0.5.
mesh::RigidMotion<3> motion(Real t) {
  const Real k = 0.5, deg = pi / 180;
  const auto pp = mesh::pitch_plunge(2 * deg * std::sin(k * t), 0.05 * std::sin(k * t + 1), 2 * deg * k * std::cos(k * t),
                                     0.05 * k * std::cos(k * t + 1), Eigen::Vector3d(0.25, 0, 0.3));
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 0.5, 0.2).normalized();
  const Real roll = deg * std::sin(k * t), roll_rate = deg * k * std::cos(k * t);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(roll, axis).toRotationMatrix();
  Eigen::Matrix3d w_roll;  // omega x
  w_roll << 0, -axis[2], axis[1], axis[2], 0, -axis[0], -axis[1], axis[0], 0;
  w_roll *= roll_rate;
  // the roll after the pitch about the same pivot: R = R_roll R_pp, W = W_roll + R_roll W_pp R_roll^T
  mesh::RigidMotion<3> m = pp;
  m.rotation = r * pp.rotation;
  m.spin = w_roll + r * pp.spin * r.transpose();
  return m;
}

/// Largest |Q - Q_inf| after `steps` BDF2 dual-time steps of the motion.
template <class Solver, class... Phys>
Real uniform_flow_drift(int steps, Phys... phys) {
  return testing::uniform_flow_drift<Solver>(twisted_ring(), free_stream(), motion, steps, phys...);
}
}  // namespace

TEST_CASE("3D GCL: uniform flow stays uniform on a pitching, plunging, rolling twisted grid", "[regression][3d][moving]") {
  SECTION("Euler, WENO5 + LDE") {
    using Solver = solver::MultiBlockSolver<3, reconstruction::Weno5, flux::LowDiffusionECusp>;
    const Real drift = uniform_flow_drift<Solver>(8);
    INFO("largest |Q - Q_inf| after 8 BDF2 steps: " << drift);
    CHECK(drift < 1e-11);
  }
  SECTION("Navier-Stokes, WENO5 + LDE + Central4") {
    using Phys = solver::NavierStokes<viscous::Central4>;
    using Solver = solver::MultiBlockSolver<3, reconstruction::Weno5, flux::LowDiffusionECusp, time::SspRk3, 0,
                                            parallel::SerialCommunicator, Phys>;
    const Real drift = uniform_flow_drift<Solver>(8, Phys{viscous::Transport<>(1e4, 0.5)});
    INFO("largest |Q - Q_inf| after 8 BDF2 steps: " << drift);
    CHECK(drift < 1e-11);
  }
}
