// Finite-volume metrics of a structured block: face area vectors (the paper's l, m, n of eq. 10,
// |vector| = face area, pointing towards increasing index) and cell volumes, computed so that the
// face vectors of every cell close exactly (up to round-off): a uniform flow has zero residual.
// 2D: the face vector is the edge rotated by -90 deg; 3D: half the cross product of the diagonals
// of the (bilinear) face; volumes by the shoelace formula (2D) or the divergence theorem (3D).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "hilde/core/index_loops.hpp"
#include "hilde/core/types.hpp"
#include "hilde/flux/face_geometry.hpp"
#include "hilde/mesh/rigid_motion.hpp"
#include "hilde/mesh/structured_grid.hpp"

namespace hilde::mesh {

/// Thrown when a grid has a cell of non-positive volume (folded or left-handed).
class FoldedGrid : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Face vectors and volumes of one structured block, in the geometry interface the residual loop
/// uses (face(d, i): face at the low side of interior cell i along d, faces 0..n_d; volume(i)).
/// move() places the block rigidly (mesh/rigid_motion.hpp) relative to the grid it was built
/// from: face vectors and centroids follow, the faces get their grid speed l_t and velocity,
/// volumes stay.
template <int D>
class CurvilinearGeometry {
 public:
  using Vector = Eigen::Matrix<Real, D, 1>;
  using CellIndex = std::array<Index, D>;
  static constexpr bool uniform = false;

  explicit CurvilinearGeometry(const StructuredGrid<D>& g) : m_n(g.cells()) {
    for (int d = 0; d < D; ++d) {
      std::array<Index, D> fn = m_n;
      fn[d] += 1;
      m_face_shape[d] = fn;
      Index count = 1;
      for (int a = 0; a < D; ++a) count *= fn[a];
      m_faces[d].resize(static_cast<std::size_t>(count));
      m_face_centre[d].resize(m_faces[d].size());
      if constexpr (D == 3) m_face_twist[d].resize(m_faces[d].size());
      for_each(fn, [&](const CellIndex& f) {
        m_faces[d][flat(fn, f)].normal = face_vector(g, d, f);
        m_face_centre[d][flat(fn, f)] = face_centre(g, d, f);
        if constexpr (D == 3) m_face_twist[d][flat(fn, f)] = face_twist(g, d, f);
      });
    }
    m_volume.resize(static_cast<std::size_t>(g.total_cells()));
    m_centroid.resize(m_volume.size());
    for_each(m_n, [&](const CellIndex& c) {
      const std::size_t k = flat(m_n, c);
      m_volume[k] = cell_volume(g, c);
      m_centroid[k] = cell_centroid(g, c);
      if (!(m_volume[k] > 0)) {
        std::ostringstream os;
        os << "grid cell (";
        for (int d = 0; d < D; ++d) os << (d ? ", " : "") << c[d];
        os << ") has non-positive volume " << m_volume[k] << ": the grid is folded or left-handed";
        throw FoldedGrid(os.str());
      }
    });
  }

  [[nodiscard]] const flux::FaceGeometry<D>& face(int d, const CellIndex& f) const {
    return m_faces[d][flat(m_face_shape[d], f)];
  }
  [[nodiscard]] flux::FaceGeometry<D>& face(int d, const CellIndex& f) { return m_faces[d][flat(m_face_shape[d], f)]; }
  [[nodiscard]] Real volume(const CellIndex& c) const { return m_volume[flat(m_n, c)]; }
  /// Centre of face f along d (the mean of its nodes) in the current position.
  [[nodiscard]] const Vector& face_centre(int d, const CellIndex& f) const {
    return m_face_centre[d][flat(m_face_shape[d], f)];
  }
  /// Grid velocity at the centre of face f along d (zero for a block never moved).
  [[nodiscard]] Vector face_velocity(int d, const CellIndex& f) const {
    return m_face_velocity[d].empty() ? Vector::Zero() : m_face_velocity[d][flat(m_face_shape[d], f)];
  }
  /// True once move() was called.
  [[nodiscard]] bool moving() const { return !m_reference.normal[0].empty(); }

  /// Places the block by the rigid motion m of the grid it was built from (not relative to the
  /// last position, so repeated moves do not accumulate round-off): face vectors R l_ref, face
  /// centres and centroids moved, face velocity x_t = m.velocity_at(face centre) and grid speed
  /// l_t = -x_t . l. Volumes do not change.
  /// 3D: l_t is minus the exact integral of the rigid velocity over the bilinear face,
  /// -(x_t(centre) . l + omega . mu) with omega the angular velocity and mu the face's twist
  /// (face_twist), so the face speeds of every cell sum to zero to round-off on any hexahedral
  /// grid (the geometric conservation law of rigid motion); mu = 0 on parallelogram faces, and
  /// omega . mu = 0 exactly for an in-plane motion of an extruded grid (its faces are planar
  /// parallelograms or lie in z = const), so there l_t is the centre formula bit for bit.
  void move(const RigidMotion<D>& m) {
    if (!moving()) {
      for (int d = 0; d < D; ++d) {
        m_reference.normal[d].resize(m_faces[d].size());
        for (std::size_t k = 0; k < m_faces[d].size(); ++k) m_reference.normal[d][k] = m_faces[d][k].normal;
        m_reference.face_centre[d] = m_face_centre[d];
        m_face_velocity[d].resize(m_faces[d].size());
      }
      m_reference.centroid = m_centroid;
    }
    for (int d = 0; d < D; ++d)
      for (std::size_t k = 0; k < m_faces[d].size(); ++k) {
        const Vector x = m.position(m_reference.face_centre[d][k]);
        const Vector n = m.direction(m_reference.normal[d][k]);
        const Vector v = m.velocity_at(x);
        m_face_centre[d][k] = x;
        m_face_velocity[d][k] = v;
        m_faces[d][k] = flux::FaceGeometry<D>::moving(n, v);
        if constexpr (D == 3) {
          const Vector omega(m.spin(2, 1), m.spin(0, 2), m.spin(1, 0));  // spin x = omega x x
          m_faces[d][k].lt -= omega.dot(m.direction(m_face_twist[d][k]));
        }
      }
    for (std::size_t k = 0; k < m_centroid.size(); ++k) m_centroid[k] = m.position(m_reference.centroid[k]);
  }
  [[nodiscard]] const Vector& centroid(const CellIndex& c) const { return m_centroid[flat(m_n, c)]; }
  [[nodiscard]] const std::array<Index, D>& cells() const { return m_n; }

  /// Largest |sum of outward face vectors| of a cell relative to its largest face area.
  [[nodiscard]] Real max_closure_defect() const {
    Real worst = 0;
    for_each(m_n, [&](const CellIndex& c) {
      Vector s = Vector::Zero();
      Real amax = 0;
      for (int d = 0; d < D; ++d) {
        CellIndex hi = c;
        hi[d] += 1;
        s += face(d, hi).normal - face(d, c).normal;
        amax = std::max({amax, face(d, hi).area(), face(d, c).area()});
      }
      worst = std::max(worst, s.norm() / amax);
    });
    return worst;
  }

 private:
  template <class F>
  static void for_each(const std::array<Index, D>& n, F&& f) {
    for_each_index_in_box<D>(n, std::forward<F>(f));
  }
  static std::size_t flat(const std::array<Index, D>& n, const CellIndex& i) {
    Index o = 0;
    for (int d = 0; d < D; ++d) o = o * n[d] + i[d];
    return static_cast<std::size_t>(o);
  }
  static CellIndex plus(CellIndex i, int a, Index s = 1) {
    i[a] += s;
    return i;
  }

  static Vector face_vector(const StructuredGrid<D>& g, int d, const CellIndex& f) {
    if constexpr (D == 2) {
      const int a = 1 - d;  // the face spans axis a
      const Vector t = g.node(plus(f, a)) - g.node(f);
      // d = 0: (t_y, -t_x); d = 1: (-t_y, t_x): both point towards increasing index
      return d == 0 ? Vector(t[1], -t[0]) : Vector(-t[1], t[0]);
    } else {
      const int a = (d + 1) % 3, b = (d + 2) % 3;
      const Vector p00 = g.node(f), p10 = g.node(plus(f, a)), p01 = g.node(plus(f, b)),
                   p11 = g.node(plus(plus(f, a), b));
      return 0.5 * (p11 - p00).cross(p01 - p10);
    }
  }

  /// 3D: the twist mu of face f along d in the reference position. With the face as the bilinear
  /// map x(s, t) = xbar + a s + b t + c s t, s, t in [-1/2, 1/2] (s along axis (d+1)%3, t along
  /// (d+2)%3), its area vector is a x b = face_vector and its first moment
  /// M = int (x - xbar) n^T dA = (a (a x c)^T + b (c x b)^T) / 12; a skew W (W y = omega x y)
  /// sees only M's axial vector, int n . W (x - xbar) dA = omega . mu with
  /// mu = (a x (a x c) + b x (c x b)) / 12. Zero for parallelograms (c = 0).
  static Vector face_twist(const StructuredGrid<D>& g, int d, const CellIndex& f)
    requires(D == 3)
  {
    const int a_axis = (d + 1) % 3, b_axis = (d + 2) % 3;
    const Vector p00 = g.node(f), p10 = g.node(plus(f, a_axis)), p01 = g.node(plus(f, b_axis)),
                 p11 = g.node(plus(plus(f, a_axis), b_axis));
    const Vector a = 0.5 * ((p10 - p00) + (p11 - p01)), b = 0.5 * ((p01 - p00) + (p11 - p10));
    const Vector c = (p11 - p10) - (p01 - p00);
    return (a.cross(a.cross(c)) + b.cross(c.cross(b))) / 12.0;
  }

  static Vector face_centre(const StructuredGrid<D>& g, int d, const CellIndex& f) {
    Vector s = Vector::Zero();
    for (int m = 0; m < (1 << (D - 1)); ++m) {
      CellIndex n = f;
      int bit = 0;
      for (int a = 0; a < D; ++a)
        if (a != d) n[a] += (m >> bit++) & 1;
      s += g.node(n);
    }
    return s / static_cast<Real>(1 << (D - 1));
  }

  static Vector cell_centroid(const StructuredGrid<D>& g, const CellIndex& c) {
    Vector s = Vector::Zero();
    for (int m = 0; m < (1 << D); ++m) {
      CellIndex n = c;
      for (int d = 0; d < D; ++d) n[d] += (m >> d) & 1;
      s += g.node(n);
    }
    return s / static_cast<Real>(1 << D);
  }

  Real cell_volume(const StructuredGrid<D>& g, const CellIndex& c) const {
    if constexpr (D == 2) {
      const Vector d1 = g.node(plus(plus(c, 0), 1)) - g.node(c);
      const Vector d2 = g.node(plus(c, 1)) - g.node(plus(c, 0));
      return 0.5 * (d1[0] * d2[1] - d1[1] * d2[0]);
    } else {
      // V = 1/3 sum_faces xbar_f . S_f (outward), relative to the cell's first node for accuracy
      const Vector origin = g.node(c);
      Real v = 0;
      for (int d = 0; d < 3; ++d) {
        const int a = (d + 1) % 3, b = (d + 2) % 3;
        for (int side = 0; side < 2; ++side) {
          const CellIndex f = plus(c, d, side);
          const Vector xbar =
              0.25 * (g.node(f) + g.node(plus(f, a)) + g.node(plus(f, b)) + g.node(plus(plus(f, a), b))) - origin;
          const Vector s = face_vector(g, d, f);
          v += (side ? 1.0 : -1.0) * xbar.dot(s);
        }
      }
      return v / 3.0;
    }
  }

  std::array<Index, D> m_n;
  std::array<std::array<Index, D>, D> m_face_shape{};
  std::array<std::vector<flux::FaceGeometry<D>>, D> m_faces;
  std::array<std::vector<Vector>, D> m_face_centre;
  std::array<std::vector<Vector>, D> m_face_velocity;  ///< empty until the first move
  std::array<std::vector<Vector>, D> m_face_twist;     ///< 3D: face_twist in the reference position (2D: empty)
  std::vector<Real> m_volume;
  std::vector<Vector> m_centroid;
  struct Reference {  ///< the position the block was built in (kept from the first move on)
    std::array<std::vector<Vector>, D> normal, face_centre;
    std::vector<Vector> centroid;
  } m_reference;
};

}  // namespace hilde::mesh
