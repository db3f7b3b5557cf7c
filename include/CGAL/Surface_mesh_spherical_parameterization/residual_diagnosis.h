// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_RESIDUAL_DIAGNOSIS_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_RESIDUAL_DIAGNOSIS_H

/// \file residual_diagnosis.h

#include <CGAL/Surface_mesh_spherical_parameterization/internal/Spherical_system.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/// \ingroup PkgSphericalParameterizationDiagnosis
/// \brief where a spherical map fails the equations most, and how small the map is there.
///
/// The evidence for a solve that did not converge: a map that shrinks a region until its
/// edges approach the spacing of doubles cannot hold the solution there (coordinates on the
/// unit sphere are spaced by at most the machine epsilon
/// \f$ 2^{-52} \approx 2.2 \cdot 10^{-16} \f$). The residual of a vertex is the largest
/// absolute value of its equations, as in `Solver_report::residual`, with the weights scaled
/// to mean 1.
struct Residual_diagnosis
{
  double max_residual = 0;           ///< the largest residual of a vertex
  std::size_t worst_vertex = 0;      ///< the index (in the vertex index map) of a vertex with that residual
  std::size_t region_vertices = 0;   ///< the vertices whose residual is at least a tenth of the largest
  Bbox_3 region_box;                 ///< their bounding box on the input mesh
  double region_relative_size = 0;   ///< the diagonal of `region_box` over that of the whole input mesh
  double region_shortest_edge = std::numeric_limits<double>::infinity();  ///< the shortest chord of the map among the edges at those vertices
  double shortest_edge = std::numeric_limits<double>::infinity();         ///< the shortest chord of the map over all edges

  /// returns one line with these numbers, the shortest edges also in units of
  /// \f$ 2^{-52} \f$.
  std::string summary() const
  {
    const double ulp = std::numeric_limits<double>::epsilon();
    char line[400];
    std::snprintf(line, sizeof line,
                  "largest residual %.3g at vertex %zu; %zu vertices within a tenth of it, in a region of "
                  "%.3g times the size of the input mesh; shortest edge of the map there %.3g (%.3g units of "
                  "2^-52), in the whole map %.3g (%.3g units)",
                  max_residual, worst_vertex, region_vertices, region_relative_size, region_shortest_edge,
                  region_shortest_edge / ulp, shortest_edge, shortest_edge / ulp);
    return line;
  }
};

/// \ingroup PkgSphericalParameterizationDiagnosis
/// \brief the residual of the map `spm` of `tm` with the edge weights `wm`: its largest
/// value, where it is, and the shortest edges of the map there.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \tparam VertexSphereMap a model of `ReadablePropertyMap` from vertices to points with
///         `x()`, `y()`, `z()` convertible to `double`
/// \tparam EdgeWeightMap a model of `ReadablePropertyMap` from edges to positive `double`, such
///         as the `edge_weight_map` that `parameterize()` fills
/// \tparam NamedParameters a sequence of named parameters
/// \param tm the mesh
/// \param spm the sphere positions
/// \param wm the edge weights
/// \param np optional named parameters
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the positions of the input mesh, for `region_box`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `%vertex_descriptor` as key type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the indices of the vertices, for `worst_vertex`}
///     \cgalParamType{a model of `ReadablePropertyMap` from vertices to `std::size_t`}
///     \cgalParamDefault{an initialized vertex index map}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename TriangleMesh, typename VertexSphereMap, typename EdgeWeightMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Residual_diagnosis diagnose_residual(const TriangleMesh& tm, VertexSphereMap spm, EdgeWeightMap wm,
                                     const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const internal::Spherical_system s = internal::make_spherical_system(tm, vim, wm);
  internal::Positions x(s.n);
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> vertex(s.n);
  Bbox_3 all;
  for(auto v : vertices(tm))
  {
    const auto& q = get(spm, v);
    const std::size_t i = get(vim, v);
    x[i] = Eigen::Vector3d(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
    vertex[i] = v;
    all += get(vpm, v).bbox();
  }
  Residual_diagnosis d;
  std::vector<double> residual(s.n);
  for(std::size_t i = 0; i < s.n; ++i)
  {
    residual[i] = internal::vertex_residual_norms(s, x, i).first;
    if(!std::isfinite(residual[i])) residual[i] = std::numeric_limits<double>::infinity();
    if(residual[i] > d.max_residual) { d.max_residual = residual[i]; d.worst_vertex = i; }
  }
  auto diagonal = [](const Bbox_3& b) {
    return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) + CGAL::square(b.zmax() - b.zmin()));
  };
  for(std::size_t i = 0; i < s.n; ++i)
  {
    const bool in_region = residual[i] >= 0.1 * d.max_residual;
    for(std::size_t k = s.offset[i]; k < s.offset[i + 1]; ++k)
    {
      const double chord = (x[i] - x[s.neighbor[k]]).norm();
      if(chord < d.shortest_edge) d.shortest_edge = chord;
      if(in_region && chord < d.region_shortest_edge) d.region_shortest_edge = chord;
    }
    if(!in_region) continue;
    ++d.region_vertices;
    d.region_box += get(vpm, vertex[i]).bbox();
  }
  d.region_relative_size = diagonal(all) > 0 ? diagonal(d.region_box) / diagonal(all) : 0.;
  return d;
}

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_RESIDUAL_DIAGNOSIS_H
