// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_DIAGNOSE_FILE_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_DIAGNOSE_FILE_H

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

inline std::string extension_of(const std::string& filename)
{
  const std::size_t dot = filename.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : filename.substr(dot + 1);
  for(char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// Finds the first defect of ASCII OFF text; the status stays OK if there is none. Run before
// CGAL's OFF reader too, which allocates what the header and each face size claim, and converts
// negative or fractional indices to unsigned integers without a check.
inline Validation_report scan_off(std::istream& in)
{
  Validation_report r;
  std::vector<std::string> tokens;
  std::vector<std::size_t> lines;
  std::string line;
  for(std::size_t ln = 1; std::getline(in, line); ++ln)
  {
    line = line.substr(0, line.find('#'));
    std::istringstream ls(line);
    for(std::string t; ls >> t;) { tokens.push_back(t); lines.push_back(ln); }
  }
  std::size_t k = 0;
  if(k < tokens.size() && tokens[k].size() >= 3 && tokens[k].compare(tokens[k].size() - 3, 3, "OFF") == 0) ++k;
  double nv = 0, nf = 0, ne = 0;
  if(k + 3 > tokens.size() || !parse_number(tokens[k], nv) || !parse_number(tokens[k + 1], nf)
     || !parse_number(tokens[k + 2], ne))
    return fail(r, ERROR_MALFORMED_FILE, "no valid OFF header (counts of vertices, faces, edges)");
  k += 3;
  if(nv < 0 || nf < 0 || nv != std::floor(nv) || nf != std::floor(nf))
    return fail(r, ERROR_MALFORMED_FILE, "the OFF header counts are not non-negative integers");
  if(nv > double(tokens.size()) || nf > double(tokens.size()))
    return fail(r, ERROR_MALFORMED_FILE, "truncated: the header promises " + tokens[k - 3] + " vertices and "
                                         + tokens[k - 2] + " faces, more than the file holds");
  r.vertices = static_cast<std::size_t>(nv);
  r.faces = static_cast<std::size_t>(nf);
  for(std::size_t v = 0; v < r.vertices; ++v)
  {
    const std::size_t ln = k < lines.size() ? lines[k] : 0;
    for(int c = 0; c < 3; ++c, ++k)
    {
      double x;
      if(k >= tokens.size())
        return fail(r, ERROR_MALFORMED_FILE, "truncated: the header promises " + std::to_string(r.vertices)
                                             + " vertices, the file ends at vertex " + std::to_string(v));
      if(!parse_number(tokens[k], x))
        return fail(r, ERROR_MALFORMED_FILE, "line " + std::to_string(lines[k]) + ": '" + tokens[k]
                                             + "' is not a number");
      if(!std::isfinite(x))
        return fail(r, ERROR_NON_FINITE_COORDINATE, "vertex " + std::to_string(v) + " (line "
                                                    + std::to_string(ln) + ") has coordinate '" + tokens[k] + "'");
    }
    // Skip optional per-vertex data (colours, normals) up to the next line.
    while(k < tokens.size() && lines[k] == ln) ++k;
  }
  for(std::size_t f = 0; f < r.faces; ++f)
  {
    double deg;
    if(k >= tokens.size())
      return fail(r, ERROR_MALFORMED_FILE, "truncated: the header promises " + std::to_string(r.faces)
                                           + " faces, the file ends after " + std::to_string(f));
    const std::size_t ln = lines[k];
    if(!parse_number(tokens[k++], deg) || deg < 1 || deg != std::floor(deg) || deg > double(tokens.size() - k))
      return fail(r, ERROR_MALFORMED_FILE, "line " + std::to_string(ln) + ": bad face size");
    for(std::size_t c = 0; c < static_cast<std::size_t>(deg); ++c, ++k)
    {
      double idx;
      if(k >= tokens.size() || lines[k] != ln)
        return fail(r, ERROR_MALFORMED_FILE, "truncated face " + std::to_string(f) + " (line "
                                             + std::to_string(ln) + ")");
      if(!parse_number(tokens[k], idx) || idx != std::floor(idx))
        return fail(r, ERROR_MALFORMED_FILE, "line " + std::to_string(ln) + ": '" + tokens[k]
                                             + "' is not a vertex index");
      if(idx < 0 || idx >= nv)
        return fail(r, ERROR_INDEX_OUT_OF_RANGE, "face " + std::to_string(f) + " (line " + std::to_string(ln)
                                                 + ") uses vertex " + tokens[k] + " but there are "
                                                 + std::to_string(r.vertices) + " vertices");
    }
    while(k < tokens.size() && lines[k] == ln) ++k;
  }
  return r;
}

inline bool is_ascii_off(const std::string& filename)
{
  if(extension_of(filename) != "off") return false;
  std::ifstream in(filename);
  std::string first;
  std::getline(in, first);
  return first.find("BINARY") == std::string::npos;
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
