// lco3d: the aeroelastic LCO of lco2d on a 3D O-H grid, the section's O-grid extruded in span
// (issue 19). The same case-file keys as lco2d (docs/cases.md) plus the span's; the coupled loop
// is lco2d's (lco2d/lib/lco_run_impl.hpp) with the 3D solver (lco3d/lib/solver3d.hpp). Turbulence:
// SA, DES97 or DDES (turbulence.model), one solver configuration for the three.
#pragma once

#include <string>

#include "hilde/mesh/extrude.hpp"
#include "hilde/turbulence/des.hpp"
#include "lco2d/lco2d.hpp"

namespace hilde::examples {

/// An lco3d case: lco2d's (section, flow, structure, time, stop, output) and the extrusion.
struct Lco3dConfig {
  Lco2dConfig base;
  mesh::Extrusion span;  ///< grid.span, grid.nk, grid.span_blocks, grid.span_boundary
  turbulence::HybridMode turbulence = turbulence::HybridMode::rans;  ///< turbulence.model: sa, des97, ddes
  turbulence::DesConstants des;                                     ///< turbulence.c_des
  std::string from_2d;        ///< startup.from_2d: an lco2d checkpoint of the same section case ("" none)
  Real span_perturbation = 1e-3;  ///< startup.span_perturbation: w / U_inf of the extruded start
};

/// "sa", "des97", "ddes".
[[nodiscard]] std::string turbulence_key(turbulence::HybridMode m);

/// Reads the keys of an lco3d case (lco2d's and the span's) from cf; cf.finish() is the caller's.
[[nodiscard]] Lco3dConfig read_lco3d_case(io::CaseFile& cf);
[[nodiscard]] Lco3dConfig load_lco3d_case(const std::string& path);
/// The built-in quick case: Case E on a coarse 3D grid (65 x 33 x 5 nodes), a short record.
[[nodiscard]] Lco3dConfig quick_lco3d_config();
/// --full: Case E on the paper's O-H grid, 193 x 97 x 33 nodes in 24 blocks (4 x 2 x 3), span 3.33 c.
[[nodiscard]] Lco3dConfig full_lco3d_config();
/// The case-file keys as a Markdown table (--list-keys).
[[nodiscard]] std::string lco3d_key_table();
/// The extrusion and the turbulence model in the checkpoint's fingerprint (a 3D checkpoint
/// continues only its own span and model).
[[nodiscard]] std::string span_fingerprint(const Lco3dConfig& c);

/// Runs the case (from `restart`, a checkpoint of the same case, when not empty).
[[nodiscard]] Lco2dResult run_lco3d(const Lco3dConfig& cfg, const LcoHooks& hooks, const std::string& restart);

/// lco2d's summary keys and the span's.
void add_lco3d_summary(io::Summary& s, const Lco3dConfig& cfg, const Lco2dResult& r);

}  // namespace hilde::examples
