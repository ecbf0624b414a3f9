// Communicator policy of the distributed solvers: rank and size, the reductions they need
// (sums and maxima in place, a gather of variable-length pieces to every rank) and non-blocking
// point-to-point messages of Reals for halo slabs. SerialCommunicator is the one-rank model and
// needs no library; parallel/mpi_communicator.hpp wraps MPI (the only header including <mpi.h>).
// See docs/parallel.md.
#pragma once

#include <algorithm>
#include <climits>
#include <concepts>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <vector>

#include "hilde/core/types.hpp"

namespace hilde::parallel {

/// What the distributed solvers call on a communicator. Every operation except isend/irecv is
/// collective: all ranks call it in the same order with the same sizes. Reductions work in place
/// and leave the same values on every rank. allgatherv(mine, all, counts) concatenates every
/// rank's `mine` (counts[r] Reals from rank r) into `all`, in rank order, on every rank.
/// isend/irecv start a message of Reals tagged `tag` (0 <= tag <= max_tag()) and return a request
/// that wait_all completes; the buffers must stay alive and untouched until then.
template <class C>
concept Communicator = std::copy_constructible<C> &&
    requires(C& c, const C& cc, std::span<Real> buf, std::span<const Real> cbuf, std::span<const int> counts,
             std::vector<typename C::Request>& requests, int peer, int tag) {
      typename C::Request;
      { cc.rank() } -> std::convertible_to<int>;
      { cc.size() } -> std::convertible_to<int>;
      { cc.max_tag() } -> std::convertible_to<int>;
      c.allreduce_sum(buf);
      c.allreduce_max(buf);
      { c.allreduce_sum(Real{}) } -> std::same_as<Real>;
      { c.allreduce_max(Real{}) } -> std::same_as<Real>;
      c.allgatherv(cbuf, buf, counts);
      { c.isend(cbuf, peer, tag) } -> std::same_as<typename C::Request>;
      { c.irecv(buf, peer, tag) } -> std::same_as<typename C::Request>;
      c.wait_all(requests);
      c.barrier();
    };

/// Minimum over ranks through allreduce_max (negation is exact).
template <Communicator C>
[[nodiscard]] Real allreduce_min(C& comm, Real x) {
  return -comm.allreduce_max(-x);
}

/// One process, rank 0 of 1: reductions leave their arguments as they are and there is no peer to
/// message (isend/irecv throw std::logic_error; single-rank halo plans never call them).
struct SerialCommunicator {
  struct Request {};

  [[nodiscard]] int rank() const { return 0; }
  [[nodiscard]] int size() const { return 1; }
  [[nodiscard]] int max_tag() const { return INT_MAX; }

  void allreduce_sum(std::span<Real>) {}
  void allreduce_max(std::span<Real>) {}
  [[nodiscard]] Real allreduce_sum(Real x) { return x; }
  [[nodiscard]] Real allreduce_max(Real x) { return x; }
  void allgatherv(std::span<const Real> mine, std::span<Real> all, std::span<const int> counts) {
    if (counts.size() != 1 || counts[0] < 0 || static_cast<std::size_t>(counts[0]) != mine.size() ||
        all.size() < mine.size())
      throw std::invalid_argument("SerialCommunicator::allgatherv: counts must be {mine.size()}, all large enough");
    std::copy(mine.begin(), mine.end(), all.begin());
  }
  [[nodiscard]] Request isend(std::span<const Real>, int, int) {
    throw std::logic_error("SerialCommunicator::isend: a single rank has no peer");
  }
  [[nodiscard]] Request irecv(std::span<Real>, int, int) {
    throw std::logic_error("SerialCommunicator::irecv: a single rank has no peer");
  }
  void wait_all(std::vector<Request>& requests) { requests.clear(); }
  void barrier() {}
};

static_assert(Communicator<SerialCommunicator>);

}  // namespace hilde::parallel
