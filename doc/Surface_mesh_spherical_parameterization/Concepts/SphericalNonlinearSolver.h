namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/*!
\ingroup PkgSphericalParameterizationConcepts
\cgalConcept

The concept `SphericalNonlinearSolver` describes a solver of the 4n equations of Gotsman, Gu
and Sheffer: for every vertex i, |x_i| = 1 and alpha_i x_i = (L x)_i, where L is the weighted
Laplacian of the mesh and the scalars alpha_i are determined by the positions x_i
(alpha_i = x_i . (L x)_i). The solver starts from the positions stored in the vertex sphere map
and overwrites them with its last iterate.

`parameterize()` keeps a copy of the solver it is given (the named parameter
`nonlinear_solver`), so a model must be copy constructible; before calling `solve()` it writes
the named parameters `tolerance`, `number_of_iterations`, `maximum_running_time` and
`progress_callback` into `options()`.

A solver decides convergence from the residual only. A small residual does not mean a valid
embedding (solutions with inverted faces and collapsed regions exist); validity is decided
afterwards by `certify_spherical_embedding()`.

A model may have a static member `uses_initial_embedding` convertible to `bool`; if it is `false`,
the solver builds its own start, ignores the input positions in `spm`, and `parameterize()`
skips the initializer. Without that member, the solver is given an initial embedding.

\cgalHasModel `CGAL::Surface_mesh_spherical_parameterization::Relaxation_Newton_solver`
\cgalHasModel `CGAL::Surface_mesh_spherical_parameterization::Multilevel_solver`

\sa `SphericalInitializer`
\sa `SphericalEdgeWeights`
*/
class SphericalNonlinearSolver
{
public:
  /// \name Operations
  /// @{

  /*!
  returns the limits and the tolerance of the solver, to read or change:
  `Solver_options::tolerance`, `Solver_options::max_sweeps`,
  `Solver_options::max_newton_iterations`, `Solver_options::max_seconds`,
  `Solver_options::progress` and `Solver_options::progress_interval`.
  */
  Solver_options& options();

  /*!
  solves the 4n equations with the weights `wm`, starting from the positions in `spm`, and
  writes the result into `spm`.

  \tparam TriangleMesh a model of `FaceListGraph` and `EdgeListGraph`
  \tparam VertexIndexMap a model of `ReadablePropertyMap` with `%vertex_descriptor` as key type
          and an integer value type, a bijection onto 0..n-1
  \tparam EdgeWeightMap a model of `ReadablePropertyMap` with `%edge_descriptor` as key type and
          `double` as value type
  \tparam VertexSphereMap a model of `ReadWritePropertyMap` with `%vertex_descriptor` as key type
          and a `Point_3` as value type

  \param tm a closed, connected, manifold genus-0 triangle mesh
  \param vim the vertex indices
  \param wm positive symmetric edge weights, one per edge
  \param spm on input, the start positions (finite and nonzero), unless `uses_initial_embedding`
         is `false`; on output, the last iterate

  \return a report whose status is `OK` if the residual reached `options().tolerance`,
          `ERROR_NOT_CONVERGED` otherwise (`Solver_report::cancelled` tells whether the time
          limit or the progress callback stopped the solve), or another error code such as
          `ERROR_LINEAR_SOLVER` or `ERROR_INVALID_PARAMETER`
  */
  template <typename TriangleMesh, typename VertexIndexMap, typename EdgeWeightMap, typename VertexSphereMap>
  Solver_report solve(const TriangleMesh& tm, VertexIndexMap vim, EdgeWeightMap wm, VertexSphereMap spm);

  /// @}
};

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL
