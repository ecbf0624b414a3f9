// Errors raised by solvers: a non-physical state names the cell, its position and the time.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "hilde/core/types.hpp"

namespace hilde::solver {

/// Thrown when a cell reaches negative (or non-finite) density or pressure. The solver that throws
/// it has already restored its last good state, at `last_good_time`.
class NonPhysicalState : public std::runtime_error {
 public:
  NonPhysicalState(const std::string& what, std::vector<Index> cell, Real time, Real last_good_time, Real rho, Real p)
      : std::runtime_error(what), m_cell(std::move(cell)), m_time(time), m_last_good(last_good_time), m_rho(rho), m_p(p) {}
  [[nodiscard]] const std::vector<Index>& cell() const { return m_cell; }
  [[nodiscard]] Real time() const { return m_time; }
  [[nodiscard]] Real last_good_time() const { return m_last_good; }
  [[nodiscard]] Real density() const { return m_rho; }
  [[nodiscard]] Real pressure() const { return m_p; }

 private:
  std::vector<Index> m_cell;
  Real m_time, m_last_good, m_rho, m_p;
};

}  // namespace hilde::solver
