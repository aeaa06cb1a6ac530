// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_RETRIEVAL_INTERNAL_PSB_MATRIX_IMPL_H
#define CGAL_BOF_RETRIEVAL_INTERNAL_PSB_MATRIX_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Retrieval/psb_matrix.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Retrieval/psb_matrix.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE std::uintmax_t file_size_or_throw(const std::string& file)
{
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if(!in) throw Invalid_input(file, "cannot open the distance matrix (missing or unreadable)");
  const std::streamoff end = in.tellg();
  if(end < 0) throw Invalid_input(file, "cannot determine the size of the distance matrix file");
  return static_cast<std::uintmax_t>(end);
}

CGAL_BOF_INLINE void write_psb_bytes(const std::string& file, const std::vector<unsigned char>& bytes)
{
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if(!out) throw Invalid_input(file, "cannot open the file for writing");
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  out.flush();
  if(!out) throw Invalid_input(file, "writing the distance matrix failed (disk full?)");
}

} // namespace internal

CGAL_BOF_INLINE Eigen::MatrixXd read_psb_matrix(const std::string& file, std::size_t number_of_models)
{
  const std::size_t n = number_of_models;
  const std::uintmax_t size = internal::file_size_or_throw(file);
  const std::uintmax_t expected = std::uintmax_t(4) * n * n;
  if(size != expected)
  {
    std::string reason = "has " + std::to_string(size) + " bytes, but a PSB matrix of " + std::to_string(n) +
                         " models has exactly 4 x " + std::to_string(n) + " x " + std::to_string(n) + " = " +
                         std::to_string(expected) + " bytes (float32, no header)";
    if(size % 4 == 0)
    {
      const std::uintmax_t entries = size / 4;
      const std::uintmax_t m = static_cast<std::uintmax_t>(std::llround(std::sqrt(static_cast<double>(entries))));
      if(m * m == entries) reason += "; the file holds a matrix of " + std::to_string(m) + " models: wrong .cla file?";
    }
    else
      reason += "; the size is not a multiple of 4 (truncated or not a float32 matrix)";
    throw Invalid_input(file, reason);
  }
  std::vector<unsigned char> bytes(static_cast<std::size_t>(expected));
  std::ifstream in(file, std::ios::binary);
  if(!in) throw Invalid_input(file, "cannot open the distance matrix (missing or unreadable)");
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if(static_cast<std::uintmax_t>(in.gcount()) != expected) throw Invalid_input(file, "reading the distance matrix failed");
  const bool swap = !internal::host_is_little_endian();
  Eigen::MatrixXd D(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = 0; j < n; ++j)
    {
      unsigned char* p = bytes.data() + 4 * (i * n + j);
      if(swap) internal::swap_bytes_4(p);
      float f;
      std::memcpy(&f, p, 4);
      D(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = static_cast<double>(f);
    }
  return D;
}

CGAL_BOF_INLINE Eigen::MatrixXd read_psb_matrix(const std::string& file)
{
  const std::uintmax_t size = internal::file_size_or_throw(file);
  if(size == 0) throw Invalid_input(file, "the distance matrix file is empty");
  if(size % 4 != 0)
    throw Invalid_input(file, "has " + std::to_string(size) +
                                  " bytes, not a multiple of 4: not a PSB float32 matrix (truncated?)");
  const std::uintmax_t entries = size / 4;
  const std::uintmax_t n = static_cast<std::uintmax_t>(std::llround(std::sqrt(static_cast<double>(entries))));
  if(n * n != entries)
    throw Invalid_input(file, "has " + std::to_string(entries) +
                                  " float32 entries, which is not N x N for any N: not a PSB distance matrix");
  return read_psb_matrix(file, static_cast<std::size_t>(n));
}

} // namespace CGAL_bof

#endif // CGAL_BOF_RETRIEVAL_INTERNAL_PSB_MATRIX_IMPL_H
