// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The closed curves of a model, their statistics and the number of feature points in the byte
// strings of internal/binary_io.h: used by the description cache of the index and by the curves
// entries of bof_benchmark's run cache (same bytes). The reader checks every count against the
// bytes that remain before it allocates, and that every value is finite.
#ifndef CGAL_BOF_INDEX_INTERNAL_CURVES_IO_H
#define CGAL_BOF_INDEX_INTERNAL_CURVES_IO_H

#include <CGAL_bof/Closed_curve_3.h>
#include <CGAL_bof/Level_curves/Marching_triangles_extractor.h>
#include <CGAL_bof/internal/binary_io.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL_bof {
namespace internal {

inline void put_curves(Byte_writer& w, std::size_t feature_points, const Level_curve_statistics& s,
                       const std::vector<Closed_curve_3>& curves)
{
  w.put(std::uint64_t(feature_points));
  for(std::size_t v : {s.levels, s.curves, s.open_loops_dropped, s.tiny_loops_dropped, s.empty_levels}) w.put(std::uint64_t(v));
  w.put(std::uint64_t(s.curves_per_level.size()));
  for(std::size_t v : s.curves_per_level) w.put(std::uint64_t(v));
  w.put(std::uint64_t(curves.size()));
  for(const Closed_curve_3& k : curves)
  {
    w.put(std::int32_t(k.level));
    w.put(std::int32_t(k.loop));
    for(double x : {k.level_value, k.length, k.relative_length, k.centroid[0], k.centroid[1], k.centroid[2], k.normalization_scale,
                    k.normalization_offset[0], k.normalization_offset[1], k.normalization_offset[2]})
      w.put(x);
    w.put(std::uint64_t(k.original_size));
    w.put(std::uint64_t(k.size()));
    w.put_bytes(k.samples().data(), sizeof(double) * 3 * k.size());
  }
}

// Reads what put_curves() wrote; false and `why` on bad data (the outputs are then unspecified).
inline bool get_curves(Byte_reader& r, std::size_t& feature_points, Level_curve_statistics& statistics,
                       std::vector<Closed_curve_3>& curves, std::string& why)
{
  std::uint64_t fp = 0, nlevels = 0, ncurves = 0;
  std::uint64_t st[5];
  if(!r.get(fp)) return (why = "truncated header"), false;
  for(auto& v : st)
    if(!r.get(v)) return (why = "truncated statistics"), false;
  if(!r.get(nlevels) || nlevels > r.remaining() / 8) return (why = "bad number of levels"), false;
  feature_points = static_cast<std::size_t>(fp);
  Level_curve_statistics& s = statistics;
  s.levels = st[0];
  s.curves = st[1];
  s.open_loops_dropped = st[2];
  s.tiny_loops_dropped = st[3];
  s.empty_levels = st[4];
  s.curves_per_level.resize(static_cast<std::size_t>(nlevels));
  for(auto& v : s.curves_per_level)
  {
    std::uint64_t x;
    r.get(x);
    v = static_cast<std::size_t>(x);
  }
  const std::size_t fixed_part = 4 + 4 + 10 * 8 + 8 + 8;
  if(!r.get(ncurves) || ncurves > r.remaining() / fixed_part) return (why = "bad number of curves"), false;
  curves.assign(static_cast<std::size_t>(ncurves), Closed_curve_3());
  for(Closed_curve_3& curve : curves)
  {
    std::int32_t level = 0, loop = 0;
    double x[10];
    std::uint64_t original = 0, T = 0;
    if(!r.get(level) || !r.get(loop)) return (why = "truncated curve"), false;
    for(double& v : x)
      if(!r.get(v) || !std::isfinite(v)) return (why = "truncated curve or non-finite value"), false;
    if(!r.get(original) || !r.get(T) || T == 0 || T > r.remaining() / 24) return (why = "bad number of samples"), false;
    Closed_curve_3::Samples samples(3, static_cast<Eigen::Index>(T));
    r.get_bytes(samples.data(), 24 * static_cast<std::size_t>(T));
    if(!samples.allFinite()) return (why = "non-finite sample"), false;
    curve = Closed_curve_3(std::move(samples));
    curve.level = level;
    curve.loop = loop;
    curve.level_value = x[0];
    curve.length = x[1];
    curve.relative_length = x[2];
    curve.centroid = {{x[3], x[4], x[5]}};
    curve.normalization_scale = x[6];
    curve.normalization_offset = {{x[7], x[8], x[9]}};
    curve.original_size = static_cast<std::size_t>(original);
  }
  return true;
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_INDEX_INTERNAL_CURVES_IO_H
