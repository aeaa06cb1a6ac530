// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The index's description of a mesh file with the default parameters, compiled once (the reader,
// the preparation, the eigenbasis and the curves instantiated for CGAL::Surface_mesh): the `bof`
// command and the tests that describe files do not compile them again.
#include <CGAL_bof/Index/internal/describe_shape_impl.h>
