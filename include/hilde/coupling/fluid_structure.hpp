// Fluid-structure coupling of a 2D or 3D flow solver on a rigidly moving grid with a structural model
// (structure/): paper section 5. The grid moves with the airfoil (pitch about the elastic axis,
// plunge), the loads are the flow's c_l and c_m about the moved elastic axis.
//   full:  inside every pseudo iteration of a physical step, one flow iteration, the loads of the
//          new flow state, one structural pseudo iteration (eq. 45) and the grid moved to the new
//          pose; the step ends when both the flow criterion (eq. 41) and the structural max-norm
//          criterion hold (the paper's "fully coupled" procedure). With DualTimeOptions::extrapolate
//          the step starts from the linear extrapolation of both the flow and (when the model
//          offers extrapolate()) the structure; only the starting iterate changes.
//   loose: the structure is advanced once per physical step, to convergence, with the loads of
//          the end of the previous step; then the flow iterates on the fixed new position (a
//          conventional staggered scheme, so the difference can be measured).
// Prescribed and rigid structures (dynamic == false) just place the grid at their pose of the
// end of the step. A model whose response changes during a run (structure::ForcedThenFree: a
// forced start-up, then the free structure) says so per step with responds_to_loads().
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <utility>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"
#include "hilde/coupling/concepts.hpp"
#include "hilde/mesh/rigid_motion.hpp"
#include "hilde/structure/concepts.hpp"
#include "hilde/time/dual_time.hpp"
#include "hilde/time/implicit_options.hpp"

namespace hilde::coupling {

enum class Coupling { full, loose };

[[nodiscard]] inline std::string to_string(Coupling c) { return c == Coupling::full ? "full" : "loose"; }

struct CouplingOptions {
  Coupling mode = Coupling::full;
  Real structure_tolerance = 1e-6;  ///< max-norm of the structural residual (section 5)
  Index structure_max_iterations = 100;  ///< loose mode: cap of the structural iterations per step
  Real elastic_axis_x = 0.25, elastic_axis_y = 0;  ///< rotation point in the reference grid
  Real chord = 1;  ///< reference length of the coefficients
  /// A fixed incidence of the airfoil to the free stream on top of the structure's pitch [rad]:
  /// the grid is rotated by incidence + alpha about the elastic axis, while the structure (its
  /// springs, alpha_0) sees alpha alone. The free stream stays along +x, so lift, drag and the
  /// plunge stay normal and parallel to it (a free-stream angle of attack; lco2d flow.aoa_deg).
  Real incidence = 0;
  /// Full coupling: a physical step may also end when the loads have settled, i.e. c_l and c_m
  /// changed by less than this between two successive inner iterations (with the structural
  /// criterion and at least min_inner iterations), whether or not the flow criterion holds yet. The
  /// motion depends on the flow through these two numbers only. 0: off (the flow criterion alone).
  Real loads_tolerance = 0;
  void validate() const {
    require(std::isfinite(structure_tolerance) && structure_tolerance > 0,
            "CouplingOptions: structure_tolerance must be > 0, got " + std::to_string(structure_tolerance));
    require(structure_max_iterations >= 1, "CouplingOptions: structure_max_iterations must be >= 1");
    require(std::isfinite(elastic_axis_x) && std::isfinite(elastic_axis_y),
            "CouplingOptions: the elastic axis must be finite");
    require(std::isfinite(chord) && chord > 0, "CouplingOptions: chord must be > 0, got " + std::to_string(chord));
    require(std::isfinite(incidence), "CouplingOptions: incidence must be finite");
    require(std::isfinite(loads_tolerance) && loads_tolerance >= 0,
            "CouplingOptions: loads_tolerance must be >= 0, got " + std::to_string(loads_tolerance));
  }
};

/// What one coupled physical step did.
struct StepReport {
  time::DualTimeReport flow;     ///< inner iterations and flow norms (converged: both criteria)
  bool loads_settled = false;    ///< the step ended on CouplingOptions::loads_tolerance
  Real structure_residual = 0;   ///< max-norm of the last structural residual
  Index structure_iterations = 0;
};

/// Couples `Flow` (a CoupledFlow, coupling/concepts.hpp: solver::MultiBlockSolver in 2D or 3D) with
/// the structural model `St`. Holds references: both must outlive it. In 3D the pitch is about the
/// axis through the elastic axis parallel to z, the plunge along y (mesh::pitch_plunge).
template <CoupledFlow Flow, structure::StructuralModel St>
class FluidStructure {
 public:
  static constexpr int dim = flow_motion_t<Flow>::dim;

  FluidStructure(Flow& flow, St& structure, CouplingOptions options = {})
      : m_flow(flow), m_structure(structure), m_options(options) {
    m_options.validate();
  }

  /// Places the grid at the structure's current pose, starts both physical-time histories at
  /// t0 and takes the loads of the current flow state.
  void start(Real t0 = 0) {
    m_flow.start_physical_time(t0);
    attach(true);
  }

  /// Couples a structure to a flow whose physical-time history goes on (not restarted): a
  /// structure released after a prescribed start-up (start_structure: its history starts at the
  /// flow's time), or one restored from a checkpoint (start_structure = false). Places the grid at
  /// the structure's pose and takes the loads there.
  void attach(bool start_structure) {
    if (start_structure) m_structure.start(m_flow.physical_time());
    place();
    m_forces = current_forces();
  }

  /// One physical step of size dto.dt. Collective.
  StepReport step(const time::DualTimeOptions& dto, const time::ImplicitOptions& io) {
    dto.validate();
    io.validate();
    StepReport rep;
    m_structure.begin_step(dto.dt, dto.bdf2);
    const bool dynamic = responds_to_loads();
    if (!dynamic || m_options.mode == Coupling::loose) {
      const structure::Loads loads = loads_of(m_forces);
      for (Index k = 0; k < m_options.structure_max_iterations; ++k) {
        rep.structure_residual = m_structure.pseudo_iteration(loads);
        rep.structure_iterations = k + 1;
        if (!dynamic || rep.structure_residual <= m_options.structure_tolerance) break;
      }
      place();
    } else if (dto.extrapolate) {
      if constexpr (requires { m_structure.extrapolate(); }) {
        m_structure.extrapolate();  // the pose the extrapolated flow belongs to
        place();
      }
    }
    m_flow.begin_physical_step(dto);
    decltype(m_forces) last{};  // the loads of the previous inner iteration (loads_tolerance)
    // the flow's inner iterations (time/dual_time.hpp), each followed (full coupling) by one
    // structural pseudo iteration with its loads and the grid moved to the new pose
    rep.flow = time::inner_iterations(m_flow, dto, io, [&](Index m, const time::ResidualNorms&) {
      time::InnerVerdict v;
      if (dynamic && m_options.mode == Coupling::full) {
        const auto f = current_forces();
        if (m_options.loads_tolerance > 0 && m > 0)
          v.settled = std::abs(f.cl - last.cl) < m_options.loads_tolerance &&
                      std::abs(f.cm - last.cm) < m_options.loads_tolerance;
        last = f;
        rep.structure_residual = m_structure.pseudo_iteration(loads_of(f));
        ++rep.structure_iterations;
        place();
        v.ready = rep.structure_residual <= m_options.structure_tolerance;
      }
      return v;
    });
    rep.loads_settled =
        rep.flow.converged && !dto.satisfied(rep.flow.first_l2, time::ResidualNorms{rep.flow.last_l2, rep.flow.last_max});
    m_flow.end_physical_step();
    m_structure.end_step();
    m_forces = current_forces();
    return rep;
  }

  /// Coefficients at the end of the last step (or at start): c_m about the moved elastic axis.
  [[nodiscard]] const auto& forces() const { return m_forces; }
  /// For restarts: the loads the loose mode starts the next step from.
  template <class Forces>
  void set_forces(const Forces& f) {
    m_forces = f;
  }
  [[nodiscard]] const CouplingOptions& options() const { return m_options; }

  /// The rigid grid motion of a pose: pitch (plus the fixed incidence) about the elastic axis,
  /// then plunge.
  [[nodiscard]] mesh::RigidMotion<dim> motion_of(const structure::Pose& p) const {
    Eigen::Matrix<Real, dim, 1> ea = Eigen::Matrix<Real, dim, 1>::Zero();
    ea[0] = m_options.elastic_axis_x;
    ea[1] = m_options.elastic_axis_y;
    return mesh::pitch_plunge(p.alpha + m_options.incidence, p.h, p.alpha_dot, p.h_dot, ea);
  }

 private:
  /// Whether the open step's pose depends on the loads: St::dynamic, or the model's own answer
  /// (asked after begin_step) when it offers responds_to_loads().
  [[nodiscard]] bool responds_to_loads() const {
    if constexpr (requires { m_structure.responds_to_loads(); })
      return St::dynamic && m_structure.responds_to_loads();
    else
      return St::dynamic;
  }
  void place() { m_flow.set_motion(motion_of(m_structure.pose())); }
  [[nodiscard]] auto current_forces() const {
    const Eigen::Matrix<Real, dim, 1> ea = m_flow.motion().pivot_position();
    return m_flow.forces(m_options.chord, ea[0], ea[1]);
  }
  template <class Forces>
  static structure::Loads loads_of(const Forces& f) {
    structure::Loads l;
    l.cl = f.cl;
    l.cm = f.cm;
    return l;
  }

  Flow& m_flow;
  St& m_structure;
  CouplingOptions m_options;
  decltype(std::declval<const Flow&>().forces()) m_forces{};
};

}  // namespace hilde::coupling
