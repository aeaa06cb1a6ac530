// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INDEX_SINGLE_PROCESS_COMMUNICATOR_H
#define CGAL_BOF_INDEX_SINGLE_PROCESS_COMMUNICATOR_H

/// \file Single_process_communicator.h
/// The default model of the `IndexCommunicator` concept of `build_shape_index()`: one process,
/// which is rank 0 of 1.
///
/// An `IndexCommunicator` is what `build_shape_index()` needs of a group of processes that run it
/// together (the model for MPI is `Mpi_communicator`), every call made by every process in the
/// same order (collective):
/// | expression | meaning |
/// |---|---|
/// | `c.rank()`, `c.size()` | this process's rank and the number of processes (`std::size_t`) |
/// | `c.gather(bytes)` | rank 0 receives every rank's `std::string`, in rank order (`std::vector<std::string>`); the others an empty vector |
/// | `c.broadcast(bytes)` | every rank's `std::string&` receives rank 0's |
/// Byte strings may exceed 2³¹ bytes.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofIndex
/// One process (see the file documentation).
class Single_process_communicator
{
public:
  /// 0.
  std::size_t rank() const { return 0; }
  /// 1.
  std::size_t size() const { return 1; }
  /// `{bytes}` (moved from).
  std::vector<std::string> gather(std::string& bytes) const
  {
    std::vector<std::string> out;
    out.push_back(std::move(bytes));
    return out;
  }
  /// Nothing to do.
  void broadcast(std::string&) const {}
};

} // namespace CGAL_bof

#endif // CGAL_BOF_INDEX_SINGLE_PROCESS_COMMUNICATOR_H
