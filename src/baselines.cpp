// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The baselines of CGAL_bof::compiled (see include/CGAL_bof/config.h): the definitions of the
// non-template functions of Baselines/, compiled once.
#include <CGAL_bof/Baselines/internal/hks_bag_of_features_impl.h>
#include <CGAL_bof/Baselines/internal/icc_distance_impl.h>
#include <CGAL_bof/Baselines/internal/shapedna_impl.h>
