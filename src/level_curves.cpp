// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Stages 2-4 of CGAL_bof::compiled (see include/CGAL_bof/config.h): the definitions of the
// non-template functions of Feature_points/, Mapping_function/ and Level_curves/, compiled once.
#include <CGAL_bof/Feature_points/internal/detect_feature_points_impl.h>
#include <CGAL_bof/Level_curves/internal/Marching_triangles_extractor_impl.h>
#include <CGAL_bof/Level_curves/internal/extract_level_curves_impl.h>
#include <CGAL_bof/Mapping_function/internal/compute_mapping_function_impl.h>
