// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The definitions of describe_shape_file() with the default parameters and with Description_options (Index/describe_shape.h).
#ifndef CGAL_BOF_INDEX_INTERNAL_DESCRIBE_SHAPE_IMPL_H
#define CGAL_BOF_INDEX_INTERNAL_DESCRIBE_SHAPE_IMPL_H

#include <CGAL_bof/Index/describe_shape.h>

namespace CGAL_bof {

CGAL_BOF_INLINE Shape_description describe_shape_file(const std::string& file)
{
  return describe_shape_file(file, CGAL::parameters::default_values());
}

CGAL_BOF_INLINE Shape_description describe_shape_file(const std::string& file, const Description_options& options)
{
  if(options.target_vertices == 0) return describe_shape_file(file, CGAL::parameters::default_values());
  return describe_shape_file(file, CGAL_bof::parameters::target_vertices(options.target_vertices));
}

} // namespace CGAL_bof

#endif // CGAL_BOF_INDEX_INTERNAL_DESCRIBE_SHAPE_IMPL_H
