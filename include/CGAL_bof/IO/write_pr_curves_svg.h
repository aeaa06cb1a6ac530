// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_IO_WRITE_PR_CURVES_SVG_H
#define CGAL_BOF_IO_WRITE_PR_CURVES_SVG_H

/// \file write_pr_curves_svg.h
/// Writes the precision–recall curves of several methods (`Retrieval_scores::pr_curve`) as a
/// self-contained SVG plot and as a CSV table. Plain `std::ostream`, no dependency.
///
/// - SVG: recall on the horizontal axis, precision on the vertical one, both from 0 to 1 with
///   ticks and grid lines every 0.1, axis labels "Recall" and "Precision", a title, one coloured
///   polyline with markers per method, and a legend naming the methods (in the corner of the plot
///   that the curves cross least).
/// - CSV: the header `method,recall,precision`, then one line per method and recall level.
/// - Both skip the recall levels where no query was averaged (`number_of_queries` 0, psbPlot
///   writes a precision of 0 there: it is not a measured value, see evaluate_retrieval.h).

#include <CGAL_bof/config.h>
#include <CGAL_bof/Retrieval/evaluate_retrieval.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/IO/internal/svg_utilities.h>

#include <cstddef>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofIO
/// The precision–recall curves of several methods: (method name, curve), in legend order.
typedef std::vector<std::pair<std::string, Precision_recall_curve>> Named_precision_recall_curves;

/// \cond SKIP_IN_MANUAL
namespace internal {

CGAL_BOF_INLINE std::string csv_field(const std::string& s);

CGAL_BOF_INLINE bool pr_level_is_plotted(const Precision_recall_curve& c, std::size_t i);

// The shortest decimal form that reads back as the same double.
CGAL_BOF_INLINE std::string shortest(double v);

} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofIO
/// Writes `curves` as an SVG precision–recall plot to `out` (see the file documentation).
CGAL_BOF_INLINE void write_pr_curves_svg(std::ostream& out, const Named_precision_recall_curves& curves,
                                const std::string& title = "Precision-recall");

/// \ingroup PkgCGAL_bofIO
/// Writes `curves` as an SVG precision–recall plot to `file`.
/// \throws Invalid_input if the file cannot be written
CGAL_BOF_INLINE void write_pr_curves_svg(const std::string& file, const Named_precision_recall_curves& curves,
                                const std::string& title = "Precision-recall");

/// \ingroup PkgCGAL_bofIO
/// Writes `curves` as CSV to `out`: header `method,recall,precision`, one line per method and
/// defined recall level, numbers in their shortest exact decimal form.
CGAL_BOF_INLINE void write_pr_curves_csv(std::ostream& out, const Named_precision_recall_curves& curves);

/// \ingroup PkgCGAL_bofIO
/// Writes `curves` as CSV to `file`.
/// \throws Invalid_input if the file cannot be written
CGAL_BOF_INLINE void write_pr_curves_csv(const std::string& file, const Named_precision_recall_curves& curves);

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/IO/internal/write_pr_curves_svg_impl.h>
#endif

#endif // CGAL_BOF_IO_WRITE_PR_CURVES_SVG_H
