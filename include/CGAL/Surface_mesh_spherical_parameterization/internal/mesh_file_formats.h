// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_MESH_FILE_FORMATS_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_MESH_FILE_FORMATS_H

#include <CGAL/Surface_mesh_spherical_parameterization/IO/Mesh_file_header.h>
#include <CGAL/Surface_mesh_spherical_parameterization/validate.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace internal {

// The header of each format the tool reads, and the element sizes in its body, checked
// against the file's size: CGAL's readers allocate what a header or a face's vertex count
// says before reading what follows. Every check below guards a failure that CGAL 5.5.1 and
// 6.1.1 share (their OFF, PLY and STL readers differ only in spelling), unless it says otherwise.

typedef std::uintmax_t Bytes;
const Bytes saturated = std::numeric_limits<Bytes>::max();

inline Bytes add_sat(Bytes a, Bytes b) { return a > saturated - b ? saturated : a + b; }
inline Bytes mul_sat(Bytes a, Bytes b) { return b != 0 && a > saturated / b ? saturated : a * b; }

// A non-negative integer count as text; false if it is not one. Values past 2^64 saturate.
inline bool parse_count(const std::string& t, Bytes& value)
{
  if(t.empty()) return false;
  value = 0;
  for(char c : t)
  {
    if(c < '0' || c > '9') return false;
    value = add_sat(mul_sat(value, 10), Bytes(c - '0'));
  }
  return true;
}

inline Validation_report too_short(const IO::Mesh_file_header& h, const std::string& what)
{
  Validation_report r;
  r.vertices = std::size_t(std::min<Bytes>(h.vertices, std::numeric_limits<std::size_t>::max()));
  r.faces = std::size_t(std::min<Bytes>(h.faces, std::numeric_limits<std::size_t>::max()));
  return fail(r, ERROR_FILE_TOO_SHORT, what + "; the file has " + std::to_string(h.file_size) + " bytes");
}

inline Validation_report check_promise(const IO::Mesh_file_header& h)
{
  if(h.minimum_size <= h.file_size) return Validation_report();
  const std::string need = h.minimum_size == saturated ? "more than 2^64" : "at least " + std::to_string(h.minimum_size);
  return too_short(h, "the " + h.format + " header promises " + std::to_string(h.vertices) + " vertices and "
                      + std::to_string(h.faces) + " faces, which take " + need + " bytes");
}

inline std::string extension_of(const std::string& filename)
{
  const std::size_t dot = filename.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : filename.substr(dot + 1);
  for(char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// ---- OFF ------------------------------------------------------------------------------------

struct Off_keyword
{
  bool found = false, binary = false, dimensional = false, homogeneous = false, normals = false,
       colors = false, textures = false;
};

inline void skip_space_and_comments(std::istream& in)
{
  for(int c; (c = in.peek()) != EOF;)
  {
    if(c == '#') { std::string rest; std::getline(in, rest); }
    else if(std::isspace(c)) in.get();
    else return;
  }
}

// The keyword [ST][C][N][4][n]OFF in `word`, as CGAL's OFF scanner reads it; the header check
// and scan_off() both read it here, so that they agree on which files have one.
inline Off_keyword parse_off_keyword(const std::string& word)
{
  Off_keyword k;
  std::size_t j = 0;
  if(word.compare(j, 2, "ST") == 0) { k.textures = true; j += 2; }
  if(j < word.size() && word[j] == 'C') { k.colors = true; ++j; }
  if(j < word.size() && word[j] == 'N') { k.normals = true; ++j; }
  if(j < word.size() && word[j] == '4') { k.homogeneous = true; ++j; }
  if(j < word.size() && word[j] == 'n') { k.dimensional = true; ++j; }
  k.found = word.substr(j) == "OFF";
  return k;
}

// Reads the keyword and a following BINARY as CGAL's OFF scanner does.
inline Off_keyword read_off_keyword(std::istream& in)
{
  skip_space_and_comments(in);
  std::string word;
  while(std::isalnum(in.peek())) word.push_back(char(in.get()));
  Off_keyword k = parse_off_keyword(word);
  if(!k.found) return k;
  skip_space_and_comments(in);
  if(std::isalpha(in.peek()))
  {
    std::string next;
    while(std::isalnum(in.peek())) next.push_back(char(in.get()));
    k.binary = next == "BINARY";
    k.found = k.binary;
    std::string rest;
    std::getline(in, rest);
  }
  return k;
}

// CGAL's ASCII OFF scanner (5.5.1 and 6.1.1) reads texture coordinates at an index it never
// sets when a file has no colours, and colours past the end of short vertex lines. The package uses only
// the coordinates, so an ASCII file with the ST, C or N prefix is given to CGAL as plain
// [4][n]OFF, which takes the first numbers of each vertex line. `text` is then the file with its
// keyword replaced; false if the keyword needs no change.
inline bool plain_off_text(const std::string& filename, std::string& text)
{
  std::ifstream in(filename, std::ios::binary);
  const Off_keyword k = read_off_keyword(in);
  if(!k.found || k.binary || !(k.textures || k.colors || k.normals)) return false;
  in.clear();
  in.seekg(0);
  text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  std::size_t i = 0;  // the keyword: the first word after comments and spaces
  while(i < text.size() && (text[i] == '#' || std::isspace(static_cast<unsigned char>(text[i]))))
    i = text[i] == '#' ? text.find('\n', i) : i + 1;
  if(i >= text.size()) return false;
  std::size_t j = i;
  while(j < text.size() && std::isalnum(static_cast<unsigned char>(text[j]))) ++j;
  text.replace(i, j - i, std::string(k.homogeneous ? "4" : "") + (k.dimensional ? "n" : "") + "OFF");
  return true;
}

// CGAL's OFF header reader (5.5.1 and 6.1.1) doubles the edge count (unused, often 0) in an int:
// a signed overflow from 2^30.
inline Validation_report check_off_edges(long long edges)
{
  if(edges > -(1LL << 30) && edges < (1LL << 30)) return Validation_report();
  return fail(Validation_report(), ERROR_MALFORMED_FILE, "the OFF header's edge count " + std::to_string(edges)
                                                          + " is out of the range of CGAL's OFF reader (below 2^30; 0 will do)");
}

inline bool read_be32(std::istream& in, std::int32_t& v)
{
  unsigned char b[4];
  if(!in.read(reinterpret_cast<char*>(b), 4)) return false;
  v = std::int32_t((std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) | (std::uint32_t(b[2]) << 8) | b[3]);
  return true;
}

// Binary OFF: the counts are 32-bit big-endian integers; a vertex takes at least 12 bytes and
// a face at least 16 (its vertex count and three indices). Without per-vertex colours the
// vertex size is fixed, and each face's vertex count is checked against the bytes left.
inline Validation_report check_binary_off(std::istream& in, const Off_keyword& k, IO::Mesh_file_header& h)
{
  h.format = "OFF BINARY";
  std::int32_t counts[4] = {0, 0, 0, 0};
  const int n = k.dimensional ? 4 : 3;
  for(int i = 0; i < n; ++i)
    if(!read_be32(in, counts[i]))
      return too_short(h, "the OFF BINARY header needs " + std::to_string(4 * n) + " bytes of counts after its keyword");
  const std::int32_t nv = counts[n - 3], nf = counts[n - 2];
  if(nv < 0 || nf < 0)
    return fail(Validation_report(), ERROR_MALFORMED_FILE, "the OFF BINARY header has a negative count ("
                                                            + std::to_string(nv) + " vertices, " + std::to_string(nf) + " faces)");
  const Validation_report edges = check_off_edges(counts[n - 1]);
  if(edges.status != OK) return edges;
  h.has_counts = true;
  h.vertices = Bytes(nv);
  h.faces = Bytes(nf);
  const Bytes start = Bytes(in.tellg());
  h.minimum_size = add_sat(start, add_sat(mul_sat(12, h.vertices), mul_sat(16, h.faces)));
  const Validation_report r = check_promise(h);
  if(r.status != OK || k.colors || k.dimensional) return r;
  const Bytes vertex_bytes = 4 * (3 + (k.homogeneous ? 1 : 0) + (k.normals ? 3 : 0) + (k.textures ? 2 : 0));
  Bytes at = start + vertex_bytes * h.vertices;
  in.seekg(std::streamoff(at));
  for(Bytes f = 0; f < h.faces; ++f)
  {
    std::int32_t degree;
    if(!read_be32(in, degree)) return r;  // truncated: CGAL's reader says so
    at += 4;
    if(degree < 0 || mul_sat(4, Bytes(degree)) > h.file_size - at)
      return too_short(h, "face " + std::to_string(f) + " promises " + std::to_string(degree) + " vertices at byte "
                          + std::to_string(at - 4));
    at += 4 * Bytes(degree);
    in.seekg(std::streamoff(at));
  }
  return r;
}

// ASCII OFF: the counts are text; a number takes at least two bytes with its separator, a
// vertex three numbers (or its dimension) and a face four. The body is scanned by scan_off().
inline Validation_report check_ascii_off(std::istream& in, const Off_keyword& k, IO::Mesh_file_header& h)
{
  h.format = "OFF";
  std::vector<std::string> t(k.dimensional ? 4 : 3);
  for(std::string& s : t)
  {
    skip_space_and_comments(in);
    in >> s;
  }
  Bytes dimension = 3, nv = 0, nf = 0;
  const std::size_t o = k.dimensional ? 1 : 0;
  if((k.dimensional && !parse_count(t[0], dimension)) || !parse_count(t[o], nv) || !parse_count(t[o + 1], nf))
    return Validation_report();  // scan_off() names the defect
  const Validation_report edges = check_off_edges(std::strtoll(t[o + 2].c_str(), nullptr, 10));
  if(edges.status != OK) return edges;
  h.has_counts = true;
  h.vertices = nv;
  h.faces = nf;
  const Bytes numbers_per_vertex = dimension + (k.homogeneous ? 1 : 0);
  h.minimum_size = add_sat(Bytes(in.tellg()), mul_sat(2, add_sat(mul_sat(numbers_per_vertex, nv), mul_sat(4, nf))));
  if(h.minimum_size != saturated && h.minimum_size > 0) --h.minimum_size;  // the last number needs no separator
  return check_promise(h);
}

inline Validation_report check_off(std::istream& in, IO::Mesh_file_header& h)
{
  const Off_keyword k = read_off_keyword(in);
  if(!k.found) { h.format = "OFF"; return Validation_report(); }  // no header: CGAL's reader refuses the file
  return k.binary ? check_binary_off(in, k, h) : check_ascii_off(in, k, h);
}

// ---- PLY ------------------------------------------------------------------------------------

// The scalar types of CGAL's PLY reader (5.5.1 and 6.1.1); `Ply_unknown` for a type it skips.
enum Ply_type { Ply_unknown, Ply_int8, Ply_uint8, Ply_int16, Ply_uint16, Ply_int32, Ply_uint32, Ply_float32, Ply_float64 };

inline Ply_type ply_type(const std::string& t)
{
  static const char* const names[][2] = {{"char", "int8"},   {"uchar", "uint8"},   {"short", "int16"},
                                         {"ushort", "uint16"}, {"int", "int32"},     {"uint", "uint32"},
                                         {"float", "float32"}, {"double", "float64"}};
  for(int i = 0; i < 8; ++i)
    if(t == names[i][0] || t == names[i][1]) return Ply_type(i + 1);
  return Ply_unknown;
}

inline Bytes ply_type_size(Ply_type t)
{
  static const Bytes sizes[] = {0, 1, 1, 2, 2, 4, 4, 4, 8};
  return sizes[t];
}

struct Ply_property
{
  Ply_type type = Ply_unknown;       // of a scalar, or of a list's count
  Ply_type item_type = Ply_unknown;  // of a list's items; unknown for a scalar
  Bytes minimum_items = 0;           // 3 for the vertex indices of a face, else 0
  bool is_list() const { return item_type != Ply_unknown; }
};

struct Ply_element
{
  std::string name;
  Bytes count = 0;
  std::vector<Ply_property> properties;
  int coordinates = 0;  // of a vertex element: bit k set if coordinate k (x, y, z) is a property
  bool is_vertex() const { return name == "vertex" || name == "vertices"; }
};

// Reads the header up to end_header as CGAL's reader (5.5.1 and 6.1.1) does: the format from the
// second line only, and no property of a type it does not read (it skips those, in the header
// and in the body). It guards its crashes on a property before any element and on integer
// coordinates, and a missing coordinate that it would read as 0. `format` is empty if the header is not one CGAL reads; a header without end_header is refused.
inline Validation_report read_ply_header(std::istream& in, std::string& format, std::vector<Ply_element>& elements)
{
  const Validation_report unread;
  std::string line, signature, tag;
  if(!std::getline(in, line) || !(std::istringstream(line) >> signature) || signature != "ply") return unread;
  if(std::getline(in, line)) std::istringstream(line) >> tag >> format;
  const Bytes header_limit = 1 << 20;
  while(std::getline(in, line) && Bytes(in.tellg()) < header_limit)
  {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if(key == "end_header")
    {
      for(const Ply_element& e : elements)
        if(e.is_vertex() && e.coordinates != 7)
          return fail(unread, ERROR_MALFORMED_FILE, "the PLY element '" + e.name + "' lacks a coordinate (x, y or z)");
      return unread;
    }
    if(key == "element")
    {
      std::string name, count;
      ls >> name >> count;
      elements.push_back(Ply_element());
      elements.back().name = name;
      if(!parse_count(count, elements.back().count))
        return fail(unread, ERROR_MALFORMED_FILE, "the PLY element '" + name + "' has no valid count ('" + count + "')");
    }
    else if(key == "property")
    {
      if(elements.empty())  // CGAL's reader would add it to the last of no elements
        return fail(unread, ERROR_MALFORMED_FILE, "a PLY property comes before any element");
      std::string type, count_type, item_type, name;
      ls >> type;
      if(type == "list") ls >> count_type >> item_type;
      ls >> name;
      Ply_element& element = elements.back();
      Ply_property p;
      if(type == "list")
      {
        p.type = ply_type(count_type);
        p.item_type = ply_type(item_type);
        if(p.type == Ply_float32 || p.type == Ply_float64 || p.item_type == Ply_unknown) continue;
        if(element.name == "face" && (name == "vertex_indices" || name == "vertex_index")) p.minimum_items = 3;
      }
      else p.type = ply_type(type);
      if(p.type == Ply_unknown) continue;
      // CGAL's reader takes vertex coordinates as float or double without checking the type.
      const std::size_t coordinate = std::string("xyz").find(name);
      if(element.is_vertex() && name.size() == 1 && coordinate != std::string::npos)
      {
        if(p.type != Ply_float32 && p.type != Ply_float64)
          return fail(unread, ERROR_MALFORMED_FILE, "the PLY vertex coordinate '" + name + "' has type '" + type
                                                      + "' (float or double expected)");
        element.coordinates |= 1 << coordinate;
      }
      element.properties.push_back(p);
    }
  }
  // CGAL's reader then reads the elements from the end of the file, forever where they have no properties.
  return fail(unread, ERROR_MALFORMED_FILE, "the PLY header has no end_header within its first MiB");
}

template <typename UInt>
bool read_little_or_big(std::istream& in, Bytes size, bool big, UInt& value)
{
  unsigned char b[8];
  if(!in.read(reinterpret_cast<char*>(b), std::streamsize(size))) return false;
  value = 0;
  for(Bytes i = 0; i < size; ++i) value |= UInt(b[big ? size - 1 - i : i]) << (8 * i);
  return true;
}

// One ASCII value read as CGAL's PLY reader reads it: with operator>> of its type (of a short
// for the char types), then cast to size_t as it casts a list's count. False where it fails; the
// value is then what CGAL's reader is left with: 0 for the char types, else the type's largest
// or smallest value if the text overflows it.
template <typename T, typename Read = T>
bool read_ascii_as(std::istream& in, Bytes& value)
{
  Read r = 0;
  const bool read = bool(in >> r);
  value = read || std::is_same<T, Read>::value ? Bytes(static_cast<std::size_t>(static_cast<T>(r))) : 0;
  return read;
}

inline bool read_ply_ascii(std::istream& in, Ply_type t, Bytes& value)
{
  switch(t)
  {
  case Ply_int8: return read_ascii_as<std::int8_t, short>(in, value);
  case Ply_uint8: return read_ascii_as<std::uint8_t, unsigned short>(in, value);
  case Ply_int16: return read_ascii_as<std::int16_t>(in, value);
  case Ply_uint16: return read_ascii_as<std::uint16_t>(in, value);
  case Ply_int32: return read_ascii_as<std::int32_t>(in, value);
  case Ply_uint32: return read_ascii_as<std::uint32_t>(in, value);
  case Ply_float32: { float f; value = 0; return bool(in >> f); }
  case Ply_float64: { double d; value = 0; return bool(in >> d); }
  default: return false;
  }
}

// Each list's item count, read as CGAL's reader reads it, checked against the bytes left,
// element by element.
inline Validation_report check_ply_lists(std::istream& in, bool binary, bool big, const std::vector<Ply_element>& elements,
                                         const IO::Mesh_file_header& h)
{
  const Validation_report ok;
  for(const Ply_element& e : elements)
  {
    bool has_list = false;
    Bytes fixed = 0;
    for(const Ply_property& p : e.properties) { has_list = has_list || p.is_list(); fixed += ply_type_size(p.type); }
    if(binary && !has_list)
    {
      in.seekg(std::streamoff(std::min(h.file_size, add_sat(Bytes(in.tellg()), mul_sat(fixed, e.count)))));
      continue;
    }
    for(Bytes i = 0; i < e.count; ++i)
      for(const Ply_property& p : e.properties)
      {
        Bytes items = 0;
        if(binary && !read_little_or_big(in, ply_type_size(p.type), big, items))  // CGAL's reader would take bytes it did not read
          return too_short(h, "the file ends inside item " + std::to_string(i) + " of the PLY element '" + e.name + "'");
        const bool read = binary || read_ply_ascii(in, p.type, items);
        // CGAL's reader allocates the list before it sees that the count did not read.
        if(!read && (!p.is_list() || items == 0)) return ok;
        if(!p.is_list()) continue;
        in.clear();
        const Bytes at = Bytes(in.tellg());
        const Bytes need = mul_sat(items, binary ? ply_type_size(p.item_type) : 2);
        if(need > h.file_size - std::min(at, h.file_size))
          return too_short(h, "item " + std::to_string(i) + " of the PLY element '" + e.name + "' promises a list of "
                              + std::to_string(items) + " entries at byte " + std::to_string(at));
        if(binary) in.seekg(std::streamoff(at + need));
        else
          for(Bytes skipped; items > 0 && read_ply_ascii(in, p.item_type, skipped); --items) {}
      }
  }
  return ok;
}

inline Validation_report check_ply(std::istream& in, IO::Mesh_file_header& h)
{
  std::string format;
  std::vector<Ply_element> elements;
  const Validation_report r = read_ply_header(in, format, elements);
  const bool binary = format == "binary_little_endian" || format == "binary_big_endian";
  h.format = binary ? "PLY binary" : "PLY ascii";
  if(r.status != OK || (!binary && format != "ascii")) return r;
  h.has_counts = true;
  Bytes minimum = Bytes(in.tellg());
  for(const Ply_element& e : elements)
  {
    if(e.is_vertex()) h.vertices = e.count;
    if(e.name == "face") h.faces = e.count;
    Bytes item = 0;
    for(const Ply_property& p : e.properties)
      item += binary ? ply_type_size(p.type) + p.minimum_items * ply_type_size(p.item_type) : 2 * (1 + p.minimum_items);
    // CGAL's reader spends its time on each item, whatever it holds: a count past the file's size is not real.
    minimum = add_sat(minimum, mul_sat(std::max<Bytes>(item, 1), e.count));
  }
  h.minimum_size = binary || minimum == saturated || minimum == 0 ? minimum : minimum - 1;
  const Validation_report promise = check_promise(h);
  if(promise.status != OK) return promise;
  return check_ply_lists(in, binary, format == "binary_big_endian", elements, h);
}

// ---- STL and OBJ ----------------------------------------------------------------------------

// Binary STL: 80 bytes, a 32-bit facet count, 50 bytes a facet. ASCII STL should start with
// "solid", but binary files often do too: a file is binary if it has the size of a binary file
// or a byte that is not text early on. The counts serve the memory estimate; the size check only
// words the message: CGAL's STL reader (5.5.1 and 6.1.1) reads facet by facet and refuses a
// short file at its end.
inline Validation_report check_stl(std::istream& in, IO::Mesh_file_header& h)
{
  std::string head(1024, '\0');
  in.read(&head[0], std::streamsize(head.size()));
  head.resize(std::size_t(in.gcount()));
  Bytes n = 0;
  if(head.size() >= 84)
    for(int i = 3; i >= 0; --i) n = (n << 8) | static_cast<unsigned char>(head[std::size_t(80 + i)]);
  bool text = true;
  for(char c : head)
    text = text && (std::isprint(static_cast<unsigned char>(c)) || std::isspace(static_cast<unsigned char>(c)));
  const bool binary = head.size() >= 84 && (h.file_size == 84 + 50 * n || !text);
  if(!binary)
  {
    h.format = "STL ascii";
    in.clear();
    in.seekg(0);
    for(std::string word; in >> word;) h.faces += word == "facet" ? 1 : 0;
    h.vertices = h.faces / 2 + 2;
    return Validation_report();
  }
  h.format = "STL binary";
  h.has_counts = true;
  h.faces = n;
  h.vertices = n / 2 + 2;
  h.minimum_size = 84 + 50 * n;
  if(h.minimum_size <= h.file_size) return Validation_report();
  return too_short(h, "the STL binary header promises " + std::to_string(n) + " facets, which take "
                      + std::to_string(h.minimum_size) + " bytes");
}

inline Validation_report count_obj(std::istream& in, IO::Mesh_file_header& h)
{
  h.format = "OBJ";
  for(std::string line; std::getline(in, line);)
  {
    if(line.size() < 2 || !std::isspace(static_cast<unsigned char>(line[1]))) continue;
    h.vertices += line[0] == 'v' ? 1 : 0;
    h.faces += line[0] == 'f' ? 1 : 0;
  }
  return Validation_report();
}

} // namespace internal
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_MESH_FILE_FORMATS_H
