// The --optimize option of the application examples: the certified map with the distortion
// optimizer named `none`, `area` or `isometric`; not part of the package.
#ifndef SMSP_OPTIMIZER_CHOICE_H
#define SMSP_OPTIMIZER_CHOICE_H

#include <CGAL/surface_mesh_spherical_parameterization.h>

#include <string>

inline bool optimizer_name_is_known(const std::string& name)
{
  return name == "none" || name == "area" || name == "isometric";
}

template <typename TriangleMesh, typename VertexSphereMap>
CGAL::Surface_mesh_spherical_parameterization::Parameterization_result
parameterize_with_optimizer(const TriangleMesh& mesh, VertexSphereMap sphere, const std::string& name)
{
  namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;
  if(name == "area") return SMSP::parameterize(mesh, sphere, SMSP::distortion_optimizer(SMSP::Area_preserving_optimizer<>()));
  if(name == "isometric") return SMSP::parameterize(mesh, sphere, SMSP::distortion_optimizer(SMSP::Isometric_optimizer<>()));
  return SMSP::parameterize(mesh, sphere);
}

#endif
