// The implicit pieces against independent references: the flux Jacobian against finite
// differences of the exact flux, the block Thomas solve against a dense LU, and the line
// Gauss–Seidel sweeps against the dense solve of the very system they relax (assembled from the
// same blocks, boundary folding included).
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "hilde/flux/flux_jacobian.hpp"
#include "hilde/flux/physical_flux.hpp"
#include "hilde/core/index_loops.hpp"
#include "hilde/mesh/metrics.hpp"
#include "hilde/mesh/structured_grid.hpp"
#include "hilde/solver/block_tridiagonal.hpp"
#include "hilde/time/implicit_options.hpp"
#include "hilde/solver/line_gauss_seidel.hpp"
#include "support/random_states.hpp"

using namespace hilde;

namespace {
/// A smoothly curved ni x nj block: x + ax sin(kx y), y + ay x^2 on the unit square.
mesh::StructuredGrid<2> curved_block(Index ni, Index nj, Real ax, Real kx, Real ay) {
  mesh::StructuredGrid<2> g({ni, nj});
  for (Index i = 0; i <= ni; ++i)
    for (Index j = 0; j <= nj; ++j) {
      const Real x = Real(i) / Real(ni), y = Real(j) / Real(nj);
      g.set_node({i, j}, Eigen::Vector2d(x + ax * std::sin(kx * y), y + ay * x * x));
    }
  return g;
}

/// Random conserved states in every cell of u, ghosts included.
template <class G, class RS>
void fill_random_states(solver::BlockField<2>& u, const G& gas, RS& rs) {
  using Vec = Eigen::Matrix<Real, G::n_vars, 1>;
  const auto n = u.cells();
  const Index gh = u.ghosts();
  for (Index i = -gh; i < n[0] + gh; ++i)
    for (Index j = -gh; j < n[1] + gh; ++j) Eigen::Map<Vec>(u.cell({i, j})) = gas.to_conserved(rs.primitive());
}

template <int D, int S>
void check_jacobian(unsigned seed) {
  using G = gas::IdealGas<D, S>;
  constexpr int N = G::n_vars;
  const G gas;
  testing::RandomStates<D, S> rs(seed);
  Real worst = 0;
  for (int k = 0; k < 50; ++k) {
    const auto q = gas.to_conserved(rs.primitive());
    const auto face = rs.face(k % 2 == 1);
    const auto a = flux::inviscid_jacobian<G>(q, face, gas);
    for (int v = 0; v < N; ++v) {
      const Real h = 1e-6 * std::max(1.0, std::abs(q[v]));
      typename G::Conserved qp = q, qm = q;
      qp[v] += h;
      qm[v] -= h;
      const typename G::Conserved col =
          (flux::physical_flux<G>(qp, face, gas) - flux::physical_flux<G>(qm, face, gas)) / (2 * h);
      worst = std::max(worst, (col - a.col(v)).cwiseAbs().maxCoeff() / std::max(1.0, col.cwiseAbs().maxCoeff()));
    }
    // the split parts add up to A and their eigenvalues have the stated signs
    const auto ap = flux::split_jacobian<G>(q, face, gas, +1), am = flux::split_jacobian<G>(q, face, gas, -1);
    CHECK((ap + am - a).cwiseAbs().maxCoeff() < 1e-12 * (1 + a.cwiseAbs().maxCoeff()));
    const Eigen::EigenSolver<Eigen::Matrix<Real, N, N>> ep(ap), em(am);
    const Real r = flux::inviscid_spectral_radius<G>(q, face, gas);
    CHECK(ep.eigenvalues().real().minCoeff() >= -1e-9 * r);
    CHECK(em.eigenvalues().real().maxCoeff() <= 1e-9 * r);
  }
  INFO("largest relative difference to central differences: " << worst);
  CHECK(worst < 1e-7);
}
/// A 6 x 5 curved block with random states, the caller's diagonals d (V 20) and d2 (V (2 + 0.1 v),
/// another pseudo CFL), a random right-hand side b, the inviscid face radii, and boundary Jacobians:
/// physical sides (folded, a reflection) on the i sides, halo sides (dq read from the ghosts) on the j
/// sides. The kept-line-system tests sweep it.
struct LineSystemCase {
  using G = gas::IdealGas<2, 1>;
  static constexpr int N = G::n_vars;
  using Block = Eigen::Matrix<Real, N, N>;
  static constexpr Index ni = 6, nj = 5;
  G gas;
  mesh::CurvilinearGeometry<2> geo{curved_block(ni, nj, 0.04, 2, 0.06)};
  testing::RandomStates<2, 1> rs;
  solver::BlockField<2> u{{ni, nj}, 3, N}, d{{ni, nj}, 0, N}, d2{{ni, nj}, 0, N}, b{{ni, nj}, 0, N};
  solver::FaceScalars<2> r{{ni, nj}};
  Block refl = Block::Identity();
  explicit LineSystemCase(unsigned seed) : rs(seed, 0.7) {
    fill_random_states(u, gas, rs);
    solver::for_each_cell<2>({ni, nj}, [&](const std::array<Index, 2>& c) {
      for (int v = 0; v < N; ++v) {
        d.cell(c)[v] = geo.volume(c) * 20.0;
        d2.cell(c)[v] = geo.volume(c) * (2.0 + 0.1 * v);
        b.cell(c)[v] = rs.uniform(-1, 1);
      }
    });
    solver::add_inviscid_face_radii<2>(u, geo, gas, 1.0, r);
    refl(2, 2) = -1;
  }
  [[nodiscard]] auto ghost_jacobian() const {
    return [this](const std::array<Index, 2>&, int a, bool) -> const Block* { return a == 0 ? &refl : nullptr; };
  }
  /// New random halo values of dq1 on the j sides, copied with the rest of dq1 into dq2.
  void new_halo(solver::BlockField<2>& dq1, solver::BlockField<2>& dq2) {
    for (Index i = 0; i < ni; ++i)
      for (Index j : {Index(-1), nj})
        for (int v = 0; v < N; ++v) dq1.cell({i, j})[v] = rs.uniform(-0.1, 0.1);
    std::copy(dq1.raw(), dq1.raw() + dq1.size(), dq2.raw());
  }
};

}  // namespace

TEST_CASE("inviscid flux Jacobian equals the derivative of the exact flux", "[implicit][flux]") {
  check_jacobian<1, 0>(11);
  check_jacobian<2, 0>(12);
  check_jacobian<2, 1>(13);
  check_jacobian<3, 1>(14);
}

TEST_CASE("block Thomas solve equals a dense LU solve", "[implicit]") {
  constexpr int N = 5;
  using Block = Eigen::Matrix<Real, N, N>;
  using Vec = Eigen::Matrix<Real, N, 1>;
  std::mt19937 rng(3);
  std::uniform_real_distribution<Real> u(-1, 1);
  auto rnd = [&] {
    Block m;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) m(i, j) = u(rng);
    return m;
  };
  for (int n : {1, 2, 7, 40}) {
    const auto ns = static_cast<std::size_t>(n);
    std::vector<Block> lo(ns), di(ns), up(ns);
    std::vector<Vec> b(ns);
    Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(N * n, N * n);
    Eigen::VectorXd rhs(N * n);
    for (int j = 0; j < n; ++j) {
      const auto js = std::size_t(j);
      lo[js] = rnd();
      up[js] = rnd();
      di[js] = rnd() + 6.0 * Block::Identity();  // block diagonally dominant
      for (int i = 0; i < N; ++i) b[js][i] = u(rng);
      dense.block(N * j, N * j, N, N) = di[js];
      if (j > 0) dense.block(N * j, N * (j - 1), N, N) = lo[js];
      if (j + 1 < n) dense.block(N * j, N * (j + 1), N, N) = up[js];
      rhs.segment(N * j, N) = b[js];
    }
    const Eigen::VectorXd x = dense.partialPivLu().solve(rhs);
    solver::BlockTridiagonal<N> t;
    t.solve(lo, di, up, b);
    Real err = 0;
    for (int j = 0; j < n; ++j) err = std::max(err, (b[std::size_t(j)] - x.segment(N * j, N)).cwiseAbs().maxCoeff());
    INFO("n = " << n);
    CHECK(err < 1e-12 * (1 + x.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("a singular block is reported with its row", "[implicit]") {
  using Block = Eigen::Matrix<Real, 2, 2>;
  using Vec = Eigen::Matrix<Real, 2, 1>;
  std::vector<Block> lo(3, Block::Zero()), di(3, Block::Identity()), up(3, Block::Zero());
  std::vector<Vec> b(3, Vec::Ones());
  di[1] = Block::Zero();
  solver::BlockTridiagonal<2> t;
  CHECK_THROWS_WITH(t.solve(lo, di, up, b), Catch::Contains("row 1"));
}

TEST_CASE("line Gauss-Seidel sweeps converge to the dense solve of their system", "[implicit]") {
  using G = gas::IdealGas<2, 1>;
  constexpr int N = G::n_vars;
  using Block = Eigen::Matrix<Real, N, N>;
  using Vec = Eigen::Matrix<Real, N, 1>;
  const G gas;
  // a smoothly curved 7 x 5 block
  const Index ni = 7, nj = 5;
  const mesh::CurvilinearGeometry<2> geo(curved_block(ni, nj, 0.05, 3, 0.08));
  testing::RandomStates<2, 1> rs(5, 0.8);
  solver::BlockField<2> u({ni, nj}, 3, N), d({ni, nj}, 0, N), b({ni, nj}, 0, N), dq({ni, nj}, 3, N);
  fill_random_states(u, gas, rs);
  solver::for_each_cell<2>({ni, nj}, [&](const std::array<Index, 2>& c) {
    for (int v = 0; v < N; ++v) {
      d.cell(c)[v] = geo.volume(c) * (1.0 / 0.05) + (v == N - 1 ? 0.3 : 0.0);  // V/dtau, a source term
      b.cell(c)[v] = rs.uniform(-1, 1);
    }
  });
  solver::FaceScalars<2> r({ni, nj});
  solver::add_inviscid_face_radii<2>(u, geo, gas, 1.0, r);
  // boundary folding: a fixed, state-independent "reflection" on every side
  Block refl = Block::Identity();
  refl(1, 1) = -1;
  auto ghost_jacobian = [&](const std::array<Index, 2>&, int, bool) -> const Block* { return &refl; };

  using LGS = solver::LineGaussSeidel<2, G>;
  for (bool roe : {false, true}) {
    LGS proto;
    proto.roe = roe;
    solver::FaceScalars<2> rr({ni, nj});  // Roe-type: r holds only a (here: made-up viscous) extra part
    if (roe)
      for (int a = 0; a < 2; ++a)
        for_each_index_in_box<2>(rr.shape(a), [&](const std::array<Index, 2>& f) { rr(a, f) = 0.1 * r(a, f); });
    const solver::FaceScalars<2>& rf = roe ? rr : r;
    proto.prepare(u, geo, rf, gas);
    // the dense system, from the same blocks
    const int cells = int(ni * nj);
    auto id = [&](Index i, Index j) { return int(i * nj + j); };
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(N * cells, N * cells);
    Eigen::VectorXd rhs(N * cells);
    solver::for_each_cell<2>({ni, nj}, [&](const std::array<Index, 2>& c) {
      const int row = id(c[0], c[1]);
      Block diag = proto.diagonal(geo, d.cell(c), c);
      for (int a = 0; a < 2; ++a)
        for (bool high : {false, true}) {
          const Block o = proto.off_diagonal(u, geo, gas, c, a, high);
          std::array<Index, 2> nb = c;
          nb[a] += high ? 1 : -1;
          if (nb[a] < 0 || nb[a] >= (a == 0 ? ni : nj))
            diag += o * refl;
          else
            m.block(N * row, N * id(nb[0], nb[1]), N, N) += o;
        }
      m.block(N * row, N * row, N, N) += diag;
      rhs.segment(N * row, N) = Eigen::Map<const Vec>(b.cell(c));
    });
    const Eigen::VectorXd x = m.partialPivLu().solve(rhs);
    {  // the sweep needs the face blocks of prepare() for the LHS type it runs
      LGS unprepared;
      unprepared.roe = roe;
      CHECK_THROWS_AS(unprepared.sweep(u, geo, gas, d, b, dq, 1, true, ghost_jacobian), std::logic_error);
      LGS switched = proto;
      switched.roe = !roe;
      CHECK_THROWS_AS(switched.sweep(u, geo, gas, d, b, dq, 1, true, ghost_jacobian), std::logic_error);
    }
    for (int line_axis : {0, 1}) {
      std::fill(dq.raw(), dq.raw() + dq.size(), 0.0);
      LGS lgs = proto;
      Real err = 0;
      for (int it = 0; it < 60; ++it)
        for (bool forward : {true, false}) lgs.sweep(u, geo, gas, d, b, dq, line_axis, forward, ghost_jacobian);
      solver::for_each_cell<2>({ni, nj}, [&](const std::array<Index, 2>& c) {
        err = std::max(err, (Eigen::Map<const Vec>(dq.cell(c)) - x.segment(N * id(c[0], c[1]), N)).cwiseAbs().maxCoeff());
      });
      INFO((roe ? "Roe-type" : "Rusanov-type") << " dissipation, line axis " << line_axis << ": max |dq - dense| = " << err);
      CHECK(err < 1e-10 * (1 + x.cwiseAbs().maxCoeff()));
    }
  }
}

TEST_CASE("Roe-type dissipation matrix is |A|", "[implicit][flux]") {
  // with a negligible entropy fix, |A| squared is A squared and |A| has the eigenvalues |lambda|
  using G = gas::IdealGas<2, 1>;
  constexpr int N = G::n_vars;
  const G gas;
  testing::RandomStates<2, 1> rs(21);
  for (int k = 0; k < 40; ++k) {
    const auto q = gas.to_conserved(rs.primitive());
    const auto face = rs.face(k % 2 == 1);
    const auto a = flux::inviscid_jacobian<G>(q, face, gas);
    const auto m = flux::roe_dissipation_matrix<G>(q, face, gas, 1e-12);
    const Real scale = (a * a).cwiseAbs().maxCoeff();
    CHECK((m * m - a * a).cwiseAbs().maxCoeff() < 1e-10 * scale);
    const Eigen::EigenSolver<Eigen::Matrix<Real, N, N>> es(m);
    CHECK(es.eigenvalues().real().minCoeff() >= -1e-9 * std::sqrt(scale));
    // the default fix keeps every eigenvalue >= 0.1 of the spectral radius
    const auto mf = flux::roe_dissipation_matrix<G>(q, face, gas);
    const Eigen::EigenSolver<Eigen::Matrix<Real, N, N>> ef(mf);
    CHECK(ef.eigenvalues().real().minCoeff() >= (0.1 - 1e-9) * flux::inviscid_spectral_radius<G>(q, face, gas));
  }
}

TEST_CASE("implicit and dual-time options are validated", "[implicit]") {
  time::ImplicitOptions io;
  io.cfl_start = 2 * io.cfl;
  CHECK_THROWS_WITH(io.validate(), Catch::Contains("cfl_start"));
  io = {};
  CHECK(io.cfl_at(0) == Approx(io.cfl_start));
  CHECK(io.cfl_at(io.cfl_ramp) == io.cfl);
  CHECK(io.cfl_at(io.cfl_ramp / 2) == Approx(std::sqrt(io.cfl_start * io.cfl)));
  time::DualTimeOptions dt;
  dt.dt = 0;
  CHECK_THROWS_WITH(dt.validate(), Catch::Contains("dt must be > 0"));
  dt = {};
  CHECK(dt.satisfied(1.0, {0.9e-4, 1.0}));
  CHECK_FALSE(dt.satisfied(1.0, {1.1e-4, 1e-9}));
  dt.criterion = time::InnerCriterion::max_norm;
  CHECK(dt.satisfied(1.0, {1.1e-4, 1e-9}));
  dt.criterion = time::InnerCriterion::either;
  CHECK(dt.satisfied(1.0, {1.0, 1e-9}));
  // a kept left-hand side needs the kept line systems
  io = {};
  io.lhs_every = 0;
  CHECK_THROWS_WITH(io.validate(), Catch::Contains("lhs_every must be >= 1"));
  io.lhs_every = 3;
  CHECK_THROWS_WITH(io.validate(), Catch::Contains("needs cache_lines"));
  io.cache_lines = true;
  CHECK_NOTHROW(io.validate());
  io.lhs_every = 1;
  io.lhs_refactor = true;
  CHECK_THROWS_WITH(io.validate(), Catch::Contains("lhs_refactor needs lhs_every > 1"));
  io = {};
  io.lhs_single = true;
  CHECK_THROWS_WITH(io.validate(), Catch::Contains("lhs_single keeps the line systems, which needs cache_lines"));
  io.cache_lines = true;
  CHECK_NOTHROW(io.validate());
}

TEST_CASE("kept line systems (cache) give the same sweeps bit for bit", "[implicit]") {
  using G = LineSystemCase::G;
  constexpr int N = LineSystemCase::N;
  LineSystemCase k(11);
  const auto ghost_jacobian = k.ghost_jacobian();
  for (bool roe : {false, true})
    for (int line_axis : {0, 1}) {
      solver::LineGaussSeidel<2, G> plain, kept;
      plain.roe = kept.roe = roe;
      kept.cache = true;
      plain.prepare(k.u, k.geo, k.r, k.gas);
      kept.prepare(k.u, k.geo, k.r, k.gas);
      solver::BlockField<2> dq1({k.ni, k.nj}, 3, N), dq2({k.ni, k.nj}, 3, N);
      std::fill(dq1.raw(), dq1.raw() + dq1.size(), 0.0);
      for (int sweep = 0; sweep < 4; ++sweep) {
        k.new_halo(dq1, dq2);  // a new halo before every half sweep, the same for both
        const bool forward = sweep % 2 == 0;
        plain.sweep(k.u, k.geo, k.gas, k.d, k.b, dq1, line_axis, forward, ghost_jacobian);
        kept.sweep(k.u, k.geo, k.gas, k.d, k.b, dq2, line_axis, forward, ghost_jacobian);
        INFO((roe ? "Roe-type" : "Rusanov-type") << ", line axis " << line_axis << ", half sweep " << sweep);
        REQUIRE(std::equal(dq1.raw(), dq1.raw() + dq1.size(), dq2.raw()));
      }
      // a different right-hand side in a later sweep is taken (only the matrix is kept)
      solver::BlockField<2> b2 = k.b;
      b2.cell({1, 1})[0] += 1;
      solver::BlockField<2> dq3 = dq2;
      plain.sweep(k.u, k.geo, k.gas, k.d, b2, dq1, line_axis, true, ghost_jacobian);
      kept.sweep(k.u, k.geo, k.gas, k.d, b2, dq3, line_axis, true, ghost_jacobian);
      CHECK(std::equal(dq1.raw(), dq1.raw() + dq1.size(), dq3.raw()));
      // the kept systems belong to one line axis
      CHECK_THROWS_AS(kept.sweep(k.u, k.geo, k.gas, k.d, k.b, dq3, 1 - line_axis, true, ghost_jacobian),
                      std::logic_error);
    }
}

TEST_CASE("kept line systems in single precision: the sweeps of the double ones to float round-off", "[implicit]") {
  // LineGaussSeidel::single keeps the systems as float and runs the later sweeps in float: their dQ
  // agree with the double sweeps to float round-off (not bit for bit), refactored ones too
  using G = LineSystemCase::G;
  constexpr int N = LineSystemCase::N;
  LineSystemCase k(13);
  const auto ghost_jacobian = k.ghost_jacobian();
  for (bool roe : {false, true})
    for (int line_axis : {0, 1})
      for (bool refactored : {false, true}) {
        solver::LineGaussSeidel<2, G> dbl, sgl;
        dbl.roe = sgl.roe = roe;
        dbl.cache = sgl.cache = true;
        dbl.keep_blocks = sgl.keep_blocks = refactored;
        sgl.single = true;
        dbl.prepare(k.u, k.geo, k.r, k.gas);
        sgl.prepare(k.u, k.geo, k.r, k.gas);
        solver::BlockField<2> dq1({k.ni, k.nj}, 3, N), dq2({k.ni, k.nj}, 3, N);
        std::fill(dq1.raw(), dq1.raw() + dq1.size(), 0.0);
        Real worst = 0, scale = 0;
        for (int sweep = 0; sweep < 4; ++sweep) {
          k.new_halo(dq1, dq2);
          const bool forward = sweep % 2 == 0;
          const auto& dd = refactored && sweep > 0 ? k.d2 : k.d;  // (the later sweeps substitute only)
          dbl.sweep(k.u, k.geo, k.gas, dd, k.b, dq1, line_axis, forward, ghost_jacobian);
          sgl.sweep(k.u, k.geo, k.gas, dd, k.b, dq2, line_axis, forward, ghost_jacobian);
          if (refactored && sweep == 0) {  // a new diagonal from the kept blocks
            dbl.refactor(k.d2, line_axis);
            sgl.refactor(k.d2, line_axis);
          }
          for (std::size_t c = 0; c < dq1.size(); ++c) {
            worst = std::max(worst, std::abs(dq1.raw()[c] - dq2.raw()[c]));
            scale = std::max(scale, std::abs(dq1.raw()[c]));
          }
        }
        INFO((roe ? "Roe-type" : "Rusanov-type") << ", line axis " << line_axis << (refactored ? ", refactored" : "")
                                                 << ": largest difference " << worst << " of " << scale);
        CHECK(scale > 1e-3);
        CHECK(worst > 0);             // float sweeps: not the double ones
        CHECK(worst < 1e-5 * scale);  // but within float round-off of them
      }
}

TEST_CASE("refactor() with kept blocks equals a new sweep for another diagonal", "[implicit]") {
  // a new pseudo CFL changes only the caller's diagonal d: the line systems formed again from the
  // kept blocks give the sweep of a fresh prepare() with that d, to round-off (the diagonal blocks
  // are stored less d and d added back)
  using G = LineSystemCase::G;
  constexpr int N = LineSystemCase::N;
  LineSystemCase k(12);
  const auto ghost_jacobian = k.ghost_jacobian();
  for (bool roe : {false, true})
    for (int line_axis : {0, 1}) {
      solver::LineGaussSeidel<2, G> fresh, kept;
      fresh.roe = kept.roe = roe;
      fresh.cache = kept.cache = true;
      kept.keep_blocks = true;
      solver::BlockField<2> dq1({k.ni, k.nj}, 3, N), dq2({k.ni, k.nj}, 3, N);
      std::fill(dq1.raw(), dq1.raw() + dq1.size(), 0.0);
      std::fill(dq2.raw(), dq2.raw() + dq2.size(), 0.0);
      kept.prepare(k.u, k.geo, k.r, k.gas);
      kept.sweep(k.u, k.geo, k.gas, k.d, k.b, dq2, line_axis, true, ghost_jacobian);  // keeps the blocks for d
      CHECK_THROWS_AS(kept.refactor(k.d2, 1 - line_axis), std::logic_error);
      kept.refactor(k.d2, line_axis);
      std::fill(dq2.raw(), dq2.raw() + dq2.size(), 0.0);
      fresh.prepare(k.u, k.geo, k.r, k.gas);
      Real worst = 0, scale = 0;
      for (int sweep = 0; sweep < 4; ++sweep) {
        k.new_halo(dq1, dq2);
        const bool forward = sweep % 2 == 0;
        fresh.sweep(k.u, k.geo, k.gas, k.d2, k.b, dq1, line_axis, forward, ghost_jacobian);
        kept.sweep(k.u, k.geo, k.gas, k.d2, k.b, dq2, line_axis, forward, ghost_jacobian);
        for (std::size_t c = 0; c < dq1.size(); ++c) {
          worst = std::max(worst, std::abs(dq1.raw()[c] - dq2.raw()[c]));
          scale = std::max(scale, std::abs(dq1.raw()[c]));
        }
      }
      INFO((roe ? "Roe-type" : "Rusanov-type") << ", line axis " << line_axis << ": largest difference " << worst
                                               << " of " << scale);
      CHECK(scale > 1e-3);
      CHECK(worst < 1e-12 * scale);
    }
  // without kept blocks there is nothing to refactor from
  solver::LineGaussSeidel<2, G> plain;
  plain.cache = true;
  plain.prepare(k.u, k.geo, k.r, k.gas);
  CHECK_THROWS_AS(plain.refactor(k.d2, 1), std::logic_error);
}

TEST_CASE("block Thomas: substitute() with the kept factors equals a new solve", "[implicit]") {
  constexpr int N = 3;
  using Block = Eigen::Matrix<Real, N, N>;
  using Vec = Eigen::Matrix<Real, N, 1>;
  std::mt19937 gen(7);
  std::uniform_real_distribution<Real> u(-1, 1);
  const int n = 6;
  std::vector<Block> lo(n), di(n), up(n);
  std::vector<Vec> b1(n), b2(n);
  for (int j = 0; j < n; ++j) {
    lo[j] = Block::NullaryExpr([&] { return u(gen); });
    up[j] = Block::NullaryExpr([&] { return u(gen); });
    di[j] = Block::NullaryExpr([&] { return u(gen); }) + 6 * Block::Identity();
    b1[j] = Vec::NullaryExpr([&] { return u(gen); });
    b2[j] = Vec::NullaryExpr([&] { return u(gen); });
  }
  solver::BlockTridiagonal<N> t;
  std::vector<Block> d1 = di, d2 = di;
  t.solve(lo, d1, up, b1);
  std::vector<Block> inv(n), lw(n);
  for (int j = 0; j < n; ++j) {
    inv[std::size_t(j)] = t.inverse_of_row(std::size_t(j));
    lw[std::size_t(j)] = t.multiplier_of_row(std::size_t(j));
  }
  CHECK(t.multiplier_of_row(0).isZero(0.0));  // row 0 has no lower neighbour
  std::vector<Vec> b3 = b2;
  t.solve(lo, d2, up, b2);
  solver::BlockTridiagonal<N>::substitute(inv, lw, up, b3);
  for (int j = 0; j < n; ++j) CHECK(b2[std::size_t(j)] == b3[std::size_t(j)]);
}
