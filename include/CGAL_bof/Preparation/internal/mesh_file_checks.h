// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_PREPARATION_INTERNAL_MESH_FILE_CHECKS_H
#define CGAL_BOF_PREPARATION_INTERNAL_MESH_FILE_CHECKS_H

// The parts of stage 0 that look at the bytes of a mesh file before (PLY) or instead of (OFF) a
// CGAL reader, so that no file can make the reader allocate without bound, loop without reading,
// convert an out-of-range number (undefined behaviour) or hit a CGAL assertion:
//
//  * read_off_polygon_soup(): the OFF reader of CGAL_bof (ASCII and binary). CGAL's
//    File_scanner_OFF casts face degrees and indices read as doubles to std::size_t (undefined
//    for -1 or 3.5e20), resizes a polygon to any announced degree, asserts w != 0, and reads past
//    the entries of a short ST/C/N vertex line.
//  * check_ply_structure(): parses the PLY header and walks the body the way CGAL's PLY reader
//    will read it, checking every list length against the bytes left, before CGAL reads it.
//    CGAL's reader loops forever over an element without properties, resizes a face to any
//    list length (4 GB for 0xffffffff), dereferences the empty element list for a property
//    declared before any element, and asserts on coordinates declared with an integer type.
//
// Found by the libFuzzer targets of fuzz/ (test/test_fuzz_regressions.cpp holds the inputs).

#include <CGAL_bof/config.h>
#include <CGAL_bof/exceptions.h>

#include <CGAL/IO/helpers.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE bool read_whole_file(const std::string& file, std::string& bytes);

inline bool is_blank_char(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// The whitespace-separated tokens of `line` (up to a '#' when `comments`).
CGAL_BOF_INLINE void split_tokens(const char* begin, const char* end, std::vector<std::pair<const char*, const char*>>& out,
                         bool comments);

CGAL_BOF_INLINE std::string token_text(const std::pair<const char*, const char*>& t, std::size_t max_length = 40);

// A decimal integer made of digits only (no sign); false if it does not fit in `max`.
CGAL_BOF_INLINE bool parse_unsigned_token(const char* b, const char* e, std::uint64_t max, std::uint64_t& value);

// An optionally signed decimal integer in [min, max].
CGAL_BOF_INLINE bool parse_signed_token(const char* b, const char* e, std::int64_t min, std::int64_t max, std::int64_t& value);

// A floating-point number taking the whole token (decimal or "nan"/"inf", optional sign); values
// beyond the range of double become +-inf or 0 as with strtod. Independent of the C locale.
CGAL_BOF_INLINE bool parse_double_token(const char* b, const char* e, double& value);

// ------------------------------------------------------------------------------------------ OFF

inline std::uint32_t read_be32(const unsigned char* p)
{
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | std::uint32_t(p[3]);
}

inline float read_be_float(const unsigned char* p)
{
  const std::uint32_t u = read_be32(p);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

// The OFF reader itself (see read_off_polygon_soup() below): the homogeneous coordinates
// (x, y, z, w) of the points as read, w != 0 (1 without the 4 of the header), and the polygons.
CGAL_BOF_INLINE void read_off_soup_coordinates(const std::string& file, std::vector<std::array<double, 4>>& xyzw,
                                               std::vector<std::vector<std::size_t>>& polygons);

// Reads an OFF file (see the table of read_triangle_mesh.h): the header keyword [ST][C][N][4][n]OFF,
// optionally BINARY; "#" comments; then, in ASCII, one vertex per line (the coordinates, then
// normals, colors and texture coordinates, which are ignored) and one face per line (the degree,
// the indices, then an optional color, ignored); in binary (big-endian, as CGAL and geomview write
// it), int32 counts, float32 vertices and int32 faces each followed by its color count and colors.
// Throws Invalid_input(file, reason) for anything else; never allocates more than the file holds.
template <class Point>
void read_off_polygon_soup(const std::string& file, std::vector<Point>& points,
                           std::vector<std::vector<std::size_t>>& polygons)
{
  std::vector<std::array<double, 4>> xyzw;
  read_off_soup_coordinates(file, xyzw, polygons);
  points.clear();
  points.reserve(xyzw.size());
  for(const std::array<double, 4>& c : xyzw)
  {
    Point p;
    CGAL::IO::internal::fill_point(c[0], c[1], c[2], c[3], p);
    points.push_back(p);
  }
}

// ------------------------------------------------------------------------------------------ PLY

struct Ply_property
{
  std::string name;
  bool list = false;
  int size = 0;            // bytes of the value (or of the list items)
  bool is_float = false;   // float / double (of the value or the items)
  bool is_signed = false;
  int count_size = 0;      // lists: bytes of the count
  bool count_signed = false;
};

struct Ply_element
{
  std::string name;
  std::uint64_t count = 0;
  std::size_t line = 0;
  std::vector<Ply_property> properties;
};

// The PLY scalar types CGAL's reader knows (CGAL/IO/PLY/PLY_reader.h); false for any other.
CGAL_BOF_INLINE bool ply_scalar_type(const std::string& type, int& size, bool& is_float, bool& is_signed);

// Checks that CGAL's PLY reader can read `file` without an unbounded allocation, an endless loop
// or an assertion: a well-formed header (with end_header), elements whose properties all have a
// PLY type, vertex coordinates x, y, z of type float or double, and a body holding every value the
// header announces, with list lengths within the type of their count and the rest of the file.
// Returns the reason of the first problem, or an empty string.
CGAL_BOF_INLINE std::string check_ply_structure(const std::string& file);

} // namespace internal
} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Preparation/internal/mesh_file_checks_impl.h>
#endif

#endif // CGAL_BOF_PREPARATION_INTERNAL_MESH_FILE_CHECKS_H
