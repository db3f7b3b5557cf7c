namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/*!
\ingroup PkgSphericalParameterizationConcepts
\cgalConcept

The concept `SphericalMapOptimizer` describes a stage that lowers the distortion of a spherical
map while keeping it a certified bijective embedding: every accepted iterate keeps every face
positively oriented about the origin (exact test), so the covering degree stays 1, and the
result is certified again before it is written. `parameterize()` runs a model given as the named
parameter `distortion_optimizer`: `build()` first, and only if that fails the nullspace solve,
then `optimize()` from the solver's map.

`parameterize()` keeps a copy of the optimizer it is given, so a model must be copy
constructible.

\cgalHasModel `CGAL::Surface_mesh_spherical_parameterization::Area_preserving_optimizer`
\cgalHasModel `CGAL::Surface_mesh_spherical_parameterization::Conformal_optimizer`
\cgalHasModel `CGAL::Surface_mesh_spherical_parameterization::Isometric_optimizer`

\sa `SphericalNonlinearSolver`, `measure_distortion()`
*/
class SphericalMapOptimizer
{
public:
  /// \name Operations
  /// @{

  /*!
  lowers the distortion of the certified map in `spm`. The result is never more distorted, in
  the model's energy, than the start. If the start is not certified, returns a report with
  status `ERROR_NOT_BIJECTIVE` and leaves `spm` untouched; if a time limit or a progress callback
  stops it, `spm` holds the best certified map so far.

  \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
  \tparam VertexIndexMap a model of `ReadablePropertyMap` with `%vertex_descriptor` as key type
          and an integer value type, a bijection onto 0..n-1
  \tparam VertexPointMap a model of `ReadablePropertyMap` with `%vertex_descriptor` as key type
          and a point type as value type (the positions of the input mesh)
  \tparam VertexSphereMap a model of `ReadWritePropertyMap` with `%vertex_descriptor` as key type
          and a `Point_3` as value type

  \param tm a closed, connected, manifold genus-0 triangle mesh with faces of positive area
  \param vim the vertex indices
  \param vpm the positions of the vertices of `tm`
  \param spm the start, and the result
  */
  template <typename TriangleMesh, typename VertexIndexMap, typename VertexPointMap, typename VertexSphereMap>
  Optimization_report optimize(const TriangleMesh& tm, VertexIndexMap vim, VertexPointMap vpm, VertexSphereMap spm);

  /*!
  builds a certified map of low distortion without a start, into `spm` (untouched on failure).
  Same parameters as `optimize()`.
  */
  template <typename TriangleMesh, typename VertexIndexMap, typename VertexPointMap, typename VertexSphereMap>
  Optimization_report build(const TriangleMesh& tm, VertexIndexMap vim, VertexPointMap vpm, VertexSphereMap spm);

  /// @}
};

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL
