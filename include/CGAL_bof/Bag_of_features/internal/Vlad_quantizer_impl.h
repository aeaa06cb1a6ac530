// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_BAG_OF_FEATURES_INTERNAL_VLAD_QUANTIZER_IMPL_H
#define CGAL_BOF_BAG_OF_FEATURES_INTERNAL_VLAD_QUANTIZER_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Bag_of_features/Vlad_quantizer.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Bag_of_features/Vlad_quantizer.h>
#include <CGAL_bof/Bag_of_features/internal/curve_encoding_helpers.h>
#include <CGAL_bof/Bag_of_features/internal/quantizer_state_io.h>
#include <CGAL_bof/exceptions.h>

#include <istream>
#include <ostream>

namespace CGAL_bof {

CGAL_BOF_INLINE Vlad_quantizer::Vlad_quantizer(int number_of_words, std::size_t number_of_level_bands, double power)
  : m_number_of_words(number_of_words), m_power(power), m_bands(internal::level_bands(number_of_level_bands, 25))
{
  if(number_of_words < 1 || number_of_level_bands < 1)
    throw Invalid_input("VLAD quantiser", "the number of words and of level bands must be at least 1");
  if(!(power > 0 && power <= 1)) throw Invalid_input("VLAD quantiser", "the power must be in (0, 1]");
}

CGAL_BOF_INLINE void Vlad_quantizer::train(const Curve_coordinates& training, const std::vector<int>& levels,
                                           const Quantizer_training& how)
{
  internal::check_curve_rows(training, levels, -1, "VLAD quantiser");
  if(training.rows() < m_number_of_words)
    throw Invalid_input("VLAD quantiser", std::to_string(training.rows()) + " training curves for " +
                                              std::to_string(m_number_of_words) + " words");
  m_bands.number_of_levels = how.histogram.number_of_levels;
  m_words = internal::kmeans(internal::Row_matrix(training), m_number_of_words, how.number_of_restarts, how.number_of_iterations,
                             how.seed, how.number_of_threads)
                .centers;
}

CGAL_BOF_INLINE Eigen::VectorXd Vlad_quantizer::histogram(const Curve_coordinates& curves, const std::vector<int>& levels) const
{
  const Eigen::Index d = m_words.cols(), K = m_words.rows();
  internal::check_curve_rows(curves, levels, d, "VLAD quantiser");
  Eigen::VectorXd v = Eigen::VectorXd::Zero(Eigen::Index(dimension()));
  for(Eigen::Index i = 0; i < curves.rows(); ++i)
  {
    const int k = internal::nearest_center(m_words, curves.row(i).data(), d);
    const Eigen::Index offset = (Eigen::Index(m_bands.band(levels[std::size_t(i)])) * K + k) * d;
    v.segment(offset, d) += (curves.row(i) - m_words.row(k)).transpose();
  }
  internal::power_l2_normalize(v, m_power);
  return v;
}

CGAL_BOF_INLINE void Vlad_quantizer::write(std::ostream& out) const
{
  internal::put_raw(out, std::uint64_t(m_number_of_words));
  internal::put_raw(out, std::uint64_t(m_bands.number_of_level_bands));
  internal::put_raw(out, std::uint64_t(m_bands.number_of_levels));
  internal::put_raw(out, m_power);
  internal::put_raw_matrix(out, m_words);
}

CGAL_BOF_INLINE void Vlad_quantizer::read(std::istream& in)
{
  const char* what = "VLAD quantiser";
  std::uint64_t k = 0, bands = 0, levels = 0;
  double power = 0;
  internal::get_raw(in, k, what);
  internal::get_raw(in, bands, what);
  internal::get_raw(in, levels, what);
  internal::get_raw(in, power, what);
  internal::Row_matrix words;
  internal::get_raw_matrix(in, words, what);
  if(k < 1 || k > (1u << 20) || bands < 1 || bands > 4096 || levels < 1 || levels > 4096 || !(power > 0 && power <= 1) ||
     words.rows() != Eigen::Index(k) || words.cols() < 1)
    throw Invalid_input(what, "inconsistent state (words, bands or power)");
  m_number_of_words = int(k);
  m_bands = internal::level_bands(std::size_t(bands), std::size_t(levels));
  m_power = power;
  m_words = std::move(words);
}

} // namespace CGAL_bof

#endif // CGAL_BOF_BAG_OF_FEATURES_INTERNAL_VLAD_QUANTIZER_IMPL_H
