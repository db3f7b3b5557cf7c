namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/*!
\ingroup PkgSphericalParameterizationConcepts
\cgalConcept

The concept `SphericalInitializer` describes how the starting point of a model of
`SphericalNonlinearSolver` is computed: it writes one position on (or near) the unit sphere per
vertex. The start decides which solution the nonlinear solver reaches; a start without inverted
faces helps, but is not required.

`parameterize()` keeps a copy of the initializer it is given (the named parameter
`initializer`), so a model must be copy constructible.

\cgalHasModel `CGAL::Surface_mesh_spherical_parameterization::Stereographic_initializer`
\cgalHasModel `CGAL::Surface_mesh_spherical_parameterization::Two_hemispheres_initializer`

\sa `SphericalNonlinearSolver`
*/
class SphericalInitializer
{
public:
  /// \name Operations
  /// @{

  /*!
  writes the initial embedding of `tm` into `spm`.

  \tparam TriangleMesh a model of `FaceListGraph` and `EdgeListGraph`
  \tparam VertexIndexMap a model of `ReadablePropertyMap` with `%vertex_descriptor` as key type
          and an integer value type, a bijection onto 0..n-1
  \tparam VertexPointMap a model of `ReadablePropertyMap` with `%vertex_descriptor` as key type
          and a point type as value type (the positions of the input mesh)
  \tparam EdgeWeightMap a model of `ReadablePropertyMap` with `%edge_descriptor` as key type and
          `double` as value type
  \tparam VertexSphereMap a model of `WritablePropertyMap` with `%vertex_descriptor` as key type
          and a `Point_3` as value type

  \param tm a closed, connected, manifold genus-0 triangle mesh
  \param vim the vertex indices
  \param vpm the positions of the vertices of `tm`
  \param wm positive symmetric edge weights, one per edge (those the solver will use)
  \param spm receives a finite, nonzero position for every vertex

  \return `OK` on success, otherwise the error code of the failure (for example
          `ERROR_LINEAR_SOLVER`); `parameterize()` stops when it is not `OK`
  */
  template <typename TriangleMesh, typename VertexIndexMap, typename VertexPointMap,
            typename EdgeWeightMap, typename VertexSphereMap>
  Error_code initialize(const TriangleMesh& tm, VertexIndexMap vim, VertexPointMap vpm,
                        EdgeWeightMap wm, VertexSphereMap spm);

  /// @}
};

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL
