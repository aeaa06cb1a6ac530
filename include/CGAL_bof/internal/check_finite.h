// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_INTERNAL_CHECK_FINITE_H
#define CGAL_BOF_INTERNAL_CHECK_FINITE_H

// Checks that no NaN or infinite value leaves a stage.
//
// Error type: a non-finite value found by these checks is a `Numerical_error` (exceptions.h: "a
// non-finite value produced inside a stage"), whose message is
// "[<source>: ]<stage>: <quantity> is NaN|+inf|-inf [at index i | at (row, column)]"; the source
// is the input name the stage already uses in its errors (a file, "mesh", "first curve", ...),
// omitted when empty. Non-finite *input* that a stage validates on entry stays `Invalid_input`
// (bad input, as before); these checks are about what a stage computes and hands on.
//
// Policy (which checks run in which build):
// - `check_finite()` runs in every build, release included: a NaN must never leave a stage
//   silently. It is used where the check reads only the stage's output, or a quantity the stage
//   is about to consume once (so that a NaN cannot be hidden by a min/max/argmin), and costs one
//   pass over it: O(output) next to the larger computation that produced it (O(n) values of a
//   mapping function after O(n k) spectral work, O(T) samples of an SRV after an O(T²)
//   alignment, one distance after an O(K) sum). The measured cost on `bof_benchmark` is below the
//   run-to-run noise.
// - `debug_check_finite()` runs only without `NDEBUG` (the project has no other debug macro):
//   checks that cost as much as the stage itself, typically the re-validation of a large input
//   that an earlier stage has already checked (an n × k eigenbasis handed to every later stage,
//   an n × (k−1) spectral embedding). A NaN they would catch is caught later in release by an
//   always-on output check, with a message naming a derived quantity instead of the input.
// The fast path is one vectorised `allFinite()` per quantity; the location and the message are
// built only on failure.

#include <CGAL_bof/exceptions.h>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>

namespace CGAL_bof {
namespace internal {

#ifdef NDEBUG
constexpr bool debug_finite_checks = false;
#else
constexpr bool debug_finite_checks = true;
#endif

[[noreturn]] inline void throw_non_finite(double value, std::string_view stage, std::string_view quantity,
                                          std::string_view source, const std::string& where)
{
  std::string m;
  if(!source.empty()) m.append(source).append(": ");
  m.append(stage).append(": ").append(quantity).append(" is ");
  m.append(std::isnan(value) ? "NaN" : value > 0 ? "+inf" : "-inf");
  if(!where.empty()) m.append(" at ").append(where);
  throw Numerical_error(m);
}

// A single value.
inline void check_finite(double value, std::string_view stage, std::string_view quantity, std::string_view source = {})
{
  if(!std::isfinite(value)) throw_non_finite(value, stage, quantity, source, std::string());
}

// An Eigen vector or matrix (any expression); the location is an index for a vector type, (row,
// column) for a matrix type (even of one row or column).
template <class Derived>
void check_finite(const Eigen::DenseBase<Derived>& x, std::string_view stage, std::string_view quantity,
                  std::string_view source = {})
{
  if(x.allFinite()) return;
  for(Eigen::Index c = 0; c < x.cols(); ++c)
    for(Eigen::Index r = 0; r < x.rows(); ++r)
    {
      const double v = static_cast<double>(x(r, c));
      if(std::isfinite(v)) continue;
      throw_non_finite(v, stage, quantity, source,
                       Derived::IsVectorAtCompileTime ? "index " + std::to_string(x.rows() == 1 ? c : r)
                                                      : "(" + std::to_string(r) + ", " + std::to_string(c) + ")");
    }
}

// A range of numbers [first, last); the location is the position in the range.
template <class InputIterator>
void check_finite(InputIterator first, InputIterator last, std::string_view stage, std::string_view quantity,
                  std::string_view source = {})
{
  for(std::size_t i = 0; first != last; ++first, ++i)
  {
    const double v = static_cast<double>(*first);
    if(!std::isfinite(v)) throw_non_finite(v, stage, quantity, source, "index " + std::to_string(i));
  }
}

// `check_finite()` in builds without NDEBUG only (see the policy above).
template <class T>
void debug_check_finite(const T& x, std::string_view stage, std::string_view quantity, std::string_view source = {})
{
  if constexpr(debug_finite_checks) check_finite(x, stage, quantity, source);
  else static_cast<void>(x), static_cast<void>(stage), static_cast<void>(quantity), static_cast<void>(source);
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_INTERNAL_CHECK_FINITE_H
