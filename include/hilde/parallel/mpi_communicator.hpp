// MPI model of parallel::Communicator (parallel/communicator.hpp) over MPI_COMM_WORLD or a given
// communicator, and MpiSession, the RAII MPI_Init/MPI_Finalize of drivers and tests. This is the
// only hilde header that includes <mpi.h>; link the opt-in target hilde::mpi (MPI::MPI_CXX,
// HILDE_USE_MPI) to use it. MPI is called from one thread only (the solvers call it outside their
// OpenMP regions), so MpiSession asks for MPI_THREAD_FUNNELED. See docs/parallel.md.
#pragma once

#include <mpi.h>

#include <climits>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "hilde/core/types.hpp"
#include "hilde/parallel/communicator.hpp"

namespace hilde::parallel {

namespace detail {
/// Throws std::runtime_error naming the call when an MPI call fails (only reached when the
/// communicator's error handler returns errors instead of aborting, which is MPI's default).
inline void mpi_check(int rc, const char* call) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int len = 0;
  MPI_Error_string(rc, text, &len);
  throw std::runtime_error(std::string(call) + " failed: " + std::string(text, static_cast<std::size_t>(len)));
}
inline int mpi_count(std::size_t n, const char* call) {
  if (n > static_cast<std::size_t>(INT_MAX))
    throw std::length_error(std::string(call) + ": more than INT_MAX values in one message");
  return static_cast<int>(n);
}
}  // namespace detail

/// MPI_Init_thread on construction (MPI_THREAD_FUNNELED) unless MPI is initialised already, and
/// MPI_Finalize on destruction if this session initialised it. One per process, in main().
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv) {
    int initialised = 0;
    detail::mpi_check(MPI_Initialized(&initialised), "MPI_Initialized");
    if (initialised) {
      detail::mpi_check(MPI_Query_thread(&m_thread_level), "MPI_Query_thread");
      return;
    }
    detail::mpi_check(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &m_thread_level), "MPI_Init_thread");
    m_owner = true;
  }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  ~MpiSession() {
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (m_owner && !finalised) MPI_Finalize();
  }
  /// The thread support MPI provides (MPI_THREAD_SINGLE ... MPI_THREAD_MULTIPLE).
  [[nodiscard]] int thread_level() const { return m_thread_level; }

 private:
  bool m_owner = false;
  int m_thread_level = MPI_THREAD_SINGLE;
};

/// Communicator over an MPI communicator (not duplicated, not freed: the caller keeps it alive).
/// Reals travel as MPI_DOUBLE, so values arrive bit for bit.
class MpiCommunicator {
 public:
  using Request = MPI_Request;
  static_assert(std::is_same_v<Real, double>, "MpiCommunicator sends Real as MPI_DOUBLE");

  MpiCommunicator() : MpiCommunicator(MPI_COMM_WORLD) {}
  explicit MpiCommunicator(MPI_Comm comm) : m_comm(comm) {
    detail::mpi_check(MPI_Comm_rank(m_comm, &m_rank), "MPI_Comm_rank");
    detail::mpi_check(MPI_Comm_size(m_comm, &m_size), "MPI_Comm_size");
    void* attr = nullptr;
    int flag = 0;
    detail::mpi_check(MPI_Comm_get_attr(m_comm, MPI_TAG_UB, &attr, &flag), "MPI_Comm_get_attr");
    m_max_tag = flag ? *static_cast<int*>(attr) : 32767;  // 32767 is the least MPI guarantees
  }

  [[nodiscard]] int rank() const { return m_rank; }
  [[nodiscard]] int size() const { return m_size; }
  [[nodiscard]] int max_tag() const { return m_max_tag; }
  [[nodiscard]] MPI_Comm native() const { return m_comm; }

  void allreduce_sum(std::span<Real> x) { allreduce(x, MPI_SUM); }
  void allreduce_max(std::span<Real> x) { allreduce(x, MPI_MAX); }
  [[nodiscard]] Real allreduce_sum(Real x) {
    allreduce(std::span<Real>(&x, 1), MPI_SUM);
    return x;
  }
  [[nodiscard]] Real allreduce_max(Real x) {
    allreduce(std::span<Real>(&x, 1), MPI_MAX);
    return x;
  }

  void allgatherv(std::span<const Real> mine, std::span<Real> all, std::span<const int> counts) {
    if (counts.size() != static_cast<std::size_t>(m_size))
      throw std::invalid_argument("MpiCommunicator::allgatherv: one count per rank needed");
    std::vector<int> displ(counts.size());
    std::size_t total = 0;
    for (std::size_t r = 0; r < counts.size(); ++r) {
      displ[r] = detail::mpi_count(total, "MPI_Allgatherv");
      total += static_cast<std::size_t>(counts[r]);
    }
    if (static_cast<std::size_t>(counts[static_cast<std::size_t>(m_rank)]) != mine.size() || all.size() < total)
      throw std::invalid_argument("MpiCommunicator::allgatherv: counts disagree with the buffer sizes");
    detail::mpi_check(MPI_Allgatherv(mine.data(), detail::mpi_count(mine.size(), "MPI_Allgatherv"), MPI_DOUBLE,
                                     all.data(), counts.data(), displ.data(), MPI_DOUBLE, m_comm),
                      "MPI_Allgatherv");
  }

  [[nodiscard]] Request isend(std::span<const Real> x, int dest, int tag) {
    Request r = MPI_REQUEST_NULL;
    detail::mpi_check(MPI_Isend(x.data(), detail::mpi_count(x.size(), "MPI_Isend"), MPI_DOUBLE, dest, tag, m_comm, &r),
                      "MPI_Isend");
    return r;
  }
  [[nodiscard]] Request irecv(std::span<Real> x, int source, int tag) {
    Request r = MPI_REQUEST_NULL;
    detail::mpi_check(
        MPI_Irecv(x.data(), detail::mpi_count(x.size(), "MPI_Irecv"), MPI_DOUBLE, source, tag, m_comm, &r),
        "MPI_Irecv");
    return r;
  }
  /// Completes every request and empties the list.
  void wait_all(std::vector<Request>& requests) {
    if (!requests.empty())
      detail::mpi_check(MPI_Waitall(detail::mpi_count(requests.size(), "MPI_Waitall"), requests.data(),
                                    MPI_STATUSES_IGNORE),
                        "MPI_Waitall");
    requests.clear();
  }
  void barrier() { detail::mpi_check(MPI_Barrier(m_comm), "MPI_Barrier"); }

 private:
  void allreduce(std::span<Real> x, MPI_Op op) {
    if (x.empty()) return;
    detail::mpi_check(
        MPI_Allreduce(MPI_IN_PLACE, x.data(), detail::mpi_count(x.size(), "MPI_Allreduce"), MPI_DOUBLE, op, m_comm),
        "MPI_Allreduce");
  }

  MPI_Comm m_comm;
  int m_rank = 0;
  int m_size = 1;
  int m_max_tag = 32767;
};

static_assert(Communicator<MpiCommunicator>);

}  // namespace hilde::parallel
