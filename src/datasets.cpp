// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The datasets of CGAL_bof::compiled (see include/CGAL_bof/config.h): the definitions of the
// non-template functions of Datasets/ (classification and dataset readers, the mesh-independent
// core of the partial and combined models), compiled once.
#include <CGAL_bof/Datasets/internal/make_combined_model_impl.h>
#include <CGAL_bof/Datasets/internal/make_partial_model_impl.h>
#include <CGAL_bof/Datasets/internal/read_classification_impl.h>
#include <CGAL_bof/Datasets/internal/read_dataset_impl.h>
