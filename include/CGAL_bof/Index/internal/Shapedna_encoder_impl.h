// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The definitions of Shapedna_encoder (Index/Shapedna_encoder.h).
#ifndef CGAL_BOF_INDEX_INTERNAL_SHAPEDNA_ENCODER_IMPL_H
#define CGAL_BOF_INDEX_INTERNAL_SHAPEDNA_ENCODER_IMPL_H

#include <CGAL_bof/Index/Shapedna_encoder.h>

namespace CGAL_bof {

CGAL_BOF_INLINE std::shared_ptr<const Shapedna_encoder> Shapedna_encoder::train(const std::vector<const Shape_description*>&,
                                                                                 const std::string& specification,
                                                                                 const Training_options&)
{
  if(specification != "shapedna") throw Invalid_input(specification, "shapedna takes no options");
  return std::make_shared<Shapedna_encoder>();
}

CGAL_BOF_INLINE std::shared_ptr<const Shapedna_encoder> Shapedna_encoder::read(internal::Byte_reader&, std::string&)
{
  return std::make_shared<Shapedna_encoder>();
}

CGAL_BOF_INLINE std::vector<float> Shapedna_encoder::encode(const Shape_description& d) const
{
  Eigen::VectorXd x;
  try
  {
    x = compute_shapedna(d.spectral());
  }
  catch(const Invalid_input& e)
  {
    throw Invalid_input(d.name, e.reason());
  }
  return std::vector<float>(x.data(), x.data() + x.size());
}

} // namespace CGAL_bof

#endif // CGAL_BOF_INDEX_INTERNAL_SHAPEDNA_ENCODER_IMPL_H
