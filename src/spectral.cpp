// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Stage 1 of CGAL_bof::compiled (see include/CGAL_bof/config.h): the definitions of the
// non-template functions of Spectral/ (the cotangent Laplacian, the eigensolvers, the eigenbasis
// cache, the spectral distances), and of the shared internal/mesh_topology.h and
// internal/resample_closed_polygon.h, compiled once. The only file of the library that includes
// Spectra.
#include <CGAL_bof/Spectral/internal/Block_lanczos_traits_impl.h>
#include <CGAL_bof/Spectral/internal/Dense_eigen_traits_impl.h>
#include <CGAL_bof/Spectral/internal/Eigenbasis_cache_impl.h>
#include <CGAL_bof/Spectral/internal/Spectra_traits_impl.h>
#include <CGAL_bof/Spectral/internal/block_lanczos_impl.h>
#include <CGAL_bof/Spectral/internal/compute_laplace_beltrami_eigenbasis_impl.h>
#include <CGAL_bof/Spectral/internal/cotangent_laplacian_impl.h>
#include <CGAL_bof/Spectral/internal/spectral_distances_impl.h>
#include <CGAL_bof/internal/mesh_topology_impl.h>
#include <CGAL_bof/internal/resample_closed_polygon_impl.h>
