// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_PARAMETERS_H
#define CGAL_BOF_PARAMETERS_H

/// \file parameters.h
/// Named parameters of CGAL_bof.
///
/// CGAL_bof uses CGAL's named-parameter mechanism (`CGAL/Named_function_parameters.h`): every
/// pack built here *is* a `CGAL::Named_function_parameters` (by inheritance), so it can be passed
/// to any CGAL function, and CGAL's `get_parameter` / `choose_parameter` read it. In addition, the
/// packs built with the creators of `CGAL_bof::parameters` can chain *all* parameters, CGAL's and
/// ours, in any order:
/// \code
/// namespace bp = CGAL_bof::parameters;
/// auto np = bp::number_of_eigenpairs(100).vertex_point_map(vpm).number_of_levels(25);
/// \endcode
/// A pack that was started with a CGAL creator (`CGAL::parameters::vertex_point_map(vpm)`) cannot
/// chain our members (CGAL's member list is closed); `CGAL_bof::parameters::combine(np, more...)`
/// appends any packs to it.

#include <CGAL/Named_function_parameters.h>

#include <functional>
#include <type_traits>

namespace CGAL_bof {

/// \cond SKIP_IN_MANUAL
namespace internal_np {
#define CGAL_BOF_add_named_parameter(X, Y, Z) enum X { Y };
#include <CGAL_bof/internal/parameters_interface.h>
#undef CGAL_BOF_add_named_parameter
} // namespace internal_np
/// \endcond

/// \ingroup PkgCGAL_bofSupport
/// A named-parameter pack: a `CGAL::Named_function_parameters` whose member functions create
/// both CGAL's and CGAL_bof's named parameters, so that any chain of them compiles.
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_function_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  /// The CGAL pack this class extends.
  typedef CGAL::Named_function_parameters<T, Tag, Base> CGAL_pack;
  /// This type.
  typedef Named_function_parameters<T, Tag, Base> self;

  /// Constructs the node holding `value`, in front of the pack `tail`.
  Named_function_parameters(const T& value, const Base& tail) : CGAL_pack(value, tail) {}
  /// Constructs a single-node pack holding `value`.
  explicit Named_function_parameters(const T& value) : CGAL_pack(value) {}

  /// \cond SKIP_IN_MANUAL
#define CGAL_add_named_parameter(X, Y, Z)                                                   \
  template <typename K>                                                                     \
  Named_function_parameters<K, CGAL::internal_np::X, self> Z(const K& k) const              \
  {                                                                                         \
    return Named_function_parameters<K, CGAL::internal_np::X, self>(k, *this);              \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter

#define CGAL_BOF_add_named_parameter(X, Y, Z)                                               \
  template <typename K>                                                                     \
  Named_function_parameters<K, CGAL_bof::internal_np::X, self> Z(const K& k) const          \
  {                                                                                         \
    return Named_function_parameters<K, CGAL_bof::internal_np::X, self>(k, *this);          \
  }
#include <CGAL_bof/internal/parameters_interface.h>
#undef CGAL_BOF_add_named_parameter
  /// \endcond
};

/// \ingroup PkgCGAL_bofSupport
/// Creators of named parameters (CGAL's and CGAL_bof's), the pack of defaults, `combine()`, and
/// the reading helpers re-exported from CGAL.
namespace parameters {

using CGAL::parameters::choose_parameter;
using CGAL::parameters::get_parameter;
using CGAL::parameters::get_parameter_reference;
using CGAL::parameters::is_default_parameter;
using CGAL::parameters::Default_named_parameters;
using CGAL::parameters::default_values;

/// \cond SKIP_IN_MANUAL
#define CGAL_add_named_parameter(X, Y, Z)                                                   \
  template <typename K>                                                                     \
  Named_function_parameters<K, CGAL::internal_np::X> Z(const K& k)                          \
  {                                                                                         \
    return Named_function_parameters<K, CGAL::internal_np::X>(k);                           \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter

#define CGAL_BOF_add_named_parameter(X, Y, Z)                                               \
  template <typename K>                                                                     \
  Named_function_parameters<K, CGAL_bof::internal_np::X> Z(const K& k)                      \
  {                                                                                         \
    return Named_function_parameters<K, CGAL_bof::internal_np::X>(k);                       \
  }
#include <CGAL_bof/internal/parameters_interface.h>
#undef CGAL_BOF_add_named_parameter

namespace internal {

// Appends every node of `b` (a CGAL pack) in front of `a`; the first node of `b` ends up closest
// to the front, so a parameter given in `b` wins over the same parameter given in `a`.
template <typename A, typename T, typename Tag>
auto append_pack(const A& a,
                 const CGAL::internal_np::Named_params_impl<T, Tag, CGAL::internal_np::No_property>& b)
{
  return CGAL_bof::Named_function_parameters<T, Tag, A>(CGAL::internal_np::get_reference(b.v), a);
}

template <typename A, typename T, typename Tag, typename Base>
auto append_pack(const A& a, const CGAL::internal_np::Named_params_impl<T, Tag, Base>& b)
{
  auto head = append_pack(a, static_cast<const typename Base::base&>(b));
  return CGAL_bof::Named_function_parameters<T, Tag, decltype(head)>(
      CGAL::internal_np::get_reference(b.v), head);
}

} // namespace internal
/// \endcond

/// Returns `np` unchanged.
template <typename T, typename Tag, typename Base>
const CGAL::Named_function_parameters<T, Tag, Base>&
combine(const CGAL::Named_function_parameters<T, Tag, Base>& np)
{
  return np;
}

/// Returns one pack holding the parameters of `np` and of every pack in `more`. When a
/// parameter appears several times, the occurrence in the rightmost pack wins.
template <typename T, typename Tag, typename Base, typename NP2, typename... NPs>
auto combine(const CGAL::Named_function_parameters<T, Tag, Base>& np, const NP2& next, const NPs&... more)
{
  typedef typename NP2::base Next_impl;
  return combine(internal::append_pack(np, static_cast<const Next_impl&>(next)), more...);
}

} // namespace parameters

/// \cond SKIP_IN_MANUAL
namespace internal {

// Reads an optional output pointer parameter (`T*`), `nullptr` when absent.
template <typename Tag, typename NP, typename T>
T* get_output_pointer(const NP& np, Tag tag, T* /*type hint*/)
{
  return CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, tag), static_cast<T*>(nullptr));
}

} // namespace internal
/// \endcond

} // namespace CGAL_bof

#endif // CGAL_BOF_PARAMETERS_H
