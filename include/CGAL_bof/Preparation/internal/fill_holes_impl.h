// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_PREPARATION_INTERNAL_FILL_HOLES_IMPL_H
#define CGAL_BOF_PREPARATION_INTERNAL_FILL_HOLES_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Preparation/fill_holes.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Preparation/fill_holes.h>

#include <sstream>

namespace CGAL_bof {

CGAL_BOF_INLINE std::string Hole_filling_report::summary() const
{
  if(holes_found == 0) return std::string();
  std::ostringstream s;
  s << holes_filled << " of " << holes_found << " holes filled (" << faces_added << " faces, " << vertices_added
    << " vertices added)";
  if(holes_left_open) s << "; " << holes_left_open << " left open";
  if(fairing_failures) s << "; " << fairing_failures << " not faired";
  return s.str();
}

} // namespace CGAL_bof

#endif // CGAL_BOF_PREPARATION_INTERNAL_FILL_HOLES_IMPL_H
