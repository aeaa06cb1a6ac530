// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Eigen matrices in the byte strings of internal/binary_io.h: rows (u64), columns (u64), then the
// doubles in the matrix's storage order. The reader checks the size against the bytes that remain
// before it allocates, and that every value is finite.
#ifndef CGAL_BOF_INDEX_INTERNAL_MATRIX_IO_H
#define CGAL_BOF_INDEX_INTERNAL_MATRIX_IO_H

#include <CGAL_bof/internal/binary_io.h>

#include <Eigen/Core>

#include <cstdint>
#include <string>

namespace CGAL_bof {
namespace internal {

template <class Matrix>
void put_matrix(Byte_writer& w, const Matrix& m)
{
  w.put(std::uint64_t(m.rows()));
  w.put(std::uint64_t(m.cols()));
  w.put_bytes(m.data(), static_cast<std::size_t>(m.size()) * sizeof(double));
}

// Reads a matrix; fixed dimensions of `Matrix` must match. False (and `why`) on bad data.
template <class Matrix>
bool get_matrix(Byte_reader& r, Matrix& m, const char* what, std::string& why)
{
  std::uint64_t rows = 0, cols = 0;
  if(!r.get(rows) || !r.get(cols)) return (why = std::string(what) + ": truncated"), false;
  if((Matrix::RowsAtCompileTime != Eigen::Dynamic && rows != std::uint64_t(Matrix::RowsAtCompileTime)) ||
     (Matrix::ColsAtCompileTime != Eigen::Dynamic && cols != std::uint64_t(Matrix::ColsAtCompileTime)))
    return (why = std::string(what) + ": wrong dimensions"), false;
  // an empty matrix of 2^40 rows holds no value but Eigen would still walk its rows
  if((rows == 0 || cols == 0) && (rows > (1u << 20) || cols > (1u << 20)))
    return (why = std::string(what) + ": impossible dimensions " + std::to_string(rows) + " x " + std::to_string(cols)), false;
  if(cols != 0 && rows > r.remaining() / sizeof(double) / cols)
    return (why = std::string(what) + ": " + std::to_string(rows) + " x " + std::to_string(cols) +
                  " values announced, more than the rest of the file holds"),
           false;
  m.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  if(!r.get_bytes(m.data(), static_cast<std::size_t>(m.size()) * sizeof(double)))
    return (why = std::string(what) + ": truncated"), false;
  if(m.size() != 0 && !m.allFinite()) return (why = std::string(what) + ": a value is not finite"), false;
  return true;
}

// A finite double.
inline bool get_finite(Byte_reader& r, double& x, const char* what, std::string& why)
{
  if(!r.get(x)) return (why = std::string(what) + ": truncated"), false;
  if(!std::isfinite(x)) return (why = std::string(what) + ": not finite"), false;
  return true;
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_INDEX_INTERNAL_MATRIX_IO_H
