// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_BAG_OF_FEATURES_INTERNAL_QUANTIZER_STATE_IO_H
#define CGAL_BOF_BAG_OF_FEATURES_INTERNAL_QUANTIZER_STATE_IO_H

// The binary state of the library's quantisers (CurveQuantizer::write/read): raw little-endian
// values (the library runs on little-endian hosts; the index file checks it), matrices as rows,
// columns and values, strings as length and bytes. Every read names the quantiser and throws
// Invalid_input on a short stream or an implausible size.

#include <CGAL_bof/exceptions.h>

#include <Eigen/Core>

#include <cstdint>
#include <istream>
#include <ostream>
#include <string>

namespace CGAL_bof {
namespace internal {

template <class T>
void put_raw(std::ostream& out, const T& v)
{
  out.write(reinterpret_cast<const char*>(&v), sizeof(T));
}

template <class T>
void get_raw(std::istream& in, T& v, const char* what)
{
  if(!in.read(reinterpret_cast<char*>(&v), sizeof(T))) throw Invalid_input(what, "truncated state");
}

template <class Matrix>
void put_raw_matrix(std::ostream& out, const Matrix& m)
{
  put_raw(out, std::uint64_t(m.rows()));
  put_raw(out, std::uint64_t(m.cols()));
  for(Eigen::Index i = 0; i < m.rows(); ++i)
    for(Eigen::Index j = 0; j < m.cols(); ++j) put_raw(out, double(m(i, j)));
}

// Reads what put_raw_matrix() wrote; at most 2^26 values, all finite.
template <class Matrix>
void get_raw_matrix(std::istream& in, Matrix& m, const char* what)
{
  std::uint64_t r = 0, c = 0;
  get_raw(in, r, what);
  get_raw(in, c, what);
  if(r > (std::uint64_t(1) << 26) || c > (std::uint64_t(1) << 26) || r * c > (std::uint64_t(1) << 26))
    throw Invalid_input(what, "implausible matrix size (" + std::to_string(r) + " x " + std::to_string(c) + ")");
  m.resize(Eigen::Index(r), Eigen::Index(c));
  for(Eigen::Index i = 0; i < m.rows(); ++i)
    for(Eigen::Index j = 0; j < m.cols(); ++j)
    {
      double x = 0;
      get_raw(in, x, what);
      m(i, j) = x;
    }
  if(!m.allFinite()) throw Invalid_input(what, "a non-finite value in its state");
}

inline void put_raw_string(std::ostream& out, const std::string& s)
{
  put_raw(out, std::uint64_t(s.size()));
  out.write(s.data(), std::streamsize(s.size()));
}

inline void get_raw_string(std::istream& in, std::string& s, const char* what)
{
  std::uint64_t n = 0;
  get_raw(in, n, what);
  if(n > (std::uint64_t(1) << 32)) throw Invalid_input(what, "implausible state size");
  s.resize(std::size_t(n));
  if(n && !in.read(&s[0], std::streamsize(n))) throw Invalid_input(what, "truncated state");
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_BAG_OF_FEATURES_INTERNAL_QUANTIZER_STATE_IO_H
