// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_WEIGHTS_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_WEIGHTS_H

/// \file weights.h

#include <CGAL/Surface_mesh_spherical_parameterization/Error_code.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Kernel_traits.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/// \ingroup PkgSphericalParameterizationWeights
/// \brief the edge weights named by Gotsman, Gu and Sheffer.
enum class Weight_type
{
  TUTTE,           ///< uniform weights, w = 1 (Tutte's barycentric map): "equi-angular"
  COTANGENT,       ///< (cot a + cot b)/2 with a, b the angles opposite the edge: conformal
  INVERSE_LENGTH,  ///< 1/|x_i - x_j|: keeps edge lengths
  AUTHALIC         ///< Desbrun-Meyer-Alliez chi weights, symmetrized: area preserving
};

/// \ingroup PkgSphericalParameterizationWeights
/// \brief returns the command-line name of a weight type ("tutte", "cotangent", "inverse-length", "authalic").
inline const char* weight_type_name(Weight_type w)
{
  switch(w)
  {
    case Weight_type::TUTTE: return "tutte";
    case Weight_type::COTANGENT: return "cotangent";
    case Weight_type::INVERSE_LENGTH: return "inverse-length";
    default: return "authalic";
  }
}

namespace internal {

// The default floor of compute_edge_weights(), relative to the mean positive weight: low enough
// to leave every edge the theory allows as it is, high enough to keep the system well conditioned.
constexpr double weight_floor_ratio = 1e-2;

template <typename Point>
double dot3(const Point& a, const Point& b, const Point& c, const Point& d)
{
  return CGAL::to_double((b.x() - a.x()) * (d.x() - c.x()) + (b.y() - a.y()) * (d.y() - c.y())
                         + (b.z() - a.z()) * (d.z() - c.z()));
}

// Cotangent of the angle at `o` in the triangle (p, o, q), computed as dot / |cross|.
template <typename Point>
double cotangent_at(const Point& p, const Point& o, const Point& q)
{
  const double ux = CGAL::to_double(p.x() - o.x()), uy = CGAL::to_double(p.y() - o.y()),
               uz = CGAL::to_double(p.z() - o.z());
  const double vx = CGAL::to_double(q.x() - o.x()), vy = CGAL::to_double(q.y() - o.y()),
               vz = CGAL::to_double(q.z() - o.z());
  const double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
  return (ux * vx + uy * vy + uz * vz) / std::sqrt(cx * cx + cy * cy + cz * cz);
}

} // namespace internal

/// \ingroup PkgSphericalParameterizationWeights
/// \brief uniform weights: every edge weighs 1.
/// \cgalModels `SphericalEdgeWeights`
struct Tutte_weights
{
  /// returns 1.
  template <typename TriangleMesh, typename VertexPointMap>
  double operator()(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor,
                    const TriangleMesh&, VertexPointMap) const
  { return 1.; }
};

/// \ingroup PkgSphericalParameterizationWeights
/// \brief cotangent weights (cot a + cot b)/2, with a and b the angles opposite the edge.
/// They are zero or negative when a + b >= 180 degrees.
/// \cgalModels `SphericalEdgeWeights`
struct Cotangent_weights
{
  /// returns the cotangent weight of `edge(h)`.
  template <typename TriangleMesh, typename VertexPointMap>
  double operator()(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h,
                    const TriangleMesh& tm, VertexPointMap vpm) const
  {
    const auto i = get(vpm, source(h, tm)), j = get(vpm, target(h, tm));
    const auto k = get(vpm, target(next(h, tm), tm));
    const auto l = get(vpm, target(next(opposite(h, tm), tm), tm));
    return 0.5 * (internal::cotangent_at(i, k, j) + internal::cotangent_at(i, l, j));
  }
};

/// \ingroup PkgSphericalParameterizationWeights
/// \brief inverse edge length weights 1/|x_i - x_j|.
/// \cgalModels `SphericalEdgeWeights`
struct Inverse_length_weights
{
  /// returns the inverse length of `edge(h)`.
  template <typename TriangleMesh, typename VertexPointMap>
  double operator()(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h,
                    const TriangleMesh& tm, VertexPointMap vpm) const
  {
    const auto i = get(vpm, source(h, tm)), j = get(vpm, target(h, tm));
    return 1. / std::sqrt(internal::dot3(i, j, i, j));
  }
};

/// \ingroup PkgSphericalParameterizationWeights
/// \brief symmetrized discrete authalic weights (Desbrun, Meyer and Alliez 2002).
///
/// The chi weight of the directed edge (i, j) is (cot g + cot d) / |x_i - x_j|^2, where g and d
/// are the angles at x_j, in the two faces of the edge, between the edge and the other edge
/// at x_j. It is not symmetric; the weight returned is (chi_ij + chi_ji) / 2. It is negative
/// when those angles are obtuse enough.
/// \cgalModels `SphericalEdgeWeights`
struct Authalic_weights
{
  /// returns the symmetrized authalic weight of `edge(h)`.
  template <typename TriangleMesh, typename VertexPointMap>
  double operator()(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h,
                    const TriangleMesh& tm, VertexPointMap vpm) const
  {
    const auto i = get(vpm, source(h, tm)), j = get(vpm, target(h, tm));
    const auto k = get(vpm, target(next(h, tm), tm));
    const auto l = get(vpm, target(next(opposite(h, tm), tm), tm));
    const double chi_ij = internal::cotangent_at(i, j, k) + internal::cotangent_at(i, j, l);
    const double chi_ji = internal::cotangent_at(j, i, k) + internal::cotangent_at(j, i, l);
    return 0.5 * (chi_ij + chi_ji) / internal::dot3(i, j, i, j);
  }
};

/// \ingroup PkgSphericalParameterizationWeights
/// \brief what `compute_edge_weights()` and `check_edge_weights()` found.
struct Weights_report
{
  Error_code status = OK;            ///< `OK`, or `ERROR_INVALID_WEIGHTS`
  std::string message;               ///< explanation when the status is not `OK`
  std::size_t edges = 0;             ///< number of edges
  std::size_t replaced = 0;          ///< weights below the floor (all non-positive ones among them) raised to it
  double floor = 0;                  ///< the floor used for replaced weights (0 if none)
  double min_weight = 0;             ///< smallest weight written
  double max_weight = 0;             ///< largest weight written
};

namespace internal {

template <typename TriangleMesh, typename EdgeWeightMap>
void weight_range(const TriangleMesh& tm, EdgeWeightMap wm, Weights_report& r)
{
  r.min_weight = std::numeric_limits<double>::infinity();
  r.max_weight = -r.min_weight;
  for(auto e : edges(tm))
  {
    r.min_weight = (std::min)(r.min_weight, double(get(wm, e)));
    r.max_weight = (std::max)(r.max_weight, double(get(wm, e)));
  }
}

} // namespace internal

/// \ingroup PkgSphericalParameterizationWeights
/// \brief checks that every weight of a user-given edge weight map is finite and positive.
template <typename TriangleMesh, typename EdgeWeightMap>
Weights_report check_edge_weights(const TriangleMesh& tm, EdgeWeightMap wm)
{
  Weights_report r;
  std::size_t i = 0;
  for(auto e : edges(tm))
  {
    const double w = get(wm, e);
    if(!(std::isfinite(w) && w > 0))
    {
      r.status = ERROR_INVALID_WEIGHTS;
      r.message = std::string(get_error_message(ERROR_INVALID_WEIGHTS)) + ": edge " + std::to_string(i)
                  + " has weight " + std::to_string(w);
      return r;
    }
    ++i;
  }
  r.edges = i;
  internal::weight_range(tm, wm, r);
  return r;
}

/// \ingroup PkgSphericalParameterizationWeights
/// \brief fills an edge property map with the weights given by a model of `SphericalEdgeWeights`.
///
/// The theory needs positive weights. **Policy for non-positive weights** (cotangent and
/// authalic weights on obtuse triangles): every weight below `floor_ratio` times the mean of
/// the positive weights is replaced by that floor, and the number of replaced edges is reported.
/// The floor keeps the Laplacian a valid Colin de Verdiere candidate while changing only
/// the edges that violate the theory.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `EdgeListGraph`
/// \tparam VertexPointMap a model of `ReadablePropertyMap` from vertices to points
/// \tparam EdgeWeightMap a model of `WritablePropertyMap` from edges to `double`
/// \tparam EdgeWeights a model of `SphericalEdgeWeights`
///
/// \return a report with status `ERROR_INVALID_WEIGHTS` if a weight is not finite
///         (degenerate geometry) or no weight is positive
template <typename TriangleMesh, typename VertexPointMap, typename EdgeWeightMap, typename EdgeWeights>
Weights_report compute_edge_weights(const TriangleMesh& tm, VertexPointMap vpm, EdgeWeightMap wm,
                                    const EdgeWeights& weights, double floor_ratio = internal::weight_floor_ratio)
{
  Weights_report r;
  double sum = 0;
  std::size_t positive = 0, i = 0;
  for(auto e : edges(tm))
  {
    const double w = weights(halfedge(e, tm), tm, vpm);
    if(!std::isfinite(w))
    {
      r.status = ERROR_INVALID_WEIGHTS;
      r.message = std::string(get_error_message(ERROR_INVALID_WEIGHTS)) + ": edge " + std::to_string(i)
                  + " has a non-finite weight (degenerate geometry near it)";
      return r;
    }
    put(wm, e, w);
    if(w > 0) { sum += w; ++positive; }
    ++i;
  }
  r.edges = i;
  if(positive == 0)
  {
    r.status = ERROR_INVALID_WEIGHTS;
    r.message = std::string(get_error_message(ERROR_INVALID_WEIGHTS)) + ": no edge has a positive weight";
    return r;
  }
  const double floor = floor_ratio * sum / double(positive);
  for(auto e : edges(tm))
    if(get(wm, e) < floor)
    {
      put(wm, e, floor);
      ++r.replaced;
    }
  if(r.replaced > 0) r.floor = floor;
  internal::weight_range(tm, wm, r);
  return r;
}

/// \ingroup PkgSphericalParameterizationWeights
/// \brief fills an edge property map with one of the named weight types;
/// see the other overload for the policy on non-positive weights.
template <typename TriangleMesh, typename VertexPointMap, typename EdgeWeightMap>
Weights_report compute_edge_weights(const TriangleMesh& tm, VertexPointMap vpm, EdgeWeightMap wm,
                                    Weight_type type, double floor_ratio = internal::weight_floor_ratio)
{
  switch(type)
  {
    case Weight_type::TUTTE: return compute_edge_weights(tm, vpm, wm, Tutte_weights(), floor_ratio);
    case Weight_type::COTANGENT: return compute_edge_weights(tm, vpm, wm, Cotangent_weights(), floor_ratio);
    case Weight_type::INVERSE_LENGTH:
      return compute_edge_weights(tm, vpm, wm, Inverse_length_weights(), floor_ratio);
    default: return compute_edge_weights(tm, vpm, wm, Authalic_weights(), floor_ratio);
  }
}

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_WEIGHTS_H
