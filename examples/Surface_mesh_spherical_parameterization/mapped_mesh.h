// What the application examples, the renderer and the application benchmark share: a mesh read
// and mapped, with the distortion optimizer of their --optimize option (`none`, `area` or
// `isometric`). Compiled once (mapped_mesh.cpp), so that these programs instantiate only their
// application, not the solvers; not part of the package.
#ifndef SMSP_MAPPED_MESH_H
#define SMSP_MAPPED_MESH_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_spherical_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_spherical_parameterization/weights.h>

#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Property_map<Mesh::Vertex_index, K::Point_3> Sphere_map;

// A mesh and its certified map.
struct Mapped_mesh
{
  Mesh mesh;
  Sphere_map sphere;
};

inline bool optimizer_name_is_known(const std::string& name)
{
  return name == "none" || name == "area" || name == "conformal" || name == "isometric";
}

// Maps `mesh` into `sphere` with `method` (nullspace, stereographic or two-hemispheres) and
// `weights`, the solve stopped after `max_seconds`, then the optimizer named `optimize`.
// Returns the status of parameterize(), with its message in `message`; the map is left in
// `sphere` certified or not (the renderer shows what a method gives).
CGAL::Surface_mesh_spherical_parameterization::Error_code
map_to_sphere(Mesh& mesh, Sphere_map sphere, const std::string& method,
              CGAL::Surface_mesh_spherical_parameterization::Weight_type weights, const std::string& optimize,
              double max_seconds, std::string& message);

// Reads `file` and maps it with the optimizer named `optimize`, printing the map's verdict;
// false with the reason in `error`.
bool read_and_map(const std::string& file, const std::string& optimize, Mapped_mesh& m, std::string& error);

#endif
