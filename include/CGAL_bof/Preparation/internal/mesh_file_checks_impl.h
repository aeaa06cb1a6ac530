// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_PREPARATION_INTERNAL_MESH_FILE_CHECKS_IMPL_H
#define CGAL_BOF_PREPARATION_INTERNAL_MESH_FILE_CHECKS_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Preparation/internal/mesh_file_checks.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Preparation/internal/mesh_file_checks.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE bool read_whole_file(const std::string& file, std::string& bytes)
{
  std::ifstream in(file, std::ios::binary);
  if(!in) return false;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  bytes = buffer.str();
  return static_cast<bool>(in) || in.eof();
}

CGAL_BOF_INLINE void split_tokens(const char* begin, const char* end, std::vector<std::pair<const char*, const char*>>& out,
                         bool comments)
{
  out.clear();
  const char* p = begin;
  while(p < end)
  {
    while(p < end && is_blank_char(*p)) ++p;
    if(p == end || (comments && *p == '#')) break;
    const char* q = p;
    while(q < end && !is_blank_char(*q) && !(comments && *q == '#')) ++q;
    out.emplace_back(p, q);
    p = q;
  }
}

CGAL_BOF_INLINE std::string token_text(const std::pair<const char*, const char*>& t, std::size_t max_length)
{
  std::string s(t.first, t.second);
  if(s.size() > max_length) s = s.substr(0, max_length) + "...";
  return "'" + s + "'";
}

CGAL_BOF_INLINE bool parse_unsigned_token(const char* b, const char* e, std::uint64_t max, std::uint64_t& value)
{
  if(b == e) return false;
  std::uint64_t v = 0;
  for(const char* p = b; p < e; ++p)
  {
    if(*p < '0' || *p > '9') return false;
    const std::uint64_t d = static_cast<std::uint64_t>(*p - '0');
    if(v > (max - d) / 10) return false;
    v = 10 * v + d;
  }
  value = v;
  return true;
}

CGAL_BOF_INLINE bool parse_signed_token(const char* b, const char* e, std::int64_t min, std::int64_t max, std::int64_t& value)
{
  bool negative = false;
  if(b < e && (*b == '-' || *b == '+')) { negative = *b == '-'; ++b; }
  std::uint64_t magnitude = 0;
  const std::uint64_t bound = negative ? static_cast<std::uint64_t>(-(min + 1)) + 1 : static_cast<std::uint64_t>(max);
  if(!parse_unsigned_token(b, e, bound, magnitude)) return false;
  value = negative ? (magnitude == 0 ? 0 : -static_cast<std::int64_t>(magnitude - 1) - 1) : static_cast<std::int64_t>(magnitude);
  return true;
}

CGAL_BOF_INLINE bool parse_double_token(const char* b, const char* e, double& value)
{
  if(b == e) return false;
  bool negative = false;
  if(*b == '+' || *b == '-')
  {
    negative = *b == '-';
    ++b;
    if(b == e || *b == '+' || *b == '-') return false;
  }
  double v = 0;
  const std::from_chars_result r = std::from_chars(b, e, v, std::chars_format::general);
  if(r.ptr != e) return false;
  if(r.ec == std::errc::result_out_of_range)
  {
    // from_chars leaves `v` unchanged; tell overflow from underflow by the decimal exponent.
    long exponent = 0;
    const char* mark = b;
    while(mark < e && *mark != 'e' && *mark != 'E') ++mark;
    if(mark < e)
    {
      std::int64_t x = 0;
      exponent = parse_signed_token(mark + 1, e, -1000000000, 1000000000, x) ? static_cast<long>(x) : 0;
    }
    const char* first_digit = b;
    while(first_digit < mark && (*first_digit == '0' || *first_digit == '.')) ++first_digit;
    long leading = 0; // digits before the point, or minus the zeros after it
    {
      const char* dot = b;
      while(dot < mark && *dot != '.') ++dot;
      leading = first_digit < dot ? static_cast<long>(dot - first_digit) : -static_cast<long>(first_digit - dot);
    }
    v = exponent + leading > 0 ? std::numeric_limits<double>::infinity() : 0.0;
  }
  else if(r.ec != std::errc())
    return false;
  value = negative ? -v : v;
  return true;
}

CGAL_BOF_INLINE void read_off_soup_coordinates(const std::string& file, std::vector<std::array<double, 4>>& xyzw,
                                               std::vector<std::vector<std::size_t>>& polygons)
{
  std::string bytes;
  if(!read_whole_file(file, bytes)) throw Invalid_input(file, "cannot read the file");
  const char* const data = bytes.data();
  const char* const end = data + bytes.size();
  typedef std::pair<const char*, const char*> Token;
  std::vector<Token> tokens;

  // Cursor over the lines of the ASCII part.
  const char* line_begin = data;
  std::size_t line_number = 0;
  auto next_line = [&](const char*& b, const char*& e) -> bool {
    if(line_begin >= end) return false;
    b = line_begin;
    e = static_cast<const char*>(std::memchr(b, '\n', static_cast<std::size_t>(end - b)));
    if(e == nullptr) e = end;
    line_begin = e + 1;
    ++line_number;
    return true;
  };
  // The next line holding a token (comments and blank lines skipped), split into `tokens`.
  auto next_nonblank = [&]() -> bool {
    const char *b, *e;
    while(next_line(b, e))
    {
      split_tokens(b, e, tokens, true);
      if(!tokens.empty()) return true;
    }
    return false;
  };
  auto at = [&]() { return "line " + std::to_string(line_number) + ": "; };

  // Header keyword.
  if(!next_nonblank()) throw Invalid_input(file, "the file holds only comments or white space (expected the OFF header)");
  const std::string keyword(tokens[0].first, tokens[0].second);
  bool textures = false, colors = false, normals = false, homogeneous = false, dimensional = false;
  {
    std::size_t j = 0;
    if(keyword.compare(j, 2, "ST") == 0) { textures = true; j += 2; }
    if(j < keyword.size() && keyword[j] == 'C') { colors = true; ++j; }
    if(j < keyword.size() && keyword[j] == 'N') { normals = true; ++j; }
    if(j < keyword.size() && keyword[j] == '4') { homogeneous = true; ++j; }
    if(j < keyword.size() && keyword[j] == 'n') { dimensional = true; ++j; }
    if(keyword.substr(j) != "OFF")
      throw Invalid_input(file, at() + "expected the OFF header ([ST][C][N][4][n]OFF), found " + token_text(tokens[0]));
  }
  // The numbers of the header, which may follow the keyword on its line or come on the next lines.
  std::size_t t = 1;
  bool binary = false;
  auto header_token = [&](const char* what) -> Token {
    while(t >= tokens.size())
    {
      if(!next_nonblank()) throw Invalid_input(file, "the OFF header ends before " + std::string(what) + " (truncated file?)");
      t = 0;
    }
    return tokens[t++];
  };
  {
    // BINARY comes right after the keyword (CGAL also accepts it on the next line).
    Token first = header_token("the number of vertices");
    if(std::string(first.first, first.second) == "BINARY") binary = true;
    else --t;
  }

  std::uint64_t nv = 0, nf = 0, dimension = 3;
  std::size_t pos = 0; // binary: offset of the data
  if(binary)
  {
    // The data start after the end of the line holding BINARY (the rest of that line is ignored).
    pos = static_cast<std::size_t>((line_begin < end ? line_begin : end) - data);
    if(normals || colors || textures)
      throw Invalid_input(file, "binary OFF with normals, colors or texture coordinates (" + keyword +
                                    ") is not supported; convert the file to ASCII OFF");
    const std::size_t words = dimensional ? 4 : 3;
    if(bytes.size() < pos + 4 * words) throw Invalid_input(file, "the binary OFF header is truncated");
    const unsigned char* p = reinterpret_cast<const unsigned char*>(data + pos);
    std::int32_t v[4];
    for(std::size_t i = 0; i < words; ++i) v[i] = static_cast<std::int32_t>(read_be32(p + 4 * i));
    pos += 4 * words;
    std::size_t i = 0;
    if(dimensional) dimension = v[i] < 0 ? 0 : static_cast<std::uint64_t>(v[i]), ++i;
    if(v[i] < 0 || v[i + 1] < 0)
      throw Invalid_input(file, "the binary OFF header announces a negative number of vertices or faces");
    nv = static_cast<std::uint64_t>(v[i]);
    nf = static_cast<std::uint64_t>(v[i + 1]);
  }
  else
  {
    std::uint64_t* targets[3] = {&dimension, &nv, &nf};
    const char* names[3] = {"the dimension", "the number of vertices", "the number of faces"};
    for(int k = dimensional ? 0 : 1; k < 3; ++k)
    {
      const Token tk = header_token(names[k]);
      if(!parse_unsigned_token(tk.first, tk.second, std::uint64_t(1) << 40, *targets[k]))
        throw Invalid_input(file, at() + names[k] + " in the OFF header is " + token_text(tk) +
                                      ", not a non-negative integer");
    }
    // The number of edges (ignored) may follow on the line of the number of faces.
    if(t < tokens.size())
    {
      std::uint64_t ne = 0;
      if(!parse_unsigned_token(tokens[t].first, tokens[t].second, std::uint64_t(1) << 40, ne))
        throw Invalid_input(file, at() + "the number of edges in the OFF header is " + token_text(tokens[t]) +
                                      ", not a non-negative integer");
      if(t + 1 < tokens.size())
        throw Invalid_input(file, at() + "unexpected " + token_text(tokens[t + 1]) + " after the counts of the OFF header");
    }
  }
  if(dimension != 3)
    throw Invalid_input(file, "nOFF of dimension " + std::to_string(dimension) + " (only dimension 3 is supported)");
  // Every vertex and face takes some bytes: a header announcing more than the file can hold is
  // refused before anything is allocated.
  const std::size_t coordinates = homogeneous ? 4 : 3;
  const long double min_vertex = binary ? 4.0L * coordinates : 2.0L * coordinates;  // "0 0 0\n"
  const long double min_face = binary ? 8.0L : 2.0L;                                 // "0\n"
  if(min_vertex * nv + min_face * nf > static_cast<long double>(bytes.size() - pos))
    throw Invalid_input(file, "the OFF header announces " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                                  " faces, more than a file of " + std::to_string(bytes.size()) +
                                  " bytes can hold (truncated file?)");

  xyzw.clear();
  polygons.clear();
  xyzw.reserve(static_cast<std::size_t>(nv));
  polygons.reserve(static_cast<std::size_t>(nf));
  auto add_point = [&](double x, double y, double z, double w, const std::string& where) {
    if(w == 0) throw Invalid_input(file, where + "vertex " + std::to_string(xyzw.size()) + " has the homogeneous coordinate w = 0");
    xyzw.push_back({{x, y, z, w}});
  };

  if(binary)
  {
    const unsigned char* p = reinterpret_cast<const unsigned char*>(data);
    for(std::uint64_t i = 0; i < nv; ++i)
    {
      const float x = read_be_float(p + pos), y = read_be_float(p + pos + 4), z = read_be_float(p + pos + 8);
      const float w = homogeneous ? read_be_float(p + pos + 12) : 1.0f;
      pos += 4 * coordinates;
      add_point(x, y, z, w, std::string());
    }
    for(std::uint64_t f = 0; f < nf; ++f)
    {
      const std::string face = "face " + std::to_string(f) + ": ";
      if(bytes.size() - pos < 4) throw Invalid_input(file, face + "the file ends before it (truncated file?)");
      const std::int32_t degree = static_cast<std::int32_t>(read_be32(p + pos));
      pos += 4;
      if(degree < 0) throw Invalid_input(file, face + "negative number of vertices " + std::to_string(degree));
      if(static_cast<std::uint64_t>(degree) > (bytes.size() - pos) / 4)
        throw Invalid_input(file, face + "announces " + std::to_string(degree) +
                                      " vertices, more than the rest of the file holds (truncated file?)");
      std::vector<std::size_t> polygon(static_cast<std::size_t>(degree));
      for(std::size_t k = 0; k < polygon.size(); ++k, pos += 4)
      {
        const std::int32_t index = static_cast<std::int32_t>(read_be32(p + pos));
        if(index < 0 || static_cast<std::uint64_t>(index) >= nv)
          throw Invalid_input(file, face + "vertex index " + std::to_string(index) + " is out of range (the file has " +
                                        std::to_string(nv) + " vertices)");
        polygon[k] = static_cast<std::size_t>(index);
      }
      if(bytes.size() - pos < 4) throw Invalid_input(file, face + "the file ends before its color count (truncated file?)");
      const std::int32_t ncolors = static_cast<std::int32_t>(read_be32(p + pos));
      pos += 4;
      if(ncolors < 0 || ncolors > 4)
        throw Invalid_input(file, face + "color count " + std::to_string(ncolors) + " (expected 0 to 4)");
      if(bytes.size() - pos < 4 * static_cast<std::size_t>(ncolors))
        throw Invalid_input(file, face + "the file ends in its color (truncated file?)");
      pos += 4 * static_cast<std::size_t>(ncolors);
      polygons.push_back(std::move(polygon));
    }
    return;
  }

  for(std::uint64_t i = 0; i < nv; ++i)
  {
    if(!next_nonblank())
      throw Invalid_input(file, "the file ends after " + std::to_string(i) + " of the " + std::to_string(nv) +
                                    " vertices announced by the header (truncated file?)");
    if(tokens.size() < coordinates)
      throw Invalid_input(file, at() + "vertex " + std::to_string(i) + " has " + std::to_string(tokens.size()) +
                                    " numbers, expected at least " + std::to_string(coordinates) + " coordinates");
    double c[4] = {0, 0, 0, 1};
    for(std::size_t k = 0; k < coordinates; ++k)
      if(!parse_double_token(tokens[k].first, tokens[k].second, c[k]))
        throw Invalid_input(file, at() + "coordinate " + std::to_string(k) + " of vertex " + std::to_string(i) + " is " +
                                      token_text(tokens[k]) + ", not a number");
    add_point(c[0], c[1], c[2], c[3], at());
  }
  for(std::uint64_t f = 0; f < nf; ++f)
  {
    if(!next_nonblank())
      throw Invalid_input(file, "the file ends after " + std::to_string(f) + " of the " + std::to_string(nf) +
                                    " faces announced by the header (truncated file?)");
    std::uint64_t degree = 0;
    if(!parse_unsigned_token(tokens[0].first, tokens[0].second, std::uint64_t(1) << 40, degree))
      throw Invalid_input(file, at() + "face " + std::to_string(f) + ": the number of vertices is " +
                                    token_text(tokens[0]) + ", not a non-negative integer");
    if(degree + 1 > tokens.size())
      throw Invalid_input(file, at() + "face " + std::to_string(f) + " announces " + std::to_string(degree) +
                                    " vertices but its line lists " + std::to_string(tokens.size() - 1) + " numbers");
    std::vector<std::size_t> polygon(static_cast<std::size_t>(degree));
    for(std::size_t k = 0; k < polygon.size(); ++k)
    {
      std::uint64_t index = 0;
      const Token& tk = tokens[k + 1];
      if(!parse_unsigned_token(tk.first, tk.second, std::numeric_limits<std::uint64_t>::max(), index))
        throw Invalid_input(file, at() + "face " + std::to_string(f) + ": vertex index " + token_text(tk) +
                                      " is not a non-negative integer");
      if(index >= nv)
        throw Invalid_input(file, at() + "face " + std::to_string(f) + " refers to vertex " + std::to_string(index) +
                                      " but the file has only " + std::to_string(nv) + " vertices");
      polygon[k] = static_cast<std::size_t>(index);
    }
    polygons.push_back(std::move(polygon));
  }
}

CGAL_BOF_INLINE bool ply_scalar_type(const std::string& type, int& size, bool& is_float, bool& is_signed)
{
  struct T { const char* a; const char* b; int size; bool f; bool s; };
  static const T types[] = {{"char", "int8", 1, false, true},     {"uchar", "uint8", 1, false, false},
                            {"short", "int16", 2, false, true},   {"ushort", "uint16", 2, false, false},
                            {"int", "int32", 4, false, true},     {"uint", "uint32", 4, false, false},
                            {"float", "float32", 4, true, true},  {"double", "float64", 8, true, true}};
  for(const T& t : types)
    if(type == t.a || type == t.b) { size = t.size; is_float = t.f; is_signed = t.s; return true; }
  return false;
}

CGAL_BOF_INLINE std::string check_ply_structure(const std::string& file)
{
  std::string bytes;
  if(!read_whole_file(file, bytes)) return "cannot read the file";
  const char* const data = bytes.data();
  const char* const end = data + bytes.size();
  typedef std::pair<const char*, const char*> Token;
  std::vector<Token> tokens;
  std::vector<Ply_element> elements;
  int format = -1; // 0 ascii, 1 binary little endian, 2 binary big endian
  const char* line_begin = data;
  std::size_t line_number = 0;
  bool header_done = false;
  auto at = [&]() { return "line " + std::to_string(line_number) + ": "; };
  while(line_begin < end)
  {
    const char* e = static_cast<const char*>(std::memchr(line_begin, '\n', static_cast<std::size_t>(end - line_begin)));
    if(e == nullptr) e = end;
    split_tokens(line_begin, e, tokens, false);
    line_begin = e + 1;
    ++line_number;
    auto word = [&](std::size_t i) { return i < tokens.size() ? std::string(tokens[i].first, tokens[i].second) : std::string(); };
    if(line_number == 1)
    {
      if(word(0) != "ply") return "line 1: expected the PLY signature 'ply'";
      continue;
    }
    if(line_number == 2)
    {
      const std::string f = word(1);
      if(word(0) != "format" || tokens.size() < 3) return "line 2: expected 'format <ascii|binary_little_endian|binary_big_endian> 1.0'";
      if(f == "ascii") format = 0;
      else if(f == "binary_little_endian") format = 1;
      else if(f == "binary_big_endian") format = 2;
      else return "line 2: unknown PLY format " + token_text(tokens[1]);
      continue;
    }
    if(tokens.empty()) return at() + "empty line in the PLY header";
    const std::string keyword = word(0);
    if(keyword == "end_header") { header_done = true; break; }
    if(keyword == "element")
    {
      Ply_element el;
      el.name = word(1);
      el.line = line_number;
      if(tokens.size() < 3 || !parse_unsigned_token(tokens[2].first, tokens[2].second, std::uint64_t(1) << 48, el.count))
        return at() + "expected 'element <name> <count>' with a non-negative count, found '" +
               std::string(tokens[0].first, tokens.back().second).substr(0, 80) + "'";
      elements.push_back(el);
    }
    else if(keyword == "property")
    {
      if(elements.empty()) return at() + "a property is declared before any element";
      Ply_property p;
      if(word(1) == "list")
      {
        bool count_float = false;
        if(tokens.size() < 5) return at() + "expected 'property list <count type> <item type> <name>'";
        if(!ply_scalar_type(word(2), p.count_size, count_float, p.count_signed) || count_float)
          return at() + "the list count type " + token_text(tokens[2]) + " is not an integer PLY type";
        if(!ply_scalar_type(word(3), p.size, p.is_float, p.is_signed))
          return at() + "unknown PLY type " + token_text(tokens[3]);
        p.list = true;
        p.name = word(4);
      }
      else
      {
        if(tokens.size() < 3) return at() + "expected 'property <type> <name>'";
        if(!ply_scalar_type(word(1), p.size, p.is_float, p.is_signed)) return at() + "unknown PLY type " + token_text(tokens[1]);
        p.name = word(2);
      }
      Ply_element& el = elements.back();
      const bool vertex = el.name == "vertex" || el.name == "vertices";
      if(vertex && (p.name == "x" || p.name == "y" || p.name == "z") && (p.list || !p.is_float))
        return at() + "the vertex coordinate '" + p.name + "' must be of type float or double";
      if(el.name == "halfedge" && (p.name == "source" || p.name == "target") && (p.list || p.is_float || p.is_signed || p.size != 4))
        return at() + "the halfedge property '" + p.name + "' must be of type uint";
      el.properties.push_back(p);
    }
    // "comment", "obj_info" and unknown keywords are ignored, as CGAL does.
  }
  if(format < 0) return "the PLY header has no format line";
  if(!header_done) return "the PLY header has no end_header line (truncated file?)";
  for(const Ply_element& el : elements)
    if(el.count > 0 && el.properties.empty())
      return "line " + std::to_string(el.line) + ": element '" + el.name + "' announces " + std::to_string(el.count) +
             " items but has no property";

  // Walk the body as CGAL will read it.
  std::size_t pos = static_cast<std::size_t>((line_begin < end ? line_begin : end) - data);
  if(format != 0)
  {
    auto read_count = [&](const Ply_property& p, std::int64_t& value) {
      unsigned char b[4] = {0, 0, 0, 0};
      for(int i = 0; i < p.count_size; ++i)
        b[i] = static_cast<unsigned char>(data[pos + (format == 1 ? i : p.count_size - 1 - i)]);
      std::uint32_t u = std::uint32_t(b[0]) | (std::uint32_t(b[1]) << 8) | (std::uint32_t(b[2]) << 16) | (std::uint32_t(b[3]) << 24);
      if(p.count_signed && p.count_size < 4 && (u >> (8 * p.count_size - 1)) != 0) u |= ~((std::uint32_t(1) << (8 * p.count_size)) - 1);
      value = p.count_signed ? static_cast<std::int64_t>(static_cast<std::int32_t>(u)) : static_cast<std::int64_t>(u);
      pos += static_cast<std::size_t>(p.count_size);
    };
    for(const Ply_element& el : elements)
      for(std::uint64_t i = 0; i < el.count; ++i)
        for(const Ply_property& p : el.properties)
        {
          const std::string where = "element '" + el.name + "' item " + std::to_string(i) + ", property '" + p.name + "': ";
          if(!p.list)
          {
            if(bytes.size() - pos < static_cast<std::size_t>(p.size)) return where + "the file ends here (truncated file?)";
            pos += static_cast<std::size_t>(p.size);
            continue;
          }
          if(bytes.size() - pos < static_cast<std::size_t>(p.count_size)) return where + "the file ends here (truncated file?)";
          std::int64_t n = 0;
          read_count(p, n);
          if(n < 0) return where + "negative list length " + std::to_string(n);
          if(static_cast<std::uint64_t>(n) > (bytes.size() - pos) / static_cast<std::size_t>(p.size))
            return where + "list length " + std::to_string(n) + " exceeds the rest of the file (truncated file?)";
          pos += static_cast<std::size_t>(n) * static_cast<std::size_t>(p.size);
        }
    return std::string();
  }

  // ASCII: every value is one whitespace-separated token that parses entirely as its type, so
  // that CGAL's stream extraction reads exactly the same tokens.
  auto next_token = [&](Token& tk) -> bool {
    while(pos < bytes.size() && std::isspace(static_cast<unsigned char>(data[pos]))) ++pos;
    if(pos >= bytes.size()) return false;
    const std::size_t b = pos;
    while(pos < bytes.size() && !std::isspace(static_cast<unsigned char>(data[pos]))) ++pos;
    tk = Token(data + b, data + pos);
    return true;
  };
  auto value_ok = [](const Token& tk, int size, bool is_float, bool is_signed) {
    if(is_float)
    {
      double d;
      return parse_double_token(tk.first, tk.second, d);
    }
    const int bits = 8 * size;
    std::int64_t v;
    if(is_signed) return parse_signed_token(tk.first, tk.second, -(std::int64_t(1) << (bits - 1)), (std::int64_t(1) << (bits - 1)) - 1, v);
    std::uint64_t u;
    return parse_unsigned_token(tk.first, tk.second, (std::uint64_t(1) << bits) - 1, u);
  };
  Token tk;
  for(const Ply_element& el : elements)
    for(std::uint64_t i = 0; i < el.count; ++i)
      for(const Ply_property& p : el.properties)
      {
        const std::string where = "element '" + el.name + "' item " + std::to_string(i) + ", property '" + p.name + "': ";
        if(!next_token(tk)) return where + "the file ends here (truncated file?)";
        if(!p.list)
        {
          if(!value_ok(tk, p.size, p.is_float, p.is_signed))
            return where + token_text(tk) + " is not a value of the declared type";
          continue;
        }
        const int bits = 8 * p.count_size - (p.count_signed ? 1 : 0);
        std::uint64_t n = 0;
        if(!parse_unsigned_token(tk.first, tk.second, (std::uint64_t(1) << bits) - 1, n))
          return where + "the list length " + token_text(tk) + " is not a non-negative integer of the declared type";
        if(n > (bytes.size() - pos) / 2 + 1)
          return where + "list length " + std::to_string(n) + " exceeds the rest of the file (truncated file?)";
        for(std::uint64_t k = 0; k < n; ++k)
        {
          if(!next_token(tk)) return where + "the file ends inside the list (truncated file?)";
          if(!value_ok(tk, p.size, p.is_float, p.is_signed))
            return where + token_text(tk) + " is not a value of the declared type";
        }
      }
  return std::string();
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_PREPARATION_INTERNAL_MESH_FILE_CHECKS_IMPL_H
