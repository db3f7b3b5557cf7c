// OpenMesh through CGAL's BGL adapter: a TriMesh built from a bundled mesh is validated,
// mapped and certified like a Surface_mesh, with the sphere positions in an associative
// property map. (Surface_mesh and Polyhedron_3 are tested in test_solver.)
#include "test_support.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <CGAL/boost/graph/graph_traits_TriMesh_ArrayKernelT.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/surface_mesh_spherical_parameterization.h>

#include <boost/property_map/property_map.hpp>

#include <map>

namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;
typedef OpenMesh::TriMesh_ArrayKernelT<> Open_mesh;
typedef boost::graph_traits<Open_mesh>::vertex_descriptor om_vertex;

int main()
{
  for(const char* name : {"data/dragknob.off", "data/spot.off"})
  {
    Mesh sm;
    SMSP_CHECK(SMSP::IO::read_triangle_mesh(name, sm).is_valid(), name << ": read");
    Open_mesh om;
    CGAL::copy_face_graph(sm, om);
    SMSP_CHECK(num_vertices(om) == num_vertices(sm) && num_faces(om) == num_faces(sm), name << ": copied to OpenMesh");
    SMSP_CHECK(SMSP::validate_triangle_mesh(om).is_valid(), name << ": the OpenMesh mesh is valid");
    std::map<om_vertex, Point_3> sphere;
    auto spm = boost::make_assoc_property_map(sphere);
    const SMSP::Parameterization_result r = SMSP::parameterize(om, spm);
    SMSP_CHECK(r.is_valid() && r.certificate.is_bijective, name << " on OpenMesh: " << r.message);
    SMSP_CHECK(sphere.size() == num_vertices(om) && SMSP::certify_spherical_embedding(om, spm).is_bijective,
               name << ": every vertex mapped, certified again");
  }
  return smsp_finish();
}
