// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_DIAGNOSE_FILE_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_DIAGNOSE_FILE_H

#include <CGAL/Surface_mesh_spherical_parameterization/internal/mesh_file_formats.h>
#include <CGAL/Surface_mesh_spherical_parameterization/validate.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace internal {

// Explains why CGAL's reader refused a file. Reading itself is CGAL's job; this scan only
// finds the first defect in ASCII OFF or OBJ text (CGAL's readers stop without saying why).
inline bool parse_number(const std::string& token, double& value)
{
  const char* b = token.c_str();
  char* e = nullptr;
  value = std::strtod(b, &e);
  return e != b && *e == '\0';
}

// Tokens of ASCII OFF text, one at a time with their line numbers; '#' starts a comment.
class Off_tokens
{
  std::istream& in_;
  std::size_t line_ = 1;

public:
  explicit Off_tokens(std::istream& in) : in_(in) {}
  std::size_t line() const { return line_; }

  // The next token; with `same_line`, only a token on the current line.
  bool next(std::string& t, bool same_line = false)
  {
    t.clear();
    for(int c; (c = in_.peek()) != EOF;)
    {
      if(c == '#')  // to the end of the line, whose '\n' is counted next (none at the end of the file)
        while((c = in_.peek()) != EOF && c != '\n') in_.get();
      else if(c == '\n') { if(same_line) return false; in_.get(); ++line_; }
      else if(std::isspace(c)) in_.get();
      else break;
    }
    for(int c; (c = in_.peek()) != EOF && !std::isspace(c) && c != '#';) t.push_back(char(in_.get()));
    return !t.empty();
  }

  void skip_line()
  {
    for(int c; (c = in_.get()) != EOF;)
      if(c == '\n') { ++line_; return; }
  }
};

// Finds the first defect of ASCII OFF text; the status stays OK if there is none. Run before
// CGAL's OFF reader too, which converts negative or fractional indices to unsigned integers
// without a check. Memory stays independent of the file: one token at a time.
inline Validation_report scan_off(std::istream& in)
{
  Validation_report r;
  Off_tokens tokens(in);
  std::string t;
  if(!tokens.next(t)) return fail(r, ERROR_MALFORMED_FILE, "no valid OFF header (counts of vertices, faces, edges)");
  const Off_keyword k = parse_off_keyword(t);
  std::size_t numbers_per_vertex = k.homogeneous ? 4 : 3;
  if(k.dimensional)
  {
    double d;
    if(!tokens.next(t) || !parse_number(t, d) || d < 1 || d != std::floor(d) || d > 1e6)
      return fail(r, ERROR_MALFORMED_FILE, "no valid nOFF dimension");
    numbers_per_vertex += std::size_t(d) - 3;
  }
  // The counts follow the keyword; a file without one starts with them.
  double counts[3];
  for(int i = 0; i < 3; ++i)
    if(((i > 0 || k.found) && !tokens.next(t)) || !parse_number(t, counts[i]))
      return fail(r, ERROR_MALFORMED_FILE, "no valid OFF header (counts of vertices, faces, edges)");
  const double nv = counts[0], nf = counts[1];
  if(nv < 0 || nf < 0 || nv != std::floor(nv) || nf != std::floor(nf))
    return fail(r, ERROR_MALFORMED_FILE, "the OFF header counts are not non-negative integers");
  const double largest_count = 9007199254740992.0;  // 2^53: no file holds more, and a size_t does
  if(nv > largest_count || nf > largest_count)
    return fail(r, ERROR_MALFORMED_FILE, "the OFF header counts are too large to be real");
  r.vertices = static_cast<std::size_t>(nv);
  r.faces = static_cast<std::size_t>(nf);
  for(std::size_t v = 0; v < r.vertices; ++v)
  {
    std::size_t ln = 0;
    for(std::size_t c = 0; c < numbers_per_vertex; ++c)
    {
      double x;
      if(!tokens.next(t))
        return fail(r, ERROR_MALFORMED_FILE, "truncated: the header promises " + std::to_string(r.vertices)
                                             + " vertices, the file ends at vertex " + std::to_string(v));
      if(c == 0) ln = tokens.line();
      if(!parse_number(t, x))
        return fail(r, ERROR_MALFORMED_FILE, "line " + std::to_string(tokens.line()) + ": '" + t + "' is not a number");
      if(!std::isfinite(x))
        return fail(r, ERROR_NON_FINITE_COORDINATE, "vertex " + std::to_string(v) + " (line "
                                                    + std::to_string(ln) + ") has coordinate '" + t + "'");
    }
    tokens.skip_line();  // optional per-vertex data (colours, normals)
  }
  for(std::size_t f = 0; f < r.faces; ++f)
  {
    double deg;
    if(!tokens.next(t))
      return fail(r, ERROR_MALFORMED_FILE, "truncated: the header promises " + std::to_string(r.faces)
                                           + " faces, the file ends after " + std::to_string(f));
    const std::size_t ln = tokens.line();
    if(!parse_number(t, deg) || deg < 1 || deg != std::floor(deg))
      return fail(r, ERROR_MALFORMED_FILE, "line " + std::to_string(ln) + ": bad face size");
    for(double c = 0; c < deg; ++c)
    {
      double idx;
      if(!tokens.next(t, true))
        return fail(r, ERROR_MALFORMED_FILE, "truncated face " + std::to_string(f) + " (line "
                                             + std::to_string(ln) + ")");
      if(!parse_number(t, idx) || idx != std::floor(idx))
        return fail(r, ERROR_MALFORMED_FILE, "line " + std::to_string(ln) + ": '" + t + "' is not a vertex index");
      if(idx < 0 || idx >= nv)
        return fail(r, ERROR_INDEX_OUT_OF_RANGE, "face " + std::to_string(f) + " (line " + std::to_string(ln)
                                                 + ") uses vertex " + t + " but there are "
                                                 + std::to_string(r.vertices) + " vertices");
    }
    tokens.skip_line();  // optional face colour
  }
  return r;
}

inline Validation_report diagnose_obj(std::istream& in)
{
  Validation_report r;
  std::string line;
  for(std::size_t ln = 1; std::getline(in, line); ++ln)
  {
    std::istringstream ls(line);
    std::string kind;
    ls >> kind;
    if(kind == "v")
    {
      for(int c = 0; c < 3; ++c)
      {
        std::string t;
        double x;
        if(!(ls >> t) || !parse_number(t, x))
          return fail(r, ERROR_MALFORMED_FILE, "line " + std::to_string(ln) + ": bad vertex");
        if(!std::isfinite(x))
          return fail(r, ERROR_NON_FINITE_COORDINATE, "vertex " + std::to_string(r.vertices) + " (line "
                                                      + std::to_string(ln) + ") has coordinate '" + t + "'");
      }
      ++r.vertices;
    }
    else if(kind == "f")
    {
      for(std::string t; ls >> t;)
      {
        double idx;
        if(!parse_number(t.substr(0, t.find('/')), idx))
          return fail(r, ERROR_MALFORMED_FILE, "line " + std::to_string(ln) + ": bad face");
        const double nv = double(r.vertices);
        if(idx == 0 || idx > nv || idx < -nv)
          return fail(r, ERROR_INDEX_OUT_OF_RANGE, "face " + std::to_string(r.faces) + " (line "
                                                   + std::to_string(ln) + ") uses vertex " + t + " but "
                                                   + std::to_string(r.vertices) + " vertices are defined");
      }
      ++r.faces;
    }
  }
  return fail(r, ERROR_MALFORMED_FILE, "CGAL's OBJ reader rejected the file");
}

// Called after CGAL::IO::read_polygon_soup() failed on an existing, non-empty file.
inline Validation_report diagnose_unreadable_file(const std::string& filename)
{
  std::ifstream in(filename);
  const std::string ext = extension_of(filename);
  if(ext == "off")
  {
    const Validation_report r = scan_off(in);
    return r.status != OK ? r : fail(r, ERROR_MALFORMED_FILE, "CGAL's OFF reader rejected the file");
  }
  if(ext == "obj") return diagnose_obj(in);
  static const char* const known[] = {"ply", "stl", "ts", "vtp", "3mf"};
  for(const char* k : known)
    if(ext == k)
      return fail(Validation_report(), ERROR_MALFORMED_FILE, "CGAL's reader rejected this ." + ext + " file");
  return fail(Validation_report(), ERROR_MALFORMED_FILE,
              "unsupported file extension '." + ext + "' (use OFF, OBJ, PLY, STL, TS, VTP or 3MF)");
}

} // namespace internal
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_DIAGNOSE_FILE_H
