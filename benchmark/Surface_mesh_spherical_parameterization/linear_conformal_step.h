// The yardstick of the benchmarks: one step of a linear conformal map, the cotangent Laplacian
// of the mesh assembled, factored (sparse Cholesky) and solved for the three coordinates.
// The uncertified conformal maps users compare with cost one or two of these.

#ifndef SMSP_BENCHMARK_LINEAR_CONFORMAL_STEP_H
#define SMSP_BENCHMARK_LINEAR_CONFORMAL_STEP_H

#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_spherical_parameterization/weights.h>

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <chrono>
#include <vector>

// Seconds of one linear conformal step on `mesh`, or -1 if the factorization failed.
template <typename Point>
double linear_conformal_step_seconds(CGAL::Surface_mesh<Point>& mesh)
{
  typedef CGAL::Surface_mesh<Point> Mesh;
  typedef Eigen::SparseMatrix<double> Sparse;
  const auto start = std::chrono::steady_clock::now();
  auto wm = mesh.template add_property_map<typename Mesh::Edge_index, double>("e:smsp_laplacian", 0.).first;
  CGAL::Surface_mesh_spherical_parameterization::compute_edge_weights(
    mesh, mesh.points(), wm, CGAL::Surface_mesh_spherical_parameterization::Weight_type::COTANGENT);
  const Eigen::Index n = Eigen::Index(num_vertices(mesh));
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(n);
  for(typename Mesh::Edge_index e : edges(mesh))
  {
    const Eigen::Index a = Eigen::Index(source(halfedge(e, mesh), mesh)), b = Eigen::Index(target(halfedge(e, mesh), mesh));
    entries.emplace_back(std::max(a, b), std::min(a, b), -wm[e]);
    diagonal[a] += wm[e];
    diagonal[b] += wm[e];
  }
  const double shift = 1e-8 * diagonal.mean();  // the Laplacian's constant nullspace made definite
  for(Eigen::Index i = 0; i < n; ++i) entries.emplace_back(i, i, diagonal[i] + shift);
  Sparse L(n, n);
  L.setFromTriplets(entries.begin(), entries.end());
  Eigen::MatrixXd b(n, 3);
  for(typename Mesh::Vertex_index v : vertices(mesh))
    for(int c = 0; c < 3; ++c) b(Eigen::Index(v), c) = mesh.point(v)[c];
  Eigen::SimplicialLDLT<Sparse, Eigen::Lower> ldlt(L);
  const Eigen::MatrixXd x = ldlt.solve(b);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  mesh.remove_property_map(wm);
  return ldlt.info() == Eigen::Success && x.allFinite() ? seconds : -1;
}

#endif // SMSP_BENCHMARK_LINEAR_CONFORMAL_STEP_H
