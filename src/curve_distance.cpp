// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Stage 5 of CGAL_bof::compiled (see include/CGAL_bof/config.h): the definitions of the
// non-template functions of Curve_distance/, compiled once.
#include <CGAL_bof/Curve_distance/internal/Elastic_closed_curve_distance_impl.h>
#include <CGAL_bof/Curve_distance/internal/L2_curve_distance_impl.h>
#include <CGAL_bof/Curve_distance/internal/Square_root_velocity_impl.h>
#include <CGAL_bof/Curve_distance/internal/dp_grid_impl.h>
#include <CGAL_bof/Curve_distance/internal/kabsch_impl.h>
#include <CGAL_bof/Curve_distance/internal/resample_closed_polyline_impl.h>
#include <CGAL_bof/Curve_distance/internal/warp_refinement_impl.h>
