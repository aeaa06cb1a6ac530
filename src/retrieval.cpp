// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Stages 8 and 9 of CGAL_bof::compiled (see include/CGAL_bof/config.h): the definitions of the
// non-template functions of Retrieval/ (the bag of closed curves of a collection, the retrieval
// scores, the PSB matrix files), compiled once.
#include <CGAL_bof/Retrieval/internal/bag_of_closed_curves_impl.h>
#include <CGAL_bof/Retrieval/internal/evaluate_retrieval_impl.h>
#include <CGAL_bof/Retrieval/internal/psb_matrix_impl.h>
