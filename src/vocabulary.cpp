// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Stages 6 and 7 of CGAL_bof::compiled (see include/CGAL_bof/config.h): the definitions of the
// non-template functions of Vocabulary/, Bag_of_features/ and internal/kmeans.h, compiled once.
#include <CGAL_bof/Bag_of_features/internal/Curve_quantizer_impl.h>
#include <CGAL_bof/Bag_of_features/internal/Fisher_vector_quantizer_impl.h>
#include <CGAL_bof/Bag_of_features/internal/Level_band_quantizers_impl.h>
#include <CGAL_bof/Bag_of_features/internal/Stacked_curve_quantizer_impl.h>
#include <CGAL_bof/Bag_of_features/internal/Vlad_quantizer_impl.h>
#include <CGAL_bof/Bag_of_features/internal/compute_bag_of_features_impl.h>
#include <CGAL_bof/Vocabulary/internal/Curve_tangent_embedding_impl.h>
#include <CGAL_bof/Vocabulary/internal/Keyshape_vocabulary_impl.h>
#include <CGAL_bof/Vocabulary/internal/build_keyshape_vocabulary_impl.h>
#include <CGAL_bof/internal/kmeans_impl.h>
