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
/// bytes (MPI counts are `int`).

#include <boost/mpi/communicator.hpp>
#include <mpi.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofIndex
/// The processes of an MPI communicator (see the file documentation).
class Mpi_communicator
{
public:
  /// The processes of `comm` (by default every process of the run).
  explicit Mpi_communicator(const boost::mpi::communicator& comm = boost::mpi::communicator()) : m_comm(comm) {}

  std::size_t rank() const { return static_cast<std::size_t>(m_comm.rank()); }
  std::size_t size() const { return static_cast<std::size_t>(m_comm.size()); }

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

  void broadcast(std::string& bytes) const
  {
    std::uint64_t n = bytes.size();
    MPI_Bcast(&n, 1, MPI_UINT64_T, 0, MPI_Comm(m_comm));
    if(m_comm.rank() != 0) bytes.assign(static_cast<std::size_t>(n), '\0');
    for(std::uint64_t at = 0; at < n; at += piece)
      MPI_Bcast(&bytes[static_cast<std::size_t>(at)], int(std::min<std::uint64_t>(piece, n - at)), MPI_BYTE, 0, MPI_Comm(m_comm));
  }

  /// The communicator.
  const boost::mpi::communicator& communicator() const { return m_comm; }

private:
  static constexpr std::uint64_t piece = std::uint64_t(1) << 30;
  static constexpr int tag = 7411;

  void send(const std::string& bytes, int to) const
  {
    std::uint64_t n = bytes.size();
    MPI_Send(&n, 1, MPI_UINT64_T, to, tag, MPI_Comm(m_comm));
    for(std::uint64_t at = 0; at < n; at += piece)
      MPI_Send(const_cast<char*>(bytes.data() + at), int(std::min<std::uint64_t>(piece, n - at)), MPI_BYTE, to, tag, MPI_Comm(m_comm));
  }
  void receive(std::string& bytes, int from) const
  {
    std::uint64_t n = 0;
    MPI_Recv(&n, 1, MPI_UINT64_T, from, tag, MPI_Comm(m_comm), MPI_STATUS_IGNORE);
    bytes.assign(static_cast<std::size_t>(n), '\0');
    for(std::uint64_t at = 0; at < n; at += piece)
      MPI_Recv(&bytes[static_cast<std::size_t>(at)], int(std::min<std::uint64_t>(piece, n - at)), MPI_BYTE, from, tag, MPI_Comm(m_comm),
               MPI_STATUS_IGNORE);
  }

  boost::mpi::communicator m_comm;
};

} // namespace CGAL_bof

#endif // CGAL_BOF_INDEX_MPI_COMMUNICATOR_H
