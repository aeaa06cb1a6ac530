// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INDEX_MPI_COMMUNICATOR_H
#define CGAL_BOF_INDEX_MPI_COMMUNICATOR_H

/// \file Mpi_communicator.h
/// The MPI model of `IndexCommunicator` (`Single_process_communicator.h`): the processes of a
/// `boost::mpi::communicator` (Open MPI through Boost.MPI; Debian `libboost-mpi-dev`), so that
/// `mpirun -n N program` runs `build_shape_index()` on N ranks. Needs Boost.MPI at build time
/// (the CMake target `CGAL_bof::MPI_support` when `CGAL_BOF_HAS_MPI`); nothing else of the
/// library does.
///
/// Byte strings go as raw `MPI_BYTE` messages, their length first, in pieces of at most 2³⁰
/// bytes (MPI counts are `int`). A rank that waits (for rank 0's training, for the others'
/// shares) sleeps between tests of its non-blocking request instead of spinning in a blocking
/// call, as Open MPI's blocking calls do: on a machine with fewer cores than ranks times threads,
/// a spinning rank would take a core from the ones that work.

#include <boost/mpi/communicator.hpp>
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofIndex
/// The processes of an MPI communicator (see the file documentation).
class Mpi_communicator
{
public:
  /// The processes of `comm` (by default every process of the run).
  explicit Mpi_communicator(const boost::mpi::communicator& comm = boost::mpi::communicator()) : m_comm(comm) {}

  /// This process's rank.
  std::size_t rank() const { return static_cast<std::size_t>(m_comm.rank()); }
  /// The number of processes.
  std::size_t size() const { return static_cast<std::size_t>(m_comm.size()); }

  /// Rank 0 receives every rank's `bytes` in rank order (its own moved from); the others an
  /// empty vector.
  std::vector<std::string> gather(std::string& bytes) const
  {
    std::vector<std::string> out;
    const int me = m_comm.rank();
    if(me != 0)
    {
      send(bytes, 0);
      return out;
    }
    out.resize(std::size_t(m_comm.size()));
    out[0] = std::move(bytes);
    for(int r = 1; r < m_comm.size(); ++r) receive(out[std::size_t(r)], r);
    return out;
  }

  /// Every rank's `bytes` receives rank 0's.
  void broadcast(std::string& bytes) const
  {
    std::uint64_t n = bytes.size();
    MPI_Request request;
    MPI_Ibcast(&n, 1, MPI_UINT64_T, 0, MPI_Comm(m_comm), &request);
    wait(request);
    if(m_comm.rank() != 0) bytes.assign(static_cast<std::size_t>(n), '\0');
    for(std::uint64_t at = 0; at < n; at += piece)
    {
      MPI_Ibcast(&bytes[static_cast<std::size_t>(at)], int(std::min<std::uint64_t>(piece, n - at)), MPI_BYTE, 0, MPI_Comm(m_comm), &request);
      wait(request);
    }
  }

  /// Returns when every rank has called it (sleeping meanwhile, see the file documentation):
  /// e.g. before `MPI_Finalize()`, while rank 0 writes the index.
  void barrier() const
  {
    MPI_Request request;
    MPI_Ibarrier(MPI_Comm(m_comm), &request);
    wait(request);
  }

  /// The communicator.
  const boost::mpi::communicator& communicator() const { return m_comm; }

private:
  static constexpr std::uint64_t piece = std::uint64_t(1) << 30;
  static constexpr int tag = 7411;

  // Completes `request`, sleeping between tests (1 ms at first, up to 20 ms).
  static void wait(MPI_Request& request)
  {
    int done = 0;
    for(int pause = 1;; pause = std::min(2 * pause, 20))
    {
      MPI_Test(&request, &done, MPI_STATUS_IGNORE);
      if(done) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(pause));
    }
  }

  void send(const std::string& bytes, int to) const
  {
    std::uint64_t n = bytes.size();
    MPI_Request request;
    MPI_Isend(&n, 1, MPI_UINT64_T, to, tag, MPI_Comm(m_comm), &request);
    wait(request);
    for(std::uint64_t at = 0; at < n; at += piece)
    {
      MPI_Isend(const_cast<char*>(bytes.data() + at), int(std::min<std::uint64_t>(piece, n - at)), MPI_BYTE, to, tag, MPI_Comm(m_comm),
                &request);
      wait(request);
    }
  }
  void receive(std::string& bytes, int from) const
  {
    std::uint64_t n = 0;
    MPI_Request request;
    MPI_Irecv(&n, 1, MPI_UINT64_T, from, tag, MPI_Comm(m_comm), &request);
    wait(request);
    bytes.assign(static_cast<std::size_t>(n), '\0');
    for(std::uint64_t at = 0; at < n; at += piece)
    {
      MPI_Irecv(&bytes[static_cast<std::size_t>(at)], int(std::min<std::uint64_t>(piece, n - at)), MPI_BYTE, from, tag, MPI_Comm(m_comm),
                &request);
      wait(request);
    }
  }

  boost::mpi::communicator m_comm;
};

} // namespace CGAL_bof

#endif // CGAL_BOF_INDEX_MPI_COMMUNICATOR_H
