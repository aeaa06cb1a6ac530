// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The index of CGAL_bof::compiled (see include/CGAL_bof/config.h): the definitions of the
// non-template functions of Index/ (the methods' encoders, their registry, the index and its
// file), compiled once.
#include <CGAL_bof/Index/internal/Bof_encoder_impl.h>
#include <CGAL_bof/Index/internal/Description_cache_impl.h>
#include <CGAL_bof/Index/internal/Hks_bof_encoder_impl.h>
#include <CGAL_bof/Index/internal/Method_registry_impl.h>
#include <CGAL_bof/Index/internal/Shape_index_impl.h>
#include <CGAL_bof/Index/internal/Shapedna_encoder_impl.h>
