// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The writers of CGAL_bof::compiled (see include/CGAL_bof/config.h): the definitions of the
// non-template functions of IO/ (the SVG writers and their utilities, the colour ramp), compiled once.
#include <CGAL_bof/IO/internal/svg_utilities_impl.h>
#include <CGAL_bof/IO/internal/write_curves_svg_impl.h>
#include <CGAL_bof/IO/internal/write_heatmap_svg_impl.h>
#include <CGAL_bof/IO/internal/write_line_plot_svg_impl.h>
#include <CGAL_bof/IO/internal/write_mesh_svg_grid_impl.h>
#include <CGAL_bof/IO/internal/write_mesh_svg_impl.h>
#include <CGAL_bof/IO/internal/write_pr_curves_svg_impl.h>
#include <CGAL_bof/IO/internal/write_visualization_impl.h>
