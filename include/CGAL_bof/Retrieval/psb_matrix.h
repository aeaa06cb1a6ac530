// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_RETRIEVAL_PSB_MATRIX_H
#define CGAL_BOF_RETRIEVAL_PSB_MATRIX_H

/// \file psb_matrix.h
/// The binary distance-matrix format of the Princeton Shape Benchmark tools (`psbTable`,
/// `psbPlot`), so that they can re-score a matrix computed by CGAL_bof.
///
/// Format: N × N IEEE-754 float32 values, row-major (row i = the dissimilarities of every model
/// to query i), little-endian (the byte order of the x86 machines the PSB tools run on; converted
/// on big-endian hosts), no header: the file has exactly 4·N² bytes, N being given by the `.cla`
/// file that goes with it.
///
/// **Order of rows and columns.** psbTable and psbPlot number the models *in the order in which
/// they appear in the `.cla` file, class by class* (the first class's models, in the order listed,
/// then the second class's, ...), **not** by model id. Row and column i of the matrix must therefore
/// be the i-th model listed in the `.cla` file. `Dataset::models` (read_dataset.h) is in that order:
/// compute the matrix over the models in that order and write it as it is.

#include <CGAL_bof/config.h>
#include <CGAL_bof/exceptions.h>

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_bof {

/// \cond SKIP_IN_MANUAL
namespace internal {

inline bool host_is_little_endian()
{
  const std::uint32_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

inline void swap_bytes_4(unsigned char* p)
{
  std::swap(p[0], p[3]);
  std::swap(p[1], p[2]);
}

CGAL_BOF_INLINE std::uintmax_t file_size_or_throw(const std::string& file);

// Writes the bytes of a matrix (`write_psb_matrix()`) to `file`.
CGAL_BOF_INLINE void write_psb_bytes(const std::string& file, const std::vector<unsigned char>& bytes);

} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofRetrieval
/// Writes `distance_matrix` (N × N) to `file` in the PSB binary format: float32, row-major,
/// little-endian. **Rows and columns must be in the order of the models in the `.cla` file, class
/// by class** (the order psbTable and psbPlot assume; `Dataset::models` is in that order) — see
/// the file documentation. Values are rounded to float32.
///
/// \tparam Matrix an Eigen dense matrix or expression (`rows()`, `cols()`, `m(i, j)`)
/// \throws Invalid_input if the matrix is not square, has a NaN entry (psbTable cannot rank it)
///         or an entry beyond the float32 range (infinite included), or the file cannot be
///         written; nothing is written then
template <class Matrix>
void write_psb_matrix(const std::string& file, const Matrix& distance_matrix)
{
  const std::size_t n = static_cast<std::size_t>(distance_matrix.rows());
  if(static_cast<std::size_t>(distance_matrix.cols()) != n)
    throw Invalid_input(file, "cannot write a " + std::to_string(n) + " x " + std::to_string(distance_matrix.cols()) +
                                  " matrix in the PSB format, which needs a square matrix");
  std::vector<unsigned char> bytes(4 * n * n);
  const bool swap = !internal::host_is_little_endian();
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = 0; j < n; ++j)
    {
      const double v = static_cast<double>(distance_matrix(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
      if(std::isnan(v))
        throw Invalid_input(file, "entry (" + std::to_string(i) + ", " + std::to_string(j) +
                                      ") of the distance matrix is NaN; psbTable cannot rank it");
      if(!(std::abs(v) <= double(std::numeric_limits<float>::max())))
        throw Invalid_input(file, "entry (" + std::to_string(i) + ", " + std::to_string(j) + ") of the distance matrix (" +
                                      std::to_string(v) + ") does not fit the float32 entries of the PSB format");
      const float f = static_cast<float>(v);
      unsigned char* p = bytes.data() + 4 * (i * n + j);
      std::memcpy(p, &f, 4);
      if(swap) internal::swap_bytes_4(p);
    }
  internal::write_psb_bytes(file, bytes);
}

/// \ingroup PkgCGAL_bofRetrieval
/// Reads an N × N PSB binary distance matrix (float32, row-major, little-endian; rows and columns
/// in `.cla` order). Every entry of the result is exactly the float32 value of the file.
///
/// \param file the matrix file
/// \param number_of_models N, the number of models of the `.cla` file that goes with the matrix
/// \throws Invalid_input if the file cannot be read or its size is not exactly 4·N² bytes (the
///         message gives both sizes)
CGAL_BOF_INLINE Eigen::MatrixXd read_psb_matrix(const std::string& file, std::size_t number_of_models);

/// \ingroup PkgCGAL_bofRetrieval
/// Reads a PSB binary distance matrix whose number of models N is inferred from the file size
/// (4·N² bytes).
/// \throws Invalid_input if the file cannot be read or its size is not 4·N² bytes for some N ≥ 1
CGAL_BOF_INLINE Eigen::MatrixXd read_psb_matrix(const std::string& file);

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Retrieval/internal/psb_matrix_impl.h>
#endif

#endif // CGAL_BOF_RETRIEVAL_PSB_MATRIX_H
