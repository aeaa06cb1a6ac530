// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_BAG_OF_FEATURES_INTERNAL_STACKED_CURVE_QUANTIZER_IMPL_H
#define CGAL_BOF_BAG_OF_FEATURES_INTERNAL_STACKED_CURVE_QUANTIZER_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Bag_of_features/Stacked_curve_quantizer.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Bag_of_features/Stacked_curve_quantizer.h>
#include <CGAL_bof/Bag_of_features/internal/quantizer_state_io.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/median_off_diagonal.h>
#include <CGAL_bof/internal/parallel_for.h>

#include <cmath>
#include <istream>
#include <map>
#include <ostream>
#include <sstream>

namespace CGAL_bof {

CGAL_BOF_INLINE Stacked_curve_quantizer& Stacked_curve_quantizer::add(const Curve_quantizer& part, double weight)
{
  if(!part) throw Invalid_input("stacked quantiser", "a part is an empty quantiser");
  if(!(weight > 0) || !std::isfinite(weight)) throw Invalid_input("stacked quantiser", "a part's weight must be positive and finite");
  m_parts.push_back(Part{part, weight, weight});
  return *this;
}

namespace internal {

inline void check_stacked_training(const Curve_coordinates& training, const std::vector<int>& levels, const Quantizer_training& how)
{
  if(levels.size() != std::size_t(training.rows())) throw Invalid_input("stacked quantiser", "one level per training row is needed");
  if(!how.models.empty() && how.models.size() != std::size_t(training.rows()))
    throw Invalid_input("stacked quantiser", "one model index per training row is needed");
}

} // namespace internal

CGAL_BOF_INLINE void Stacked_curve_quantizer::train(const Curve_coordinates& training, const std::vector<int>& levels,
                                                    const Quantizer_training& how)
{
  if(m_parts.empty()) throw Invalid_input("stacked quantiser", "no part to train");
  internal::check_stacked_training(training, levels, how);
  // Trained into a copy: on an exception the quantiser is left as it was.
  Stacked_curve_quantizer trained = *this;
  for(Part& p : trained.m_parts) p.quantizer = p.quantizer.trained(training, levels, how);
  trained.calibrate(training, levels, how);
  *this = std::move(trained);
}

CGAL_BOF_INLINE void Stacked_curve_quantizer::calibrate(const Curve_coordinates& training, const std::vector<int>& levels,
                                                        const Quantizer_training& how)
{
  if(m_parts.empty()) throw Invalid_input("stacked quantiser", "no part to calibrate");
  internal::check_stacked_training(training, levels, how);
  // The rows and levels of each training model (gathered once for every part's median).
  std::map<std::size_t, std::vector<Eigen::Index>> rows_of;
  for(std::size_t i = 0; i < how.models.size(); ++i) rows_of[how.models[i]].push_back(Eigen::Index(i));
  std::vector<internal::Row_matrix> model_rows;
  std::vector<std::vector<int>> model_levels;
  for(const auto& m : rows_of)
  {
    model_rows.emplace_back(Eigen::Index(m.second.size()), training.cols());
    model_levels.emplace_back();
    for(std::size_t r = 0; r < m.second.size(); ++r)
    {
      model_rows.back().row(Eigen::Index(r)) = training.row(m.second[r]);
      model_levels.back().push_back(levels[std::size_t(m.second[r])]);
    }
  }
  std::vector<double> scales;
  for(const Part& p : m_parts)
  {
    scales.push_back(p.weight);
    if(model_rows.size() < 2) continue;
    std::vector<Eigen::VectorXd> h(model_rows.size());
    internal::parallel_for(model_rows.size(), how.number_of_threads,
                           [&](std::size_t m) { h[m] = p.quantizer.histogram(model_rows[m], model_levels[m]); });
    scales.back() = p.weight / internal::median_pairwise_l1_distance(h);
  }
  for(std::size_t i = 0; i < m_parts.size(); ++i) m_parts[i].scale = scales[i];
}

CGAL_BOF_INLINE std::size_t Stacked_curve_quantizer::dimension() const
{
  std::size_t n = 0;
  for(const Part& p : m_parts) n += p.quantizer.dimension();
  return n;
}

CGAL_BOF_INLINE Eigen::VectorXd Stacked_curve_quantizer::histogram(const Curve_coordinates& curves, const std::vector<int>& levels) const
{
  Eigen::VectorXd v(static_cast<Eigen::Index>(dimension()));
  Eigen::Index offset = 0;
  for(const Part& p : m_parts)
  {
    const Eigen::VectorXd h = p.quantizer.histogram(curves, levels);
    if(std::size_t(h.size()) != p.quantizer.dimension())
      throw Invalid_input("stacked quantiser", "a part gave " + std::to_string(h.size()) + " values, not its dimension " +
                                                   std::to_string(p.quantizer.dimension()));
    v.segment(offset, h.size()) = p.scale * h;
    offset += h.size();
  }
  return v;
}

CGAL_BOF_INLINE void Stacked_curve_quantizer::write(std::ostream& out) const
{
  internal::put_raw(out, std::uint64_t(m_parts.size()));
  for(const Part& p : m_parts)
  {
    internal::put_raw(out, p.weight);
    internal::put_raw(out, p.scale);
    std::ostringstream s(std::ios::binary);
    p.quantizer.write(s);
    internal::put_raw_string(out, s.str());
  }
}

CGAL_BOF_INLINE void Stacked_curve_quantizer::read(std::istream& in)
{
  const char* what = "stacked quantiser";
  std::uint64_t n = 0;
  internal::get_raw(in, n, what);
  if(n != m_parts.size())
    throw Invalid_input(what, "the state has " + std::to_string(n) + " parts, the quantiser " + std::to_string(m_parts.size()));
  std::vector<Part> parts = m_parts;
  for(Part& p : parts)
  {
    internal::get_raw(in, p.weight, what);
    internal::get_raw(in, p.scale, what);
    if(!(p.weight > 0) || !std::isfinite(p.weight) || !(p.scale > 0) || !std::isfinite(p.scale))
      throw Invalid_input(what, "a part's weight or scale is not positive and finite");
    std::string state;
    internal::get_raw_string(in, state, what);
    std::istringstream s(state, std::ios::binary);
    p.quantizer = p.quantizer.read(s);
  }
  m_parts = std::move(parts);
}

} // namespace CGAL_bof

#endif // CGAL_BOF_BAG_OF_FEATURES_INTERNAL_STACKED_CURVE_QUANTIZER_IMPL_H
