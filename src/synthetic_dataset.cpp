// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The synthetic dataset of CGAL_bof::compiled (see include/CGAL_bof/config.h): the generator of
// Datasets/make_synthetic_dataset.h (skeletons, posing, CGAL's Surface_mesher, checks, OFF files),
// compiled once. This file uses CGAL's Surface_mesher package (GPL-3.0-or-later).
#include <CGAL_bof/Datasets/internal/make_synthetic_dataset_impl.h>
