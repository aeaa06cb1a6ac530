// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_CONFIG_H
#define CGAL_BOF_CONFIG_H

/// \file config.h
/// Header-only use (the default) or separate compilation.
///
/// CGAL_bof is header-only: include a header and everything it needs is defined. The functions
/// that are not templates (the numerical core: curve alignment, k-means, the eigensolver's
/// operator, the mesh readers' checks, ...) are then compiled again in every translation unit
/// that includes them, which is most of the compile time of a program that uses several stages.
///
/// With the macro `CGAL_BOF_SEPARATE_COMPILATION` defined (by the CMake target
/// `CGAL_bof::compiled`, which also links the library built from `src/`), the headers only
/// declare those functions and their definitions are compiled once, into that library. The
/// behaviour is the same; only the build changes. Templates (everything generic over the mesh
/// type, the named parameters, the output iterators) stay in the headers in both modes.
///
/// A program must use one mode in all its translation units.

/// \cond SKIP_IN_MANUAL
#if defined(CGAL_BOF_SEPARATE_COMPILATION)
#define CGAL_BOF_HEADER_ONLY 0
#define CGAL_BOF_INLINE
#else
#define CGAL_BOF_HEADER_ONLY 1
#define CGAL_BOF_INLINE inline
#endif
/// \endcond

#endif // CGAL_BOF_CONFIG_H
