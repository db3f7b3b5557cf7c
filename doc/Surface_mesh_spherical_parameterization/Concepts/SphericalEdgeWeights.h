namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/*!
\ingroup PkgSphericalParameterizationConcepts
\cgalConcept

The concept `SphericalEdgeWeights` describes a function object that computes the raw weight
w_ij of an edge (i, j) from the geometry of the input mesh. `compute_edge_weights()` calls it
once per edge, on the halfedge `halfedge(e, tm)`, and writes the results into an edge property
map.

The weight of an edge must not depend on which of its two halfedges is passed (the Laplacian
is symmetric). The raw weight must be finite; it may be zero or negative (cotangent and
authalic weights are, on obtuse triangles): `compute_edge_weights()` replaces every weight
below a floor (by default 1e-2 times the mean of the positive weights) by that floor and
counts the replacements in `Weights_report::replaced`.

\cgalHasModel `CGAL::Surface_mesh_spherical_parameterization::Tutte_weights`
\cgalHasModel `CGAL::Surface_mesh_spherical_parameterization::Cotangent_weights`
\cgalHasModel `CGAL::Surface_mesh_spherical_parameterization::Inverse_length_weights`
\cgalHasModel `CGAL::Surface_mesh_spherical_parameterization::Authalic_weights`

\sa `compute_edge_weights()`
\sa <code>#Weight_type</code>
*/
class SphericalEdgeWeights
{
public:
  /// \name Operations
  /// @{

  /*!
  returns the raw weight of `edge(h, tm)`.

  \tparam TriangleMesh a model of `FaceGraph`
  \tparam VertexPointMap a model of `ReadablePropertyMap` with `%vertex_descriptor` as key type
          and a point type with `x()`, `y()` and `z()` as value type

  \param h a halfedge of the edge; the faces on both sides of the edge exist (the mesh is closed)
  \param tm the mesh
  \param vpm the positions of the vertices of `tm`
  */
  template <typename TriangleMesh, typename VertexPointMap>
  double operator()(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h,
                    const TriangleMesh& tm, VertexPointMap vpm) const;

  /// @}
};

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL
