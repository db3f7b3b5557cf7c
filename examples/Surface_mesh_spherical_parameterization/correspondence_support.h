// What transfer_attributes and morph_meshes share: both meshes read and mapped, and the rotation
// between their spheres from a landmark file or the search; not part of the package.
#ifndef SMSP_CORRESPONDENCE_SUPPORT_H
#define SMSP_CORRESPONDENCE_SUPPORT_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/surface_mesh_spherical_parameterization.h>
#include "optimizer_choice.h"

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Property_map<Mesh::Vertex_index, K::Point_3> Sphere_map;

// A mesh read and mapped, or the reason why not in `error`.
struct Mapped_mesh
{
  Mesh mesh;
  Sphere_map sphere;
};

inline bool read_and_map(const std::string& file, const std::string& optimize, Mapped_mesh& m, std::string& error)
{
  namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;
  const SMSP::Validation_report input = SMSP::IO::read_triangle_mesh(file, m.mesh);
  if(!input.is_valid())
  {
    error = file + ": " + input.message;
    return false;
  }
  m.sphere = m.mesh.add_property_map<Mesh::Vertex_index, K::Point_3>("v:smsp_sphere").first;
  const SMSP::Parameterization_result map = parameterize_with_optimizer(m.mesh, m.sphere, optimize);
  std::cout << file << ": " << map.message << std::endl;
  error = map.is_valid() ? std::string() : file + ": " + map.message;
  return map.is_valid();
}

// Rows of two vertex indices, A's then B's; false with the reason in `error` if a row is not
// two non-negative integers.
inline bool read_landmarks(const std::string& file, std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                           std::string& error)
{
  std::ifstream in(file);
  if(!in)
  {
    error = file + ": cannot open the file";
    return false;
  }
  std::string line;
  for(std::size_t row = 1; std::getline(in, line); ++row)
  {
    std::istringstream fields(line);
    long a = -1, b = -1;
    std::string rest;
    if(line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if(!(fields >> a >> b) || (fields >> rest) || a < 0 || b < 0)
    {
      error = file + ", line " + std::to_string(row) + ": expected two vertex indices";
      return false;
    }
    pairs.emplace_back(std::size_t(a), std::size_t(b));
  }
  return true;
}

// The rotation from A's sphere to B's: from the landmark file if there is one, else the search.
inline CGAL::Surface_mesh_spherical_parameterization::Sphere_rotation
sphere_rotation(const Mapped_mesh& a, const Mapped_mesh& b, const std::string& landmark_file, std::string& error)
{
  namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;
  SMSP::Sphere_rotation r;
  if(landmark_file.empty())
    r = SMSP::best_sphere_rotation(a.mesh, a.sphere, b.mesh, b.sphere);
  else
  {
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    if(!read_landmarks(landmark_file, pairs, error)) return SMSP::Sphere_rotation{SMSP::ERROR_INVALID_PARAMETER, error};
    r = SMSP::rotation_from_landmarks(a.mesh, a.sphere, b.mesh, b.sphere, pairs);
  }
  std::cout << "rotation: " << r.message << std::endl;
  if(!r.is_valid()) error = "rotation: " + r.message;
  return r;
}

#endif
