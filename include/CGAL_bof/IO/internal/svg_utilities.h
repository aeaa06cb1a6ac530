// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_IO_INTERNAL_SVG_UTILITIES_H
#define CGAL_BOF_IO_INTERNAL_SVG_UTILITIES_H

// Shared by the SVG writers of IO/: text escaping, colours, numbers and the document around a
// drawing. Colour channels are in [0, 1] (clamped) and written as 8-bit hex triplets.

#include <CGAL_bof/config.h>
#include <CGAL_bof/exceptions.h>

#include <string>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE std::string xml_escape(const std::string& s);

CGAL_BOF_INLINE std::string svg_hex_color(double r, double g, double b);

// A number with `digits` digits after the decimal point (SVG coordinates, tick labels).
CGAL_BOF_INLINE std::string fixed(double v, int digits = 2);

// Writes `body` as a W x H pixel SVG document on a white background (sans-serif text of
// `font_size`); Invalid_input naming `file` if it cannot be written (`what`: "the heat maps", ...).
CGAL_BOF_INLINE void write_svg_document(const std::string& file, double width, double height, int font_size, const std::string& body,
                               const std::string& what);

} // namespace internal
} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/IO/internal/svg_utilities_impl.h>
#endif

#endif // CGAL_BOF_IO_INTERNAL_SVG_UTILITIES_H
