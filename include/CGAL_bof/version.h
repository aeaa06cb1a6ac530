// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_VERSION_H
#define CGAL_BOF_VERSION_H

/// \file version.h
/// Version of the CGAL_bof package.

/// \ingroup PkgCGAL_bofSupport
/// Major version.
#define CGAL_BOF_VERSION_MAJOR 0
/// \ingroup PkgCGAL_bofSupport
/// Minor version.
#define CGAL_BOF_VERSION_MINOR 1
/// \ingroup PkgCGAL_bofSupport
/// Patch version.
#define CGAL_BOF_VERSION_PATCH 0
/// \ingroup PkgCGAL_bofSupport
/// `MMmmpp` as one integer (0.1.0 -> 100).
#define CGAL_BOF_VERSION_NR (CGAL_BOF_VERSION_MAJOR * 10000 + CGAL_BOF_VERSION_MINOR * 100 + CGAL_BOF_VERSION_PATCH)
/// \ingroup PkgCGAL_bofSupport
/// The version as a string.
#define CGAL_BOF_VERSION_STRING "0.1.0"

#endif // CGAL_BOF_VERSION_H
