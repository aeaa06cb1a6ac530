// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Stage 0 of CGAL_bof::compiled (see include/CGAL_bof/config.h): the definitions of the
// non-template functions of Preparation/ (the OFF reader, the PLY checks, the file checks and
// the polygon triangulation of the mesh readers, the reports), compiled once.
#include <CGAL_bof/Preparation/internal/fill_holes_impl.h>
#include <CGAL_bof/Preparation/internal/mesh_file_checks_impl.h>
#include <CGAL_bof/Preparation/internal/prepare_triangle_mesh_impl.h>
#include <CGAL_bof/Preparation/internal/read_triangle_mesh_impl.h>
