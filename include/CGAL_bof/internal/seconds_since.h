// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INTERNAL_SECONDS_SINCE_H
#define CGAL_BOF_INTERNAL_SECONDS_SINCE_H

// Wall-clock seconds since t0 (steady clock): the timings the stages report.

#include <chrono>

namespace CGAL_bof {
namespace internal {

inline double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_INTERNAL_SECONDS_SINCE_H
