// Orientation of a block interface: how the index axes of a block run in the block beyond one of its
// sides (any permutation of the axes, any of them reversed, 2D and 3D), and the affine maps of cell
// and node indices it implies. A ghost cell of the side maps to the neighbour's interior cell it
// copies (ghost layer m to the m-th layer inside), a transverse ghost (corner) to the neighbour's
// transverse ghost; a node of the shared face to the neighbour's coincident node. docs/grids.md,
// "Block interfaces".
#pragma once

#include <array>
#include <string>

#include "hilde/core/types.hpp"

namespace hilde::mesh {

enum class Side : int { low = 0, high = 1 };

[[nodiscard]] constexpr Side opposite(Side s) { return s == Side::low ? Side::high : Side::low; }

/// Index axis t of a block runs along the neighbour's axis `axis[t]`, in the opposite direction
/// where `reversed[t]`. For the interface's own axis a, `axis[a]` is the neighbour's interface axis
/// and `reversed[a]` says whether the index keeps increasing across the interface (false: our high
/// side meets the neighbour's low side, as inside one block) or turns back (true: high meets high,
/// low meets low, as across the wake cut of a C-grid). Entries beyond the grid's dimension keep
/// their defaults. The default is the aligned interface.
struct Orientation {
  std::array<int, 3> axis{0, 1, 2};
  std::array<bool, 3> reversed{false, false, false};

  friend bool operator==(const Orientation&, const Orientation&) = default;

  [[nodiscard]] bool aligned() const { return *this == Orientation{}; }
  /// The neighbour's side met by our side s of axis a.
  [[nodiscard]] Side neighbour_side(int a, Side s) const { return reversed[std::size_t(a)] ? s : opposite(s); }

  /// Whether axis[0..D) is a permutation of 0..D-1 and the entries beyond D are the defaults.
  template <int D>
  [[nodiscard]] bool valid() const {
    std::array<bool, 3> seen{};
    for (int t = 0; t < 3; ++t) {
      const int n = axis[std::size_t(t)];
      if (t >= D) {
        if (n != t || reversed[std::size_t(t)]) return false;
        continue;
      }
      if (n < 0 || n >= D || seen[std::size_t(n)]) return false;
      seen[std::size_t(n)] = true;
    }
    return true;
  }

  /// The neighbour's orientation towards us.
  template <int D>
  [[nodiscard]] Orientation inverse() const {
    Orientation o;
    for (int t = 0; t < D; ++t) {
      o.axis[std::size_t(axis[std::size_t(t)])] = t;
      o.reversed[std::size_t(axis[std::size_t(t)])] = reversed[std::size_t(t)];
    }
    return o;
  }

  /// This orientation followed by `next` (ours into the neighbour's, then the neighbour's into a
  /// third block's): how our axes run in the third block.
  template <int D>
  [[nodiscard]] Orientation then(const Orientation& next) const {
    Orientation o;
    for (int t = 0; t < D; ++t) {
      const auto ts = std::size_t(t), m = std::size_t(axis[ts]);
      o.axis[ts] = next.axis[m];
      o.reversed[ts] = reversed[ts] != next.reversed[m];
    }
    return o;
  }

  /// For messages: where each of our axes goes, e.g. "(i, j) -> (-j, i)" for i along the
  /// neighbour's reversed j and j along its i.
  template <int D>
  [[nodiscard]] std::string describe() const {
    const char* names = "ijk";
    std::array<std::string, 3> to;
    for (int t = 0; t < D; ++t)
      to[std::size_t(axis[std::size_t(t)] < 0 || axis[std::size_t(t)] >= D ? 0 : axis[std::size_t(t)])] =
          std::string(reversed[std::size_t(t)] ? "-" : "") + names[t];
    std::string from = "(", image = "(";
    for (int t = 0; t < D; ++t) {
      from += std::string(t ? ", " : "") + names[t];
      image += std::string(t ? ", " : "") + (to[std::size_t(t)].empty() ? "?" : to[std::size_t(t)]);
    }
    return from + ") -> " + image + ")";
  }
};

/// An affine map of indices of a block to the neighbour's: i'[axis[t]] = sign[t] i[t] + shift[t].
template <int D>
struct IndexMap {
  std::array<int, D> axis{};
  std::array<Index, D> sign{}, shift{};

  [[nodiscard]] std::array<Index, D> operator()(const std::array<Index, D>& i) const {
    std::array<Index, D> j{};
    for (int t = 0; t < D; ++t) j[std::size_t(axis[std::size_t(t)])] = sign[std::size_t(t)] * i[std::size_t(t)] + shift[std::size_t(t)];
    return j;
  }
};

/// The map of cell indices (`nodes` false) or node indices (true) across side s of axis a of a block
/// with `cells`, to the neighbour with `neighbour_cells`, for orientation o (valid<D>()). Cells: the
/// side's ghost layer m goes to the neighbour's m-th interior layer from its side, a transverse
/// index to its image (ghost to ghost); nodes: the face's nodes to the coincident ones.
template <int D>
[[nodiscard]] IndexMap<D> interface_map(const std::array<Index, D>& cells, const std::array<Index, D>& neighbour_cells,
                                        int a, Side s, const Orientation& o, bool nodes = false) {
  IndexMap<D> m;
  for (int t = 0; t < D; ++t) {
    const auto ts = std::size_t(t);
    const int to = o.axis[ts];
    const bool rev = o.reversed[ts];
    m.axis[ts] = to;
    m.sign[ts] = rev ? -1 : 1;
    const Index n = cells[ts], nn = neighbour_cells[std::size_t(to)];
    Index shift = 0;  // cell indices; a reversed node index is one further (cell i spans nodes i, i + 1)
    if (t != a)
      shift = rev ? nn - 1 : 0;
    else if (!rev)
      shift = s == Side::high ? -n : nn;
    else
      shift = s == Side::high ? nn + n - 1 : -1;
    m.shift[ts] = shift + (nodes && rev ? 1 : 0);
  }
  return m;
}

}  // namespace hilde::mesh
