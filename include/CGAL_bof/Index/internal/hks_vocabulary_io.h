// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// An Hks_vocabulary in the byte strings of internal/binary_io.h (the trained state of hks-bof and
// the HKS half of bof): the times, the words, the bandwidth, the assignment flag.
#ifndef CGAL_BOF_INDEX_INTERNAL_HKS_VOCABULARY_IO_H
#define CGAL_BOF_INDEX_INTERNAL_HKS_VOCABULARY_IO_H

#include <CGAL_bof/Baselines/hks_bag_of_features.h>
#include <CGAL_bof/Index/internal/matrix_io.h>

#include <cmath>
#include <cstdint>
#include <string>

namespace CGAL_bof {
namespace internal {

inline void put_hks_vocabulary(Byte_writer& w, const Hks_vocabulary& v)
{
  w.put_vector(v.times);
  put_matrix(w, v.words);
  w.put(v.sigma);
  w.put(std::uint8_t(v.soft));
}

// Reads a vocabulary; `empty_ok`: no word at all is accepted (bof without fusion).
inline bool get_hks_vocabulary(Byte_reader& r, Hks_vocabulary& v, bool empty_ok, std::string& why)
{
  if(!r.get_vector(v.times)) return (why = "HKS times: truncated"), false;
  if(!get_matrix(r, v.words, "HKS words", why) || !get_finite(r, v.sigma, "HKS bandwidth", why)) return false;
  std::uint8_t soft = 0;
  if(!r.get(soft) || soft > 1) return (why = "HKS assignment flag: truncated or not 0/1"), false;
  v.soft = soft != 0;
  if(empty_ok && v.words.size() == 0 && v.times.empty()) return true;
  if(v.words.rows() < 1 || std::size_t(v.words.cols()) != v.times.size())
    return (why = "the HKS vocabulary's dimensions do not agree"), false;
  for(double t : v.times)
    if(!(t > 0) || !std::isfinite(t)) return (why = "an HKS time is not a positive number"), false;
  return true;
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_INDEX_INTERNAL_HKS_VOCABULARY_IO_H
