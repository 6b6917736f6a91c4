// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tolerant parsers of OFF, OBJ, PLY and STL into points + polygons (undocumented machinery of
// read_polygon_soup_file.h). Every parser works on the whole file held in memory, checks every
// bound, never trusts a count from a header for an allocation, and returns an error code with
// the line (or element) where parsing stopped.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_SOUP_READERS_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_SOUP_READERS_H

#include <CGAL/Polycube_cross_param/Mesh_defect.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {

using Soup_point = std::array<double, 3>;
using Soup_polygon = std::vector<std::size_t>;
constexpr std::size_t soup_invalid_index = (std::numeric_limits<std::size_t>::max)();

struct Soup_reader_result
{
  bool ok = true;
  Mesh_defect code = Mesh_defect::malformed_file;
  std::string where;
  std::string format;
  std::vector<std::string> notes;
  std::size_t welded = 0;
};

inline Soup_reader_result soup_fail(Soup_reader_result r, Mesh_defect code, const std::string& where)
{
  r.ok = false;
  r.code = code;
  r.where = where;
  return r;
}

inline std::string to_lower(std::string s)
{
  for(char& c : s)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v' || c == '\n'; }

inline std::string_view trim(std::string_view s)
{
  while(!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while(!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// Removes a '#' comment up to the end of the line.
inline std::string_view strip_comment(std::string_view s)
{
  const std::size_t h = s.find('#');
  return h == std::string_view::npos ? s : s.substr(0, h);
}

// Takes the next whitespace-separated token of `s` into `tok`; false at the end.
inline bool next_token(std::string_view& s, std::string_view& tok)
{
  std::size_t i = 0;
  while(i < s.size() && is_space(s[i])) ++i;
  if(i == s.size()) { s = std::string_view(); return false; }
  std::size_t j = i;
  while(j < s.size() && !is_space(s[j])) ++j;
  tok = s.substr(i, j - i);
  s.remove_prefix(j);
  return true;
}

// Quoted token for messages (bounded length: the token may be binary garbage).
inline std::string quote(std::string_view tok)
{
  std::string out = "'";
  for(std::size_t i = 0; i < tok.size() && i < 24; ++i) {
    const unsigned char c = static_cast<unsigned char>(tok[i]);
    out += (c >= 32 && c < 127) ? static_cast<char>(c) : '?';
  }
  if(tok.size() > 24) out += "...";
  return out + "'";
}

// Locale-independent number parsing; accepts a leading '+', "nan" and "inf".
inline bool parse_double(std::string_view tok, double& v)
{
  if(!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  if(tok.empty()) return false;
  const char* b = tok.data();
  const char* e = b + tok.size();
  const auto res = std::from_chars(b, e, v, std::chars_format::general);
  return res.ec == std::errc() && res.ptr == e;
}

inline bool parse_integer(std::string_view tok, long long& v)
{
  if(!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  if(tok.empty()) return false;
  const char* b = tok.data();
  const char* e = b + tok.size();
  const auto res = std::from_chars(b, e, v);
  return res.ec == std::errc() && res.ptr == e;
}

// Iterates over the lines of a text buffer, with 1-based line numbers, without the '\r'.
class Line_cursor
{
public:
  explicit Line_cursor(std::string_view s) : s_(s) {}
  bool next(std::string_view& line)
  {
    if(pos_ >= s_.size()) return false;
    std::size_t e = s_.find('\n', pos_);
    if(e == std::string_view::npos) e = s_.size();
    line = s_.substr(pos_, e - pos_);
    if(!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = e + 1;
    ++line_;
    return true;
  }
  std::size_t line() const { return line_; }
  std::size_t position() const { return pos_; }

private:
  std::string_view s_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
};

inline std::string at_line(std::size_t l) { return "line " + std::to_string(l); }

// A bound on how many elements a buffer can hold: header counts are never trusted for allocation.
inline std::size_t reserve_bound(std::size_t announced, std::size_t bytes, std::size_t min_bytes_per_item)
{
  return (std::min)(announced, bytes / (std::max<std::size_t>)(min_bytes_per_item, 1) + 1);
}

// ------------------------------------------------------------------------------------ OFF

inline Soup_reader_result read_off(const std::string& bytes, std::vector<Soup_point>& points,
                                   std::vector<Soup_polygon>& polygons)
{
  Soup_reader_result r;
  r.format = "OFF";
  Line_cursor lc(bytes);
  std::string_view line;
  auto next_content_line = [&](std::string_view& out) {
    std::string_view l;
    while(lc.next(l)) {
      l = trim(strip_comment(l));
      if(!l.empty()) { out = l; return true; }
    }
    return false;
  };
  if(!next_content_line(line))
    return soup_fail(r, Mesh_defect::truncated_file, "no OFF header (only comments or blank lines)");
  // A line cut short is a truncation when nothing but blanks and comments follows it.
  auto at_end = [&]() {
    Line_cursor probe_cursor = lc;
    std::string_view l;
    while(probe_cursor.next(l))
      if(!trim(strip_comment(l)).empty()) return false;
    return true;
  };

  std::string_view tok;
  next_token(line, tok);
  // Header: [ST][C][N][4][n]OFF
  std::string_view h = tok;
  int dim = 3;
  if(h.substr(0, 2) == "ST") h.remove_prefix(2);
  if(!h.empty() && h.front() == 'C') h.remove_prefix(1);
  if(!h.empty() && h.front() == 'N') h.remove_prefix(1);
  if(!h.empty() && h.front() == '4') { dim = 4; h.remove_prefix(1); }
  if(!h.empty() && h.front() == 'n')
    return soup_fail(r, Mesh_defect::unknown_format, at_line(lc.line()) + ": nOFF (arbitrary dimension) is not supported");
  if(h != "OFF")
    return soup_fail(r, Mesh_defect::malformed_file,
                     at_line(lc.line()) + ": expected an OFF header, found " + quote(tok));
  r.format = std::string(tok);

  // The counts may follow the header on the same line.
  std::string_view rest = line;
  std::string_view probe = rest, first;
  if(next_token(probe, first) && first == "BINARY")
    return soup_fail(r, Mesh_defect::unknown_format, "binary OFF is not supported");
  if(bytes.find('\0') != std::string::npos)
    return soup_fail(r, Mesh_defect::malformed_file, "binary data in an OFF text file");
  if(trim(rest).empty() && !next_content_line(rest))
    return soup_fail(r, Mesh_defect::truncated_file, "the file ends after the OFF header (no vertex/face counts)");
  long long counts[2] = {0, 0};
  for(int i = 0; i < 2; ++i) {
    if(!next_token(rest, tok))
      return soup_fail(r, Mesh_defect::malformed_file, at_line(lc.line()) + ": expected the vertex and face counts");
    if(!parse_integer(tok, counts[i]) || counts[i] < 0)
      return soup_fail(r, Mesh_defect::malformed_file, at_line(lc.line()) + ": invalid count " + quote(tok));
  }
  const std::size_t nv = static_cast<std::size_t>(counts[0]);
  const std::size_t nf = static_cast<std::size_t>(counts[1]);
  points.reserve(reserve_bound(nv, bytes.size(), 6));
  polygons.reserve(reserve_bound(nf, bytes.size(), 8));

  for(std::size_t i = 0; i < nv; ++i) {
    if(!next_content_line(line))
      return soup_fail(r, Mesh_defect::truncated_file,
                       "the file ends at vertex " + std::to_string(i) + " of " + std::to_string(nv));
    double c[4] = {0, 0, 0, 1};
    for(int k = 0; k < dim; ++k) {
      if(!next_token(line, tok))
        return soup_fail(r, at_end() ? Mesh_defect::truncated_file : Mesh_defect::malformed_file,
                         at_line(lc.line()) + ": vertex " + std::to_string(i) + " has fewer than " + std::to_string(dim) + " coordinates");
      if(!parse_double(tok, c[k]))
        return soup_fail(r, Mesh_defect::malformed_file,
                         at_line(lc.line()) + ": vertex " + std::to_string(i) + ": cannot parse coordinate " + quote(tok));
    }
    if(dim == 4) {
      if(c[3] == 0.0) c[0] = c[1] = c[2] = std::numeric_limits<double>::quiet_NaN(); // a point at infinity
      else { c[0] /= c[3]; c[1] /= c[3]; c[2] /= c[3]; }
    }
    points.push_back({c[0], c[1], c[2]});
  }
  for(std::size_t i = 0; i < nf; ++i) {
    if(!next_content_line(line))
      return soup_fail(r, Mesh_defect::truncated_file,
                       "the file ends at face " + std::to_string(i) + " of " + std::to_string(nf));
    long long n = 0;
    next_token(line, tok);
    if(!parse_integer(tok, n) || n < 0)
      return soup_fail(r, Mesh_defect::malformed_file,
                       at_line(lc.line()) + ": face " + std::to_string(i) + ": invalid corner count " + quote(tok));
    Soup_polygon poly;
    poly.reserve(static_cast<std::size_t>((std::min)(n, 16LL)));
    for(long long k = 0; k < n; ++k) {
      long long idx = 0;
      if(!next_token(line, tok))
        return soup_fail(r, at_end() ? Mesh_defect::truncated_file : Mesh_defect::malformed_file,
                         at_line(lc.line()) + ": face " + std::to_string(i) + " announces " + std::to_string(n) +
                         " corners but has " + std::to_string(k));
      if(!parse_integer(tok, idx))
        return soup_fail(r, Mesh_defect::malformed_file,
                         at_line(lc.line()) + ": face " + std::to_string(i) + ": cannot parse index " + quote(tok));
      poly.push_back(idx < 0 ? soup_invalid_index : static_cast<std::size_t>(idx));
    }
    polygons.push_back(std::move(poly));
  }
  return r;
}

// ------------------------------------------------------------------------------------ OBJ

inline Soup_reader_result read_obj(const std::string& bytes, std::vector<Soup_point>& points,
                                   std::vector<Soup_polygon>& polygons)
{
  Soup_reader_result r;
  r.format = "OBJ";
  Line_cursor lc(bytes);
  std::string_view raw;
  std::string joined;
  std::size_t n_lines = 0, n_points = 0, n_unknown = 0, first_unknown_line = 0;
  std::string first_unknown;
  while(lc.next(raw)) {
    if(raw.find('\0') != std::string_view::npos)
      return soup_fail(r, Mesh_defect::malformed_file, at_line(lc.line()) + ": binary data in an OBJ text file");
    std::string_view line = raw;
    const std::size_t line_no = lc.line();
    if(!line.empty() && line.back() == '\\') { // continuation lines
      joined.assign(line.data(), line.size() - 1);
      std::string_view more;
      while(lc.next(more)) {
        if(!more.empty() && more.back() == '\\') { joined.append(more.data(), more.size() - 1); continue; }
        joined.append(" ");
        joined.append(more.data(), more.size());
        break;
      }
      line = joined;
    }
    line = trim(strip_comment(line));
    std::string_view kw;
    if(!next_token(line, kw)) continue;
    if(kw == "v") {
      double c[3];
      for(int k = 0; k < 3; ++k) {
        std::string_view tok;
        if(!next_token(line, tok))
          return soup_fail(r, Mesh_defect::malformed_file, at_line(line_no) + ": vertex with fewer than 3 coordinates");
        if(!parse_double(tok, c[k]))
          return soup_fail(r, Mesh_defect::malformed_file, at_line(line_no) + ": cannot parse coordinate " + quote(tok));
      }
      points.push_back({c[0], c[1], c[2]});
    } else if(kw == "f" || kw == "fo") {
      Soup_polygon poly;
      std::string_view tok;
      while(next_token(line, tok)) {
        const std::string_view vi = tok.substr(0, tok.find('/'));
        long long idx = 0;
        if(!parse_integer(vi, idx))
          return soup_fail(r, Mesh_defect::malformed_file, at_line(line_no) + ": cannot parse face corner " + quote(tok));
        const long long nv = static_cast<long long>(points.size());
        if(idx > 0)
          poly.push_back(static_cast<std::size_t>(idx - 1));
        else if(idx < 0 && idx >= -nv) // written so that idx = LLONG_MIN cannot overflow
          poly.push_back(static_cast<std::size_t>(nv + idx));
        else
          poly.push_back(soup_invalid_index);
      }
      polygons.push_back(std::move(poly));
    } else if(kw == "l") {
      ++n_lines;
    } else if(kw == "p") {
      ++n_points;
    } else {
      static const char* known[] = {"vt", "vn", "vp", "g", "o", "s", "usemtl", "mtllib", "maplib", "usemap",
                                    "cstype", "deg", "curv", "curv2", "surf", "parm", "trim", "hole", "scrv",
                                    "sp", "end", "con", "bevel", "c_interp", "d_interp", "lod", "shadow_obj",
                                    "trace_obj", "ctech", "stech", "bmat", "step", "mg", "call", "csh"};
      bool is_known = false;
      for(const char* k : known)
        if(kw == k) { is_known = true; break; }
      if(!is_known) {
        if(n_unknown == 0) { first_unknown = quote(kw); first_unknown_line = line_no; }
        ++n_unknown;
      }
    }
  }
  if(n_lines > 0) r.notes.push_back(std::to_string(n_lines) + " OBJ line elements (l) ignored");
  if(n_points > 0) r.notes.push_back(std::to_string(n_points) + " OBJ point elements (p) ignored");
  if(n_unknown > 0)
    r.notes.push_back(std::to_string(n_unknown) + " lines with an unknown keyword ignored (first: " + first_unknown +
                      " at line " + std::to_string(first_unknown_line) + ")");
  return r;
}

// ------------------------------------------------------------------------------------ PLY

enum class Ply_type { none, i8, u8, i16, u16, i32, u32, f32, f64 };

inline Ply_type ply_type(std::string_view s)
{
  if(s == "char" || s == "int8") return Ply_type::i8;
  if(s == "uchar" || s == "uint8") return Ply_type::u8;
  if(s == "short" || s == "int16") return Ply_type::i16;
  if(s == "ushort" || s == "uint16") return Ply_type::u16;
  if(s == "int" || s == "int32") return Ply_type::i32;
  if(s == "uint" || s == "uint32") return Ply_type::u32;
  if(s == "float" || s == "float32") return Ply_type::f32;
  if(s == "double" || s == "float64") return Ply_type::f64;
  return Ply_type::none;
}

inline std::size_t ply_size(Ply_type t)
{
  switch(t) {
  case Ply_type::i8: case Ply_type::u8: return 1;
  case Ply_type::i16: case Ply_type::u16: return 2;
  case Ply_type::i32: case Ply_type::u32: case Ply_type::f32: return 4;
  case Ply_type::f64: return 8;
  case Ply_type::none: return 0;
  }
  return 0;
}

struct Ply_property
{
  std::string name;
  bool is_list = false;
  Ply_type count_type = Ply_type::none;
  Ply_type type = Ply_type::none;
};

struct Ply_element
{
  std::string name;
  std::size_t count = 0;
  std::vector<Ply_property> properties;
};

// Reads PLY values from the body, ASCII or binary with either byte order.
class Ply_body
{
public:
  Ply_body(std::string_view body, int format) : body_(body), format_(format)
  {
    const std::uint16_t one = 1;
    unsigned char b[2];
    std::memcpy(b, &one, 2);
    const bool host_little = (b[0] == 1);
    swap_ = (format_ == 1 && !host_little) || (format_ == 2 && host_little);
  }

  // false at the end of the data or on a token that is not a number (`bad_token` tells which).
  bool read(Ply_type t, double& v)
  {
    if(format_ == 0) {
      std::string_view tok;
      if(!next_token(body_, tok)) return false;
      if(!parse_double(tok, v)) { bad_token_ = std::string(tok); return false; }
      return true;
    }
    const std::size_t n = ply_size(t);
    if(pos_ + n > body_.size()) return false;
    unsigned char b[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    std::memcpy(b, body_.data() + pos_, n);
    pos_ += n;
    if(swap_) std::reverse(b, b + n);
    switch(t) {
    case Ply_type::i8: { std::int8_t x; std::memcpy(&x, b, 1); v = x; break; }
    case Ply_type::u8: { std::uint8_t x; std::memcpy(&x, b, 1); v = x; break; }
    case Ply_type::i16: { std::int16_t x; std::memcpy(&x, b, 2); v = x; break; }
    case Ply_type::u16: { std::uint16_t x; std::memcpy(&x, b, 2); v = x; break; }
    case Ply_type::i32: { std::int32_t x; std::memcpy(&x, b, 4); v = x; break; }
    case Ply_type::u32: { std::uint32_t x; std::memcpy(&x, b, 4); v = x; break; }
    case Ply_type::f32: { float x; std::memcpy(&x, b, 4); v = x; break; }
    case Ply_type::f64: { double x; std::memcpy(&x, b, 8); v = x; break; }
    case Ply_type::none: return false;
    }
    return true;
  }

  // Bytes left (binary) or characters left (ASCII): a bound on what a list can hold.
  std::size_t remaining() const { return format_ == 0 ? body_.size() : body_.size() - pos_; }
  const std::string& bad_token() const { return bad_token_; }

private:
  std::string_view body_;
  int format_; // 0 ascii, 1 binary little endian, 2 binary big endian
  bool swap_ = false;
  std::size_t pos_ = 0;
  std::string bad_token_;
};

inline Soup_reader_result read_ply(const std::string& bytes, std::vector<Soup_point>& points,
                                   std::vector<Soup_polygon>& polygons)
{
  Soup_reader_result r;
  r.format = "PLY";
  Line_cursor lc(bytes);
  std::string_view line, tok;
  if(!lc.next(line) || trim(line) != "ply")
    return soup_fail(r, Mesh_defect::malformed_file, "line 1: missing the 'ply' magic word");
  int format = -1;
  std::vector<Ply_element> elements;
  bool end_header = false;
  while(lc.next(line)) {
    std::string_view l = line;
    if(!next_token(l, tok)) continue;
    if(tok == "end_header") { end_header = true; break; }
    if(tok == "comment" || tok == "obj_info") continue;
    if(tok == "format") {
      std::string_view f;
      next_token(l, f);
      if(f == "ascii") format = 0;
      else if(f == "binary_little_endian") format = 1;
      else if(f == "binary_big_endian") format = 2;
      else return soup_fail(r, Mesh_defect::unknown_format, at_line(lc.line()) + ": unknown PLY format " + quote(f));
      r.format = "PLY " + std::string(f);
    } else if(tok == "element") {
      Ply_element e;
      std::string_view name, count;
      long long c = 0;
      if(!next_token(l, name) || !next_token(l, count) || !parse_integer(count, c) || c < 0)
        return soup_fail(r, Mesh_defect::malformed_file, at_line(lc.line()) + ": invalid element declaration");
      e.name = std::string(name);
      e.count = static_cast<std::size_t>(c);
      elements.push_back(std::move(e));
    } else if(tok == "property") {
      if(elements.empty())
        return soup_fail(r, Mesh_defect::malformed_file, at_line(lc.line()) + ": property before any element");
      Ply_property p;
      std::string_view t, name;
      if(!next_token(l, t))
        return soup_fail(r, Mesh_defect::malformed_file, at_line(lc.line()) + ": invalid property declaration");
      if(t == "list") {
        std::string_view ct, it;
        p.is_list = true;
        if(!next_token(l, ct) || !next_token(l, it) || !next_token(l, name))
          return soup_fail(r, Mesh_defect::malformed_file, at_line(lc.line()) + ": invalid list property declaration");
        p.count_type = ply_type(ct);
        p.type = ply_type(it);
        if(p.count_type == Ply_type::none || p.type == Ply_type::none ||
           p.count_type == Ply_type::f32 || p.count_type == Ply_type::f64)
          return soup_fail(r, Mesh_defect::malformed_file, at_line(lc.line()) + ": invalid list property types");
      } else {
        p.type = ply_type(t);
        if(p.type == Ply_type::none || !next_token(l, name))
          return soup_fail(r, Mesh_defect::malformed_file, at_line(lc.line()) + ": unknown property type " + quote(t));
      }
      p.name = std::string(name);
      elements.back().properties.push_back(std::move(p));
    } else {
      return soup_fail(r, Mesh_defect::malformed_file, at_line(lc.line()) + ": unexpected header line starting with " + quote(tok));
    }
  }
  if(!end_header)
    return soup_fail(r, Mesh_defect::truncated_file, "the file ends inside the PLY header (no end_header)");
  if(format < 0)
    return soup_fail(r, Mesh_defect::malformed_file, "the PLY header has no format line");

  const std::size_t body_start = (std::min)(lc.position(), bytes.size());
  Ply_body body(std::string_view(bytes).substr(body_start), format);
  for(const Ply_element& e : elements) {
    const bool is_vertex = (e.name == "vertex");
    const bool is_face = (e.name == "face");
    int xyz[3] = {-1, -1, -1};
    int corners = -1;
    for(std::size_t k = 0; k < e.properties.size(); ++k) {
      const Ply_property& p = e.properties[k];
      if(is_vertex && !p.is_list) {
        if(p.name == "x") xyz[0] = int(k);
        if(p.name == "y") xyz[1] = int(k);
        if(p.name == "z") xyz[2] = int(k);
      }
      if(is_face && p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index")) corners = int(k);
    }
    if(is_vertex && (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0))
      return soup_fail(r, Mesh_defect::malformed_file, "the PLY vertex element has no x, y, z properties");
    if(is_face && corners < 0)
      return soup_fail(r, Mesh_defect::malformed_file, "the PLY face element has no vertex_indices list");
    if(!is_vertex && !is_face && e.count > 0)
      r.notes.push_back("PLY element '" + e.name + "' (" + std::to_string(e.count) + ") ignored");
    if(is_vertex) points.reserve(reserve_bound(e.count, bytes.size(), 6));
    if(is_face) polygons.reserve(reserve_bound(e.count, bytes.size(), 4));

    for(std::size_t i = 0; i < e.count; ++i) {
      const std::string where = "PLY element '" + e.name + "' " + std::to_string(i) + " of " + std::to_string(e.count);
      Soup_point pt = {0, 0, 0};
      Soup_polygon poly;
      for(std::size_t k = 0; k < e.properties.size(); ++k) {
        const Ply_property& p = e.properties[k];
        double v = 0;
        if(!p.is_list) {
          if(!body.read(p.type, v)) {
            if(!body.bad_token().empty())
              return soup_fail(r, Mesh_defect::malformed_file, where + ": cannot parse " + quote(body.bad_token()));
            return soup_fail(r, Mesh_defect::truncated_file, "the file ends at " + where);
          }
          for(int c = 0; c < 3; ++c)
            if(is_vertex && int(k) == xyz[c]) pt[c] = v;
          continue;
        }
        double cnt = 0;
        if(!body.read(p.count_type, cnt)) {
          if(!body.bad_token().empty())
            return soup_fail(r, Mesh_defect::malformed_file, where + ": cannot parse " + quote(body.bad_token()));
          return soup_fail(r, Mesh_defect::truncated_file, "the file ends at " + where);
        }
        if(!(cnt >= 0) || cnt != std::floor(cnt))
          return soup_fail(r, Mesh_defect::malformed_file, where + ": invalid list length");
        const std::size_t n = static_cast<std::size_t>((std::min)(cnt, 1e18));
        if(format != 0 && n > body.remaining() / (std::max<std::size_t>)(ply_size(p.type), 1))
          return soup_fail(r, Mesh_defect::truncated_file, "the file ends inside the list of " + where);
        if(format == 0 && n > body.remaining())
          return soup_fail(r, Mesh_defect::truncated_file, "the file ends inside the list of " + where);
        const bool keep = is_face && int(k) == corners;
        if(keep) poly.reserve((std::min<std::size_t>)(n, 16));
        for(std::size_t j = 0; j < n; ++j) {
          if(!body.read(p.type, v)) {
            if(!body.bad_token().empty())
              return soup_fail(r, Mesh_defect::malformed_file, where + ": cannot parse " + quote(body.bad_token()));
            return soup_fail(r, Mesh_defect::truncated_file, "the file ends inside the list of " + where);
          }
          if(keep) {
            if(!(v >= 0) || v != std::floor(v) || v >= 1.8e19)
              poly.push_back(soup_invalid_index);
            else
              poly.push_back(static_cast<std::size_t>(v));
          }
        }
      }
      if(is_vertex) points.push_back(pt);
      if(is_face) polygons.push_back(std::move(poly));
    }
  }
  return r;
}

// ------------------------------------------------------------------------------------ STL

// Merges corners whose coordinates are bit-identical (after mapping -0 to +0); NaN never merges.
class Point_welder
{
public:
  explicit Point_welder(std::vector<Soup_point>& points) : points_(points) {}

  std::size_t add(const Soup_point& p)
  {
    ++corners_;
    if(std::isnan(p[0]) || std::isnan(p[1]) || std::isnan(p[2])) {
      points_.push_back(p);
      return points_.size() - 1;
    }
    Key k;
    for(int c = 0; c < 3; ++c) {
      const double v = (p[c] == 0.0) ? 0.0 : p[c];
      std::memcpy(&k[c], &v, sizeof(double));
    }
    const auto it = index_.find(k);
    if(it != index_.end()) return it->second;
    points_.push_back(p);
    index_.emplace(k, points_.size() - 1);
    return points_.size() - 1;
  }

  std::size_t welded() const { return corners_ - points_.size(); }

private:
  using Key = std::array<std::uint64_t, 3>;
  struct Hash
  {
    std::size_t operator()(const Key& k) const
    {
      std::uint64_t h = 1469598103934665603ull;
      for(std::uint64_t x : k) { h ^= x + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2); }
      return static_cast<std::size_t>(h);
    }
  };
  std::vector<Soup_point>& points_;
  std::unordered_map<Key, std::size_t, Hash> index_;
  std::size_t corners_ = 0;
};

inline Soup_reader_result read_stl(const std::string& bytes, std::vector<Soup_point>& points,
                                   std::vector<Soup_polygon>& polygons)
{
  Soup_reader_result r;
  Point_welder welder(points);
  const std::size_t size = bytes.size();
  std::uint64_t announced = 0;
  if(size >= 84) {
    unsigned char b[4];
    std::memcpy(b, bytes.data() + 80, 4);
    announced = std::uint64_t(b[0]) | (std::uint64_t(b[1]) << 8) | (std::uint64_t(b[2]) << 16) | (std::uint64_t(b[3]) << 24);
  }
  const bool size_matches = size >= 84 && 84 + 50 * announced == size;
  const std::string_view start = trim(std::string_view(bytes).substr(0, (std::min<std::size_t>)(size, 512)));
  const bool looks_ascii = start.size() >= 5 && to_lower(std::string(start.substr(0, 5))) == "solid" &&
                           bytes.find('\0') == std::string::npos;

  if(!size_matches && looks_ascii) {
    r.format = "STL ascii";
    Line_cursor lc(bytes);
    std::string_view line, kw;
    bool in_facet = false;
    Soup_polygon poly;
    while(lc.next(line)) {
      std::string_view l = line;
      if(!next_token(l, kw)) continue;
      const std::string k = to_lower(std::string(kw));
      if(k == "solid" || k == "endsolid" || k == "outer" || k == "endloop") {
        continue;
      } else if(k == "facet") {
        if(in_facet)
          return soup_fail(r, Mesh_defect::malformed_file, at_line(lc.line()) + ": 'facet' inside a facet");
        in_facet = true;
        poly.clear();
      } else if(k == "vertex") {
        if(!in_facet)
          return soup_fail(r, Mesh_defect::malformed_file, at_line(lc.line()) + ": 'vertex' outside a facet");
        Soup_point p;
        for(int c = 0; c < 3; ++c) {
          std::string_view tok;
          if(!next_token(l, tok) || !parse_double(tok, p[c]))
            return soup_fail(r, Mesh_defect::malformed_file, at_line(lc.line()) + ": invalid vertex coordinates");
        }
        poly.push_back(welder.add(p));
      } else if(k == "endfacet") {
        if(!in_facet)
          return soup_fail(r, Mesh_defect::malformed_file, at_line(lc.line()) + ": 'endfacet' outside a facet");
        in_facet = false;
        polygons.push_back(poly);
      } else {
        return soup_fail(r, Mesh_defect::malformed_file, at_line(lc.line()) + ": unexpected keyword " + quote(kw));
      }
    }
    r.welded = welder.welded();
    if(in_facet)
      return soup_fail(r, Mesh_defect::truncated_file, "the file ends inside a facet");
    return r;
  }

  r.format = "STL binary";
  if(size < 84)
    return soup_fail(r, Mesh_defect::truncated_file, "binary STL shorter than its 84-byte header");
  if(84 + 50 * announced > size)
    return soup_fail(r, Mesh_defect::truncated_file,
                     "binary STL announces " + std::to_string(announced) + " triangles but holds " +
                     std::to_string((size - 84) / 50));
  if(84 + 50 * announced < size)
    r.notes.push_back(std::to_string(size - 84 - 50 * announced) + " trailing bytes after the last STL triangle ignored");
  polygons.reserve(static_cast<std::size_t>(announced));
  for(std::uint64_t i = 0; i < announced; ++i) {
    const char* t = bytes.data() + 84 + 50 * i + 12; // skip the normal
    Soup_polygon poly(3);
    for(int c = 0; c < 3; ++c) {
      float f[3];
      for(int k = 0; k < 3; ++k) {
        unsigned char b[4];
        std::memcpy(b, t + 12 * c + 4 * k, 4);
        const std::uint32_t u = std::uint32_t(b[0]) | (std::uint32_t(b[1]) << 8) | (std::uint32_t(b[2]) << 16) |
                                (std::uint32_t(b[3]) << 24);
        std::memcpy(&f[k], &u, 4);
      }
      poly[c] = welder.add({double(f[0]), double(f[1]), double(f[2])});
    }
    polygons.push_back(std::move(poly));
  }
  r.welded = welder.welded();
  return r;
}

} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_SOUP_READERS_H
