// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The definitions of Hks_bof_encoder (Index/Hks_bof_encoder.h).
#ifndef CGAL_BOF_INDEX_INTERNAL_HKS_BOF_ENCODER_IMPL_H
#define CGAL_BOF_INDEX_INTERNAL_HKS_BOF_ENCODER_IMPL_H

#include <CGAL_bof/Index/Hks_bof_encoder.h>
#include <CGAL_bof/Index/internal/hks_vocabulary_io.h>

#include <cstdint>

namespace CGAL_bof {

CGAL_BOF_INLINE std::shared_ptr<const Hks_bof_encoder> Hks_bof_encoder::train(const std::vector<const Shape_description*>& training,
                                                                               const std::string& specification,
                                                                               const Training_options& options)
{
  if(specification != "hks-bof")
    throw Invalid_input(specification, "an index takes hks-bof without options (the time-scale search hscale/htol is a "
                                       "pairwise distance with no vector form; use bof_benchmark for it)");
  if(training.empty()) throw Invalid_input(specification, "training needs at least one model");
  std::vector<const Laplace_beltrami_eigenbasis*> bases;
  for(const Shape_description* d : training)
  {
    if(d->spectral().number_of_vertices() == 0) throw Invalid_input(d->name, "has no eigenbasis");
    bases.push_back(&d->spectral());
  }
  auto e = std::make_shared<Hks_bof_encoder>();
  e->m_vocabulary = build_hks_vocabulary(bases, parameters::random_seed(options.seed).number_of_threads(options.number_of_threads));
  return e;
}

CGAL_BOF_INLINE std::vector<float> Hks_bof_encoder::encode(const Shape_description& d) const
{
  if(d.spectral().number_of_vertices() == 0) throw Invalid_input(d.name, "has no eigenbasis");
  const Eigen::VectorXd h = m_vocabulary.histogram(d.spectral());
  return std::vector<float>(h.data(), h.data() + h.size());
}

CGAL_BOF_INLINE void Hks_bof_encoder::write(internal::Byte_writer& w) const { internal::put_hks_vocabulary(w, m_vocabulary); }

CGAL_BOF_INLINE std::shared_ptr<const Hks_bof_encoder> Hks_bof_encoder::read(internal::Byte_reader& r, std::string& why)
{
  auto e = std::make_shared<Hks_bof_encoder>();
  if(!internal::get_hks_vocabulary(r, e->m_vocabulary, false, why)) return nullptr;
  return e;
}

} // namespace CGAL_bof

#endif // CGAL_BOF_INDEX_INTERNAL_HKS_BOF_ENCODER_IMPL_H
