// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_BAG_OF_FEATURES_INTERNAL_LEVEL_BAND_QUANTIZERS_IMPL_H
#define CGAL_BOF_BAG_OF_FEATURES_INTERNAL_LEVEL_BAND_QUANTIZERS_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Bag_of_features/Level_band_quantizers.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Bag_of_features/Level_band_quantizers.h>
#include <CGAL_bof/Bag_of_features/internal/quantizer_state_io.h>
#include <CGAL_bof/exceptions.h>

#include <algorithm>
#include <cmath>
#include <istream>
#include <ostream>
#include <sstream>
#include <string>

namespace CGAL_bof {

// ---- Level_pyramid_quantizer ----

CGAL_BOF_INLINE Level_pyramid_quantizer::Level_pyramid_quantizer(std::vector<std::size_t> band_counts)
  : m_band_counts(std::move(band_counts))
{
  if(m_band_counts.empty()) throw Invalid_input("level pyramid quantiser", "no resolution");
  for(std::size_t b : m_band_counts)
    if(b == 0) throw Invalid_input("level pyramid quantiser", "a resolution has 0 level bands");
  for(std::size_t i = 0; i < m_band_counts.size(); ++i) m_stack.add(Curve_quantizer(Keyshape_quantizer()));
}

CGAL_BOF_INLINE void Level_pyramid_quantizer::train(const Curve_coordinates& training, const std::vector<int>& levels,
                                                    const Quantizer_training& how)
{
  Keyshape_quantizer words;
  words.train(training, levels, how);
  Stacked_curve_quantizer stack;
  for(std::size_t b : m_band_counts) stack.add(Curve_quantizer(words.with_level_bands(b)));
  stack.calibrate(training, levels, how);
  m_stack = std::move(stack);
}

CGAL_BOF_INLINE void Level_pyramid_quantizer::write(std::ostream& out) const
{
  m_stack.write(out);
}

CGAL_BOF_INLINE void Level_pyramid_quantizer::read(std::istream& in)
{
  Stacked_curve_quantizer stack = m_stack;
  stack.read(in);
  // Every resolution holds the same K words: resolution r has dimension K B_r.
  const std::size_t K = stack.part(0).dimension() / m_band_counts[0];
  for(std::size_t r = 0; r < m_band_counts.size(); ++r)
    if(K == 0 || stack.part(r).dimension() != K * m_band_counts[r])
      throw Invalid_input("level pyramid quantiser", "resolution " + std::to_string(r) + " of the state has " +
                                                         std::to_string(K == 0 ? 0 : stack.part(r).dimension() / K) +
                                                         " bands, the quantiser " + std::to_string(m_band_counts[r]));
  m_stack = std::move(stack);
}

// ---- Per_level_band_quantizer ----

CGAL_BOF_INLINE Per_level_band_quantizer::Per_level_band_quantizer(const Curve_quantizer& part, std::size_t number_of_bands,
                                                                   int number_of_words)
  : m_prototype(part), m_bands(number_of_bands), m_number_of_words(number_of_words)
{
  if(!part) throw Invalid_input("per-band quantiser", "the prototype is an empty quantiser");
  if(number_of_bands == 0) throw Invalid_input("per-band quantiser", "0 bands of levels");
  if(number_of_words < 0) throw Invalid_input("per-band quantiser", "a negative number of words");
}

CGAL_BOF_INLINE std::pair<int, int> Per_level_band_quantizer::level_range(std::size_t v, std::size_t levels) const
{
  // The levels ℓ with ⌊(ℓ − 1) V / L⌋ = v: ℓ − 1 from ⌈v L / V⌉ to ⌈(v + 1) L / V⌉ − 1.
  const std::size_t first = (v * levels + m_bands - 1) / m_bands, next = ((v + 1) * levels + m_bands - 1) / m_bands;
  return {int(first) + 1, int(next)};
}

namespace internal {

// The rows of the curves whose level (clamped to 1 … L) lies in [range.first, range.second], their
// levels renumbered from 1 inside it, and their indices.
struct Band_rows
{
  Row_matrix x;
  std::vector<int> local;
  std::vector<Eigen::Index> rows;
};

inline Band_rows rows_of_band(const Curve_coordinates& coordinates, const std::vector<int>& levels, std::pair<int, int> range,
                              std::size_t L)
{
  Band_rows b;
  for(std::size_t i = 0; i < levels.size(); ++i)
  {
    const int l = std::max(1, std::min(levels[i], int(L)));
    if(l < range.first || l > range.second) continue;
    b.rows.push_back(Eigen::Index(i));
    b.local.push_back(l - range.first + 1);
  }
  b.x.resize(Eigen::Index(b.rows.size()), coordinates.cols());
  for(std::size_t r = 0; r < b.rows.size(); ++r) b.x.row(Eigen::Index(r)) = coordinates.row(b.rows[r]);
  return b;
}

} // namespace internal

CGAL_BOF_INLINE void Per_level_band_quantizer::train(const Curve_coordinates& training, const std::vector<int>& levels,
                                                     const Quantizer_training& how)
{
  const char* what = "per-band quantiser";
  if(levels.size() != std::size_t(training.rows())) throw Invalid_input(what, "one level per training row is needed");
  if(!how.models.empty() && how.models.size() != levels.size()) throw Invalid_input(what, "one model index per training row is needed");
  const std::size_t L = how.histogram.number_of_levels;
  if(m_bands > L) throw Invalid_input(what, std::to_string(m_bands) + " bands of levels for " + std::to_string(L) + " levels");
  std::vector<Curve_quantizer> parts;
  for(std::size_t v = 0; v < m_bands; ++v)
  {
    const auto range = level_range(v, L);
    Quantizer_training sub = how;
    sub.models.clear();
    if(m_number_of_words > 0) sub.number_of_words = m_number_of_words;
    sub.histogram.number_of_levels = std::size_t(range.second - range.first + 1);
    sub.histogram.number_of_level_bands =
        std::min(sub.histogram.number_of_levels, std::max<std::size_t>(1, how.histogram.number_of_level_bands / m_bands));
    const internal::Band_rows band = internal::rows_of_band(training, levels, range, L);
    if(!how.models.empty())
      for(Eigen::Index i : band.rows) sub.models.push_back(how.models[std::size_t(i)]);
    try
    {
      parts.push_back(m_prototype.trained(band.x, band.local, sub));
    }
    catch(const std::exception& e)
    {
      throw Invalid_input(what, "band " + std::to_string(v) + " (levels " + std::to_string(range.first) + "-" +
                                    std::to_string(range.second) + ", " + std::to_string(band.rows.size()) +
                                    " training curves): " + e.what());
    }
  }
  m_levels = L;
  m_parts = std::move(parts);
}

CGAL_BOF_INLINE std::size_t Per_level_band_quantizer::dimension() const
{
  std::size_t n = 0;
  for(const Curve_quantizer& p : m_parts) n += p.dimension();
  return n;
}

CGAL_BOF_INLINE Eigen::VectorXd Per_level_band_quantizer::histogram(const Curve_coordinates& curves, const std::vector<int>& levels) const
{
  const char* what = "per-band quantiser";
  if(levels.size() != std::size_t(curves.rows())) throw Invalid_input(what, "one level per curve is needed");
  if(m_parts.size() != m_bands) throw Invalid_input(what, "not trained");
  Eigen::VectorXd h = Eigen::VectorXd::Zero(Eigen::Index(dimension()));
  Eigen::Index offset = 0;
  for(std::size_t v = 0; v < m_bands; ++v)
  {
    const internal::Band_rows band = internal::rows_of_band(curves, levels, level_range(v, m_levels), m_levels);
    const Eigen::Index d = Eigen::Index(m_parts[v].dimension());
    if(!band.rows.empty())
    {
      const Eigen::VectorXd part = m_parts[v].histogram(band.x, band.local);
      if(part.size() != d)
        throw Invalid_input(what, "band " + std::to_string(v) + " gave " + std::to_string(part.size()) + " values, not " + std::to_string(d));
      h.segment(offset, d) = part;
    }
    offset += d;
  }
  return h;
}

CGAL_BOF_INLINE void Per_level_band_quantizer::write(std::ostream& out) const
{
  internal::put_raw(out, std::uint64_t(m_bands));
  internal::put_raw(out, std::uint64_t(m_levels));
  for(const Curve_quantizer& p : m_parts)
  {
    std::ostringstream s(std::ios::binary);
    p.write(s);
    internal::put_raw_string(out, s.str());
  }
}

CGAL_BOF_INLINE void Per_level_band_quantizer::read(std::istream& in)
{
  const char* what = "per-band quantiser";
  std::uint64_t bands = 0, levels = 0;
  internal::get_raw(in, bands, what);
  internal::get_raw(in, levels, what);
  if(bands != m_bands) throw Invalid_input(what, "the state has " + std::to_string(bands) + " bands, the quantiser " + std::to_string(m_bands));
  if(levels < bands || levels > 4096) throw Invalid_input(what, "inconsistent number of levels (" + std::to_string(levels) + ")");
  std::vector<Curve_quantizer> parts;
  for(std::uint64_t v = 0; v < bands; ++v)
  {
    std::string state;
    internal::get_raw_string(in, state, what);
    std::istringstream s(state, std::ios::binary);
    parts.push_back(m_prototype.read(s));
  }
  m_levels = std::size_t(levels);
  m_parts = std::move(parts);
}

// ---- Level_spread_quantizer ----

CGAL_BOF_INLINE Level_spread_quantizer::Level_spread_quantizer(const Curve_quantizer& inner, double sigma)
  : m_inner(inner), m_sigma(sigma)
{
  if(!inner) throw Invalid_input("level spread quantiser", "the inner quantiser is empty");
  if(!(sigma > 0) || !std::isfinite(sigma)) throw Invalid_input("level spread quantiser", "sigma must be positive and finite");
}

CGAL_BOF_INLINE void Level_spread_quantizer::build_weights(std::size_t bands, std::size_t levels)
{
  const Eigen::Index B = Eigen::Index(bands);
  const double width = double(levels) / double(bands);
  m_levels = levels;
  m_weights.resize(B, B);
  for(Eigen::Index b = 0; b < B; ++b)
  {
    for(Eigen::Index c = 0; c < B; ++c)
    {
      const double d = double(b - c) * width / m_sigma;
      m_weights(b, c) = std::exp(-0.5 * d * d);
    }
    m_weights.row(b) /= m_weights.row(b).sum();
  }
}

CGAL_BOF_INLINE void Level_spread_quantizer::train(const Curve_coordinates& training, const std::vector<int>& levels,
                                                   const Quantizer_training& how)
{
  Curve_quantizer inner = m_inner.trained(training, levels, how);
  const std::size_t B = how.histogram.number_of_level_bands;
  if(B == 0 || inner.dimension() % B != 0)
    throw Invalid_input("level spread quantiser", "the inner dimension " + std::to_string(inner.dimension()) +
                                                      " is not a multiple of the " + std::to_string(B) + " level bands");
  m_inner = std::move(inner);
  build_weights(B, how.histogram.number_of_levels);
}

CGAL_BOF_INLINE Eigen::VectorXd Level_spread_quantizer::histogram(const Curve_coordinates& curves, const std::vector<int>& levels) const
{
  const Eigen::VectorXd h = m_inner.histogram(curves, levels);
  const Eigen::Index B = m_weights.rows();
  if(B == 0 || h.size() % B != 0) throw Invalid_input("level spread quantiser", "not trained, or an inner vector of the wrong length");
  const Eigen::Index P = h.size() / B;
  // h as P × B (column b the block of band b): the spread blocks are its product with w.
  const Eigen::Map<const Eigen::MatrixXd> blocks(h.data(), P, B);
  Eigen::VectorXd out(h.size());
  Eigen::Map<Eigen::MatrixXd>(out.data(), P, B).noalias() = blocks * m_weights;
  return out;
}

CGAL_BOF_INLINE void Level_spread_quantizer::write(std::ostream& out) const
{
  internal::put_raw(out, m_sigma);
  internal::put_raw(out, std::uint64_t(m_weights.rows()));
  internal::put_raw(out, std::uint64_t(m_levels));
  m_inner.write(out);
}

CGAL_BOF_INLINE void Level_spread_quantizer::read(std::istream& in)
{
  const char* what = "level spread quantiser";
  double sigma = 0;
  std::uint64_t bands = 0, levels = 0;
  internal::get_raw(in, sigma, what);
  internal::get_raw(in, bands, what);
  internal::get_raw(in, levels, what);
  if(!(sigma > 0) || !std::isfinite(sigma) || bands < 1 || levels < 1 || bands > 4096 || levels > 4096)
    throw Invalid_input(what, "inconsistent state (sigma, bands or levels)");
  if(sigma != m_sigma)
    throw Invalid_input(what, "the state's sigma (" + std::to_string(sigma) + " levels) is not the quantiser's (" +
                                  std::to_string(m_sigma) + ")");
  Level_spread_quantizer q(m_inner.read(in), sigma);
  if(q.m_inner.dimension() % bands != 0) throw Invalid_input(what, "the inner dimension is not a multiple of the level bands");
  q.build_weights(std::size_t(bands), std::size_t(levels));
  *this = std::move(q);
}

// ---- Level_pair_quantizer ----

CGAL_BOF_INLINE Level_pair_quantizer::Level_pair_quantizer(int number_of_words, std::size_t number_of_level_bands)
  : m_number_of_words(number_of_words), m_bands(number_of_level_bands)
{
  if(number_of_level_bands == 0) throw Invalid_input("level pair quantiser", "0 level bands");
  if(number_of_words < 0) throw Invalid_input("level pair quantiser", "a negative number of words");
}

CGAL_BOF_INLINE void Level_pair_quantizer::train(const Curve_coordinates& training, const std::vector<int>& levels,
                                                 const Quantizer_training& how)
{
  Quantizer_training w = how;
  if(m_number_of_words > 0) w.number_of_words = m_number_of_words;
  w.histogram.number_of_level_bands = 1;
  Keyshape_quantizer words;
  words.train(training, levels, w);
  m_words = words;
}

CGAL_BOF_INLINE Eigen::VectorXd Level_pair_quantizer::histogram(const Curve_coordinates& curves, const std::vector<int>& levels) const
{
  const char* what = "level pair quantiser";
  if(levels.size() != std::size_t(curves.rows())) throw Invalid_input(what, "one level per curve is needed");
  const Keyshape_vocabulary& voc = m_words.words();
  const Bag_of_features_options& o = m_words.histogram_options();
  if(voc.size() == 0) throw Invalid_input(what, "not trained");
  if(curves.cols() != voc.dimension())
    throw Invalid_input(what, "curves of " + std::to_string(curves.cols()) + " coordinates for words of " +
                                  std::to_string(voc.dimension()));
  const Eigen::Index K = Eigen::Index(voc.size()), L = Eigen::Index(o.number_of_levels);
  Eigen::MatrixXd v = Eigen::MatrixXd::Zero(K, L); // column ℓ − 1: the votes of level ℓ
  for(Eigen::Index i = 0; i < curves.rows(); ++i)
  {
    const Eigen::VectorXd d = voc.squared_word_distances(curves.row(i));
    if(!d.allFinite()) throw Invalid_input(what, "a non-finite coordinate of curve " + std::to_string(i));
    const Eigen::Index l = std::max<Eigen::Index>(1, std::min<Eigen::Index>(levels[std::size_t(i)], L)) - 1;
    if(o.soft_assignment)
      v.col(l) += voc.soft_weights(d);
    else
    {
      Eigen::Index k = 0;
      d.minCoeff(&k);
      v(k, l) += 1;
    }
  }
  Bag_of_features_options bands = o;
  bands.number_of_level_bands = m_bands;
  Eigen::VectorXd h = Eigen::VectorXd::Zero(Eigen::Index(dimension()));
  for(Eigen::Index l = 0; l + 1 < L; ++l)
  {
    // Row-major K × K block of the inner level's band: entry (a, b) at a K + b.
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> c(
        h.data() + Eigen::Index(bands.band(int(l) + 1)) * K * K, K, K);
    c.noalias() += v.col(l) * v.col(l + 1).transpose();
  }
  // L1-normalised histograms (bof-paper's): divided by the number of pairs, Σ_ℓ n_ℓ n_{ℓ+1}.
  if(o.normalization == Histogram_normalization::L1)
  {
    const double pairs = h.sum();
    if(pairs > 0) h /= pairs;
  }
  return h;
}

CGAL_BOF_INLINE void Level_pair_quantizer::write(std::ostream& out) const
{
  internal::put_raw(out, std::uint64_t(m_bands));
  m_words.write(out);
}

CGAL_BOF_INLINE void Level_pair_quantizer::read(std::istream& in)
{
  const char* what = "level pair quantiser";
  std::uint64_t bands = 0;
  internal::get_raw(in, bands, what);
  if(bands != m_bands) throw Invalid_input(what, "the state has " + std::to_string(bands) + " bands, the quantiser " + std::to_string(m_bands));
  Keyshape_quantizer words;
  words.read(in);
  if(words.histogram_options().number_of_level_bands != 1) throw Invalid_input(what, "inconsistent state (words with level bands)");
  m_words = words;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_BAG_OF_FEATURES_INTERNAL_LEVEL_BAND_QUANTIZERS_IMPL_H
