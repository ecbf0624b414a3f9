// lco3d case file: lco2d's keys and the span's (docs/cases.md, `lco3d --list-keys`), and the
// summary. Non-generic (docs/contributing.md, "Edges stay non-generic").
#include <fmt/format.h>

#include "hilde/io/case_file.hpp"
#include "hilde/io/summary.hpp"
#include "lco3d/lco3d.hpp"

namespace hilde::examples {

std::string turbulence_key(turbulence::HybridMode m) {
  switch (m) {
    case turbulence::HybridMode::rans: return "sa";
    case turbulence::HybridMode::des97: return "des97";
    case turbulence::HybridMode::ddes: return "ddes";
  }
  return "?";
}

Lco3dConfig read_lco3d_case(io::CaseFile& cf) {
  Lco3dConfig c;
  c.base = read_lco2d_case(cf, "lco3d_out");
  auto& e = c.span;
  e.span = cf.real("grid.span", io::Range{.low = 0, .high = 1000, .open_low = true}, 10.0 / 3.0,
                   "span of the extruded O-H grid (the experiment's 1 m over c = 0.3 m) [chord]");
  e.nodes = cf.integer("grid.nk", io::IntRange{.low = 2, .high = 100000}, 33,
                       "node planes along the span (nk; cells nk - 1), equally spaced [-]");
  e.blocks = static_cast<int>(cf.integer("grid.span_blocks", io::IntRange{.low = 1, .high = 10000}, 3,
                                         "blocks along the span (of grid.blocks each; the paper's 24 = 4 x 2 x 3) [-]"));
  e.boundary = cf.string_choice("grid.span_boundary", {"periodic", "slip_wall"}, "periodic",
                                "the span's ends: one translated periodic interface (a nominally 2D section, the "
                                "default for DES; docs/grids.md) or slip walls [-]") == "slip_wall"
                   ? mesh::SpanBoundary::slip_wall
                   : mesh::SpanBoundary::periodic;
  const std::string model =
      cf.string_choice("turbulence.model", {"sa", "des97", "ddes"}, "sa",
                       "turbulence model on flow.model = \"sa\": RANS with Spalart-Allmaras, or detached-eddy "
                       "simulation with its length scale: DES97 min(d, C_DES Delta) (the paper's eq. 26) or DDES "
                       "(Spalart et al. 2006, shielded boundary layers); docs/turbulence.md [-]");
  c.turbulence = model == "des97" ? turbulence::HybridMode::des97
                 : model == "ddes" ? turbulence::HybridMode::ddes
                                   : turbulence::HybridMode::rans;
  c.des.c_des = cf.real("turbulence.c_des", io::Range{.low = 0, .high = 10, .open_low = true}, 0.65,
                        "DES constant C_DES of the length scale C_DES Delta, Delta the largest cell spacing (0.65: "
                        "Shur et al. 1999, decaying isotropic turbulence) [-]");
  const bool has_from_2d = cf.present("startup.from_2d");
  const auto from_2d = cf.path("startup.from_2d", "",
                               "start from this lco2d checkpoint of the same section case (the lco2d keys of this "
                               "file; checked by its fingerprint): its flow extruded over the span, its structure, "
                               "time and history go on; instead of startup.field (--restart, a 3D checkpoint, comes "
                               "first) [file]");
  if (has_from_2d) c.from_2d = from_2d.string();
  c.span_perturbation = cf.real("startup.span_perturbation", io::Range::closed(0, 0.1), 1e-3,
                                "startup.from_2d: the spanwise velocity w = this U_inf sin(2 pi z / span) added to the "
                                "extruded flow at constant pressure, to start 3D structures [-]");
  if (!cf.documentation_mode()) {
    const Index cells = e.nodes - 1;
    if (cells < 3 * Index(e.blocks))
      cf.fail("grid.span_blocks", fmt::format("each span block needs at least 3 cells (WENO5's ghost layers): nk - 1 = "
                                              "{} cells do not make {} blocks",
                                              cells, e.blocks));
    if (c.base.vortex_correction)
      cf.fail("flow.vortex_correction", "the point-vortex far field is 2D only (lco3d leaves it off)");
    if (c.base.airfoil.model != FlowModel::sa)
      cf.fail("flow.model", "lco3d instantiates the SA solver only (laminar is lco2d's)");
    if (c.base.airfoil.scheme != AirfoilScheme::weno5_lde)
      cf.fail("scheme.flux", "lco3d instantiates WENO5 + LDE only (Roe is lco2d's)");
  }
  return c;
}

Lco3dConfig load_lco3d_case(const std::string& path) {
  io::CaseFile cf = io::CaseFile::open(path);
  Lco3dConfig c = read_lco3d_case(cf);
  cf.finish();
  if (c.base.label.empty()) c.base.label = path;
  return c;
}

Lco3dConfig full_lco3d_config() {
  io::CaseFile cf = io::CaseFile::from_string("", "<built-in default case>");
  Lco3dConfig c = read_lco3d_case(cf);
  cf.finish();
  c.base.airfoil.blocks = {4, 2};  // x 3 in span: the paper's 24 blocks
  c.base.label = "Case E in 3D (SA, 193 x 97 x 33 nodes, span 3.33 c, periodic)";
  return c;
}

Lco3dConfig quick_lco3d_config() {
  Lco3dConfig c = full_lco3d_config();
  c.base.airfoil.ni = 65;
  c.base.airfoil.nj = 33;
  c.base.airfoil.blocks = {2, 1};
  c.span.nodes = 5;
  c.span.blocks = 1;
  c.base.t_end = 12;
  c.base.checkpoint_every = 200;
  c.base.directory = "lco3d_quick_out";
  c.base.source = "<built-in quick case>";
  c.base.label = "Case E in 3D, quick (65 x 33 x 5 nodes, t <= 12)";
  return c;
}

std::string lco3d_key_table() {
  io::CaseFile doc = io::CaseFile::documentation_only();
  (void)read_lco3d_case(doc);
  return io::key_table_markdown(doc.documented_keys());
}

std::string span_fingerprint(const Lco3dConfig& c) {
  const auto& e = c.span;
  return fmt::format(" span={:.17g} nk={} span_blocks={} span_boundary={} turbulence={}", e.span, e.nodes, e.blocks,
                     e.boundary == mesh::SpanBoundary::periodic ? "periodic" : "slip_wall", turbulence_key(c.turbulence)) +
         (c.turbulence != turbulence::HybridMode::rans ? fmt::format(" c_des={:.17g}", c.des.c_des) : std::string());
}

void add_lco3d_summary(io::Summary& s, const Lco3dConfig& cfg, const Lco2dResult& r) {
  add_lco2d_summary(s, cfg.base, r);
  s.set("span", cfg.span.span);
  s.set("nk", static_cast<long long>(cfg.span.nodes));
  s.set("span_blocks", static_cast<long long>(cfg.span.blocks));
  s.set("span_boundary", cfg.span.boundary == mesh::SpanBoundary::periodic ? "periodic" : "slip_wall");
  s.set("turbulence", turbulence_key(cfg.turbulence));
  s.set("c_des", cfg.des.c_des);
  s.set("from_2d", cfg.from_2d);
}

}  // namespace hilde::examples
