// ParaView output: VTK XML StructuredGrid files (.vts) of one block (node coordinates as Points,
// cell and point data arrays), plus the .vtm multiblock and .pvd time-collection index files that
// group several blocks or time steps. Format: "VTK File Formats", VTK User's Guide 11th ed.
// (Kitware 2010), ch. 19. ASCII or appended raw binary (header_type UInt64, native byte order).
//
// Why VTK XML and not CGNS: Debian 12 does ship CGNS (libcgns-dev 3.4.0, with HDF5), but the XML
// files need no library at all (a few hundred lines here), ParaView and VisIt read them natively,
// and an independent reader (Debian's python3-vtk9) can check them in a test. CGNS remains the
// better archive format for exchange with other solvers; docs/io.md says more.
#pragma once

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <ostream>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "hilde/core/types.hpp"
#include "hilde/gas/state_layout.hpp"
#include "hilde/mesh/structured_grid.hpp"
#include "hilde/field/block_field.hpp"

namespace hilde::io {

/// How data arrays are stored in a .vts file.
enum class VtkEncoding {
  ascii,         ///< numbers in the XML (shortest round-trip form); must be finite
  appended_raw   ///< one raw binary block after the XML: exact, compact, non-finite values allowed
};

/// One named data array in VTK order (i fastest, then j, then k), n_components values per tuple.
struct VtkArray {
  std::string name;
  int n_components = 1;
  std::vector<Real> values;
};

struct VtkOptions {
  VtkEncoding encoding = VtkEncoding::appended_raw;
  /// Written as the field-data array "TimeValue", which ParaView shows as the data set's time.
  std::optional<Real> time;
};

/// One entry of a .pvd collection: `file` (relative to the .pvd's folder) holds time step `time`.
struct PvdEntry {
  Real time = 0;
  std::string file;
  int part = 0;  ///< several parts (e.g. blocks) may share a time step
};

namespace detail {

/// Calls f(index) over an n[0] x ... box in VTK order (axis 0 fastest).
template <int D, class F>
void for_each_vtk_index(const std::array<Index, D>& n, F&& f) {
  std::array<Index, D> i{};
  if constexpr (D == 2) {
    for (i[1] = 0; i[1] < n[1]; ++i[1])
      for (i[0] = 0; i[0] < n[0]; ++i[0]) f(i);
  } else {
    for (i[2] = 0; i[2] < n[2]; ++i[2])
      for (i[1] = 0; i[1] < n[1]; ++i[1])
        for (i[0] = 0; i[0] < n[0]; ++i[0]) f(i);
  }
}

inline std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&apos;"; break;
      default: o += c;
    }
  }
  return o;
}

inline void put_number(std::string& s, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  s.append(buf, r.ptr);
}

inline const char* vtk_byte_order() { return std::endian::native == std::endian::big ? "BigEndian" : "LittleEndian"; }

inline std::string xml_header(const char* type, const char* version, bool header_type) {
  return std::string("<?xml version=\"1.0\"?>\n<VTKFile type=\"") + type + "\" version=\"" + version +
         "\" byte_order=\"" + vtk_byte_order() + "\"" + (header_type ? " header_type=\"UInt64\"" : "") + ">\n";
}

inline void check_arrays(const std::vector<VtkArray>& arrays, std::size_t tuples, const char* where, bool finite) {
  std::set<std::string> names;
  for (const VtkArray& a : arrays) {
    if (a.name.empty()) throw std::invalid_argument(std::string("write_vts: a ") + where + " array has no name");
    if (!names.insert(a.name).second)
      throw std::invalid_argument(std::string("write_vts: two ") + where + " arrays are named '" + a.name + "'");
    if (a.n_components < 1)
      throw std::invalid_argument("write_vts: " + std::string(where) + " array '" + a.name +
                                  "' needs at least one component");
    if (a.values.size() != tuples * static_cast<std::size_t>(a.n_components))
      throw std::invalid_argument("write_vts: " + std::string(where) + " array '" + a.name + "' holds " +
                                  std::to_string(a.values.size()) + " values, expected " + std::to_string(tuples) +
                                  " x " + std::to_string(a.n_components));
    if (finite)
      for (Real v : a.values)
        if (!std::isfinite(v))
          throw std::invalid_argument("write_vts: " + std::string(where) + " array '" + a.name +
                                      "' has a non-finite value, which ASCII VTK readers reject; "
                                      "write it with VtkEncoding::appended_raw");
  }
}

/// Accumulates the XML of the data arrays and, for appended output, the binary block.
class VtsBuilder {
 public:
  explicit VtsBuilder(VtkEncoding enc) : m_enc(enc) {}

  void array(std::string& xml, const std::string& name, int n_components, const std::vector<Real>& v,
             const char* indent) {
    xml += std::string(indent) + "<DataArray type=\"Float64\" Name=\"" + xml_escape(name) +
           "\" NumberOfComponents=\"" + std::to_string(n_components) + "\" format=\"";
    if (m_enc == VtkEncoding::appended_raw) {
      xml += "appended\" offset=\"" + std::to_string(m_appended.size()) + "\"/>\n";
      const std::uint64_t bytes = v.size() * sizeof(Real);
      m_appended.append(reinterpret_cast<const char*>(&bytes), sizeof bytes);
      m_appended.append(reinterpret_cast<const char*>(v.data()), bytes);
      return;
    }
    xml += "ascii\">\n";
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (k % 6 == 0) xml += std::string(indent) + "  ";
      put_number(xml, v[k]);
      xml += (k % 6 == 5 || k + 1 == v.size()) ? "\n" : " ";
    }
    xml += std::string(indent) + "</DataArray>\n";
  }
  [[nodiscard]] const std::string& appended() const { return m_appended; }

 private:
  VtkEncoding m_enc;
  std::string m_appended;
};

inline void write_text_file(const std::string& path, const std::string& text, const char* what) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw std::runtime_error(std::string("cannot open ") + what + " file '" + path + "' for writing");
  f << text;
  f.close();
  if (!f) throw std::runtime_error(std::string("error while writing ") + what + " file '" + path + "'");
}

}  // namespace detail

/// Cell array of the cells n[0] x ...: f(i, out) writes the n_components values of cell i.
template <int D, class F>
VtkArray make_cell_array(std::string name, int n_components, const std::array<Index, D>& cells, F&& f) {
  VtkArray a{std::move(name), n_components, {}};
  Index total = 1;
  for (int d = 0; d < D; ++d) total *= cells[d];
  a.values.resize(static_cast<std::size_t>(total * n_components));
  Real* out = a.values.data();
  detail::for_each_vtk_index<D>(cells, [&](const std::array<Index, D>& i) {
    f(i, out);
    out += n_components;
  });
  return a;
}

/// Point (node) array of a grid: f(node index, out) writes the n_components values of that node.
template <int D, class F>
VtkArray make_point_array(std::string name, int n_components, const mesh::StructuredGrid<D>& grid, F&& f) {
  std::array<Index, D> nodes;
  for (int d = 0; d < D; ++d) nodes[d] = grid.nodes(d);
  return make_cell_array<D>(std::move(name), n_components, nodes, std::forward<F>(f));
}

/// Variable `var` of the interior cells of a field, as a scalar cell array.
template <int D>
VtkArray cell_variable(std::string name, const field::BlockField<D>& q, int var) {
  if (var < 0 || var >= q.n_vars())
    throw std::invalid_argument("cell_variable: variable " + std::to_string(var) + " of a field with " +
                                std::to_string(q.n_vars()) + " variables");
  return make_cell_array<D>(std::move(name), 1, q.cells(),
                            [&](const std::array<Index, D>& i, Real* out) { out[0] = q.cell(i)[var]; });
}

/// Density, velocity (3 components, so that ParaView treats it as a vector also in 2D), pressure
/// and Mach number of a conserved ideal-gas field (layout rho, rho u_d, rho E, ...).
template <int D>
std::vector<VtkArray> flow_cell_arrays(const field::BlockField<D>& q, Real gamma) {
  using L = gas::StateLayout<D>;
  if (q.n_vars() < L::n_vars)
    throw std::invalid_argument("flow_cell_arrays: the field has " + std::to_string(q.n_vars()) +
                                " variables, fewer than rho, momentum and energy");
  std::vector<VtkArray> out;
  out.push_back(make_cell_array<D>("density", 1, q.cells(),
                                   [&](const std::array<Index, D>& i, Real* o) { o[0] = q.cell(i)[L::rho]; }));
  out.push_back(make_cell_array<D>("velocity", 3, q.cells(), [&](const std::array<Index, D>& i, Real* o) {
    const Real* c = q.cell(i);
    for (int d = 0; d < 3; ++d) o[d] = d < D ? c[L::mom(d)] / c[L::rho] : 0.0;
  }));
  auto pressure = [&](const Real* c) {
    Real m2 = 0;
    for (int d = 0; d < D; ++d) m2 += c[L::mom(d)] * c[L::mom(d)];
    return (gamma - 1.0) * (c[L::energy] - 0.5 * m2 / c[L::rho]);
  };
  out.push_back(make_cell_array<D>("pressure", 1, q.cells(),
                                   [&](const std::array<Index, D>& i, Real* o) { o[0] = pressure(q.cell(i)); }));
  out.push_back(make_cell_array<D>("Mach", 1, q.cells(), [&](const std::array<Index, D>& i, Real* o) {
    const Real* c = q.cell(i);
    Real u2 = 0;
    for (int d = 0; d < D; ++d) u2 += c[L::mom(d)] * c[L::mom(d)];
    u2 /= c[L::rho] * c[L::rho];
    o[0] = std::sqrt(u2 / (gamma * pressure(c) / c[L::rho]));  // NaN for a non-physical state
  }));
  return out;
}

/// Writes one block as a VTK XML StructuredGrid. Cell arrays have grid.total_cells() tuples,
/// point arrays one per node, both in VTK order (make_cell_array / make_point_array give it).
/// Throws std::invalid_argument for mis-sized, unnamed or duplicate arrays.
template <int D>
void write_vts(std::ostream& out, const mesh::StructuredGrid<D>& grid, const std::vector<VtkArray>& cell_data,
               const std::vector<VtkArray>& point_data = {}, const VtkOptions& options = {}) {
  static_assert(D == 2 || D == 3, "structured grids are 2D or 3D");
  std::size_t n_points = 1;
  for (int d = 0; d < D; ++d) {
    if (grid.cells(d) < 1) throw std::invalid_argument("write_vts: the grid has no cells along axis " + std::to_string(d));
    n_points *= static_cast<std::size_t>(grid.nodes(d));
  }
  const bool ascii = options.encoding == VtkEncoding::ascii;
  detail::check_arrays(cell_data, static_cast<std::size_t>(grid.total_cells()), "cell", ascii);
  detail::check_arrays(point_data, n_points, "point", ascii);
  if (options.time && ascii && !std::isfinite(*options.time))
    throw std::invalid_argument("write_vts: the time value is not finite");

  std::string extent;
  for (int d = 0; d < 3; ++d) extent += (d ? " 0 " : "0 ") + std::to_string(d < D ? grid.cells(d) : 0);
  std::string xml = detail::xml_header("StructuredGrid", "1.0", true);
  xml += "  <StructuredGrid WholeExtent=\"" + extent + "\">\n";
  if (options.time) {
    xml += "    <FieldData>\n      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">";
    detail::put_number(xml, *options.time);
    xml += "</DataArray>\n    </FieldData>\n";
  }
  xml += "    <Piece Extent=\"" + extent + "\">\n";
  detail::VtsBuilder b(options.encoding);
  xml += "      <PointData>\n";
  for (const VtkArray& a : point_data) b.array(xml, a.name, a.n_components, a.values, "        ");
  xml += "      </PointData>\n      <CellData>\n";
  for (const VtkArray& a : cell_data) b.array(xml, a.name, a.n_components, a.values, "        ");
  xml += "      </CellData>\n      <Points>\n";
  std::vector<Real> points;
  points.reserve(3 * n_points);
  std::array<Index, D> nodes;
  for (int d = 0; d < D; ++d) nodes[d] = grid.nodes(d);
  detail::for_each_vtk_index<D>(nodes, [&](const std::array<Index, D>& i) {
    const auto x = grid.node(i);
    for (int c = 0; c < 3; ++c) points.push_back(c < D ? x[c] : 0.0);
  });
  b.array(xml, "Points", 3, points, "        ");
  xml += "      </Points>\n    </Piece>\n  </StructuredGrid>\n";
  out << xml;
  if (!ascii) {
    out << "  <AppendedData encoding=\"raw\">\n   _";
    out.write(b.appended().data(), static_cast<std::streamsize>(b.appended().size()));
    out << "\n  </AppendedData>\n";
  }
  out << "</VTKFile>\n";
}

/// Writes one block to `path` (conventionally *.vts); throws std::runtime_error naming it on failure.
template <int D>
void write_vts(const std::string& path, const mesh::StructuredGrid<D>& grid, const std::vector<VtkArray>& cell_data,
               const std::vector<VtkArray>& point_data = {}, const VtkOptions& options = {}) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw std::runtime_error("cannot open VTK file '" + path + "' for writing");
  write_vts<D>(f, grid, cell_data, point_data, options);
  f.close();
  if (!f) throw std::runtime_error("error while writing VTK file '" + path + "'");
}

/// Writes a .vtm multiblock index of the given .vts files (paths relative to the .vtm's folder);
/// `names`, if given, labels the blocks in ParaView's pipeline browser.
inline void write_vtm(const std::string& path, const std::vector<std::string>& files,
                      const std::vector<std::string>& names = {}) {
  if (!names.empty() && names.size() != files.size())
    throw std::invalid_argument("write_vtm: " + std::to_string(names.size()) + " names for " +
                                std::to_string(files.size()) + " files");
  std::string xml = detail::xml_header("vtkMultiBlockDataSet", "1.0", true) + "  <vtkMultiBlockDataSet>\n";
  for (std::size_t k = 0; k < files.size(); ++k)
    xml += "    <DataSet index=\"" + std::to_string(k) + "\" name=\"" +
           detail::xml_escape(names.empty() ? "block " + std::to_string(k + 1) : names[k]) + "\" file=\"" +
           detail::xml_escape(files[k]) + "\"/>\n";
  xml += "  </vtkMultiBlockDataSet>\n</VTKFile>\n";
  detail::write_text_file(path, xml, "VTK multiblock");
}

/// Writes a .pvd collection (ParaView's time-series index) of .vts or .vtm files.
inline void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries) {
  std::string xml = detail::xml_header("Collection", "0.1", false) + "  <Collection>\n";
  for (const PvdEntry& e : entries) {
    if (!std::isfinite(e.time)) throw std::invalid_argument("write_pvd: non-finite time for '" + e.file + "'");
    xml += "    <DataSet timestep=\"";
    detail::put_number(xml, e.time);
    xml += "\" group=\"\" part=\"" + std::to_string(e.part) + "\" file=\"" + detail::xml_escape(e.file) + "\"/>\n";
  }
  xml += "  </Collection>\n</VTKFile>\n";
  detail::write_text_file(path, xml, "ParaView collection");
}

/// Writes every block as "<stem>_<k>.vts" (k from 0) next to `vtm_path` and the .vtm index that
/// groups them; returns the block file names as listed in the index. `cell_data` is empty or
/// holds one list of arrays per block.
template <int D>
std::vector<std::string> write_multiblock(const std::string& vtm_path, const std::vector<mesh::StructuredGrid<D>>& grids,
                                          const std::vector<std::vector<VtkArray>>& cell_data,
                                          const VtkOptions& options = {}) {
  if (!cell_data.empty() && cell_data.size() != grids.size())
    throw std::invalid_argument("write_multiblock: " + std::to_string(cell_data.size()) + " cell-data lists for " +
                                std::to_string(grids.size()) + " blocks");
  const std::filesystem::path p(vtm_path);
  std::vector<std::string> files;
  for (std::size_t k = 0; k < grids.size(); ++k) {
    files.push_back(p.stem().string() + "_" + std::to_string(k) + ".vts");
    write_vts<D>((p.parent_path() / files.back()).string(), grids[k],
                 cell_data.empty() ? std::vector<VtkArray>{} : cell_data[k], {}, options);
  }
  write_vtm(vtm_path, files);
  return files;
}

}  // namespace hilde::io
