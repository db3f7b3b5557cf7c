// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_SPHERE_UV_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_SPHERE_UV_H

/// \file sphere_uv.h

#include <CGAL/Surface_mesh_spherical_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_spherical_parameterization/named_parameters.h>
#include <CGAL/Surface_mesh_spherical_parameterization/verify.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/// \ingroup PkgSphericalParameterizationApplications
/// \brief how `sphere_uv()` lays the sphere out in the texture square.
enum class Uv_layout
{
  /// longitude and latitude: u = longitude / 2 pi in [0, 1] (up to 2 across the seam),
  /// v = 1/2 + latitude / pi, the north pole at v = 1
  EQUIRECTANGULAR,
  /// the gnomonic projections of the sphere on the six faces of the cube, in tiles of a 3 x 2
  /// atlas: +x, +y, +z above, -x, -y, -z below
  CUBE
};

/// \ingroup PkgSphericalParameterizationApplications
/// \brief the outcome of `sphere_uv()`.
struct Uv_report
{
  Error_code status = OK;          ///< `OK`, or why no texture coordinates were written
  std::string message;             ///< one line for the user
  std::size_t texture_vertices = 0;///< distinct (vertex, uv) pairs: the vertices plus the seam duplicates
  std::size_t seam_faces = 0;      ///< faces whose corners were moved across a seam or onto a tile
  std::size_t inverted_faces = 0;  ///< faces whose uv triangle is not positive (exact 2D orientation)

  /// `true` if the coordinates were written and every uv triangle is positive.
  bool is_valid() const { return status == OK && inverted_faces == 0; }
};

namespace internal {

typedef std::array<double, 3> Uv_vec;

inline Uv_vec uv_vec(double x, double y, double z)
{
  const double r = std::sqrt(x * x + y * y + z * z);
  return {{x / r, y / r, z / r}};
}

// The conformal coordinates of the equirectangular layout: a rotation takes the north pole to
// +z, and the Moebius transformation that fixes it and takes the south pole to -z (a translation
// of the stereographic plane) makes both poles exact; w is the stereographic coordinate.
struct Pole_frame
{
  Uv_vec e1, e2, e3;
  std::complex<double> south;

  Pole_frame(const Uv_vec& north, const Uv_vec& s) : e3(north)
  {
    const Uv_vec a = std::abs(north[0]) < 0.6 ? Uv_vec{{1, 0, 0}} : Uv_vec{{0, 1, 0}};
    e1 = uv_vec(a[1] * e3[2] - a[2] * e3[1], a[2] * e3[0] - a[0] * e3[2], a[0] * e3[1] - a[1] * e3[0]);
    e2 = {{e3[1] * e1[2] - e3[2] * e1[1], e3[2] * e1[0] - e3[0] * e1[2], e3[0] * e1[1] - e3[1] * e1[0]}};
    south = stereographic(s);
  }
  static double dot(const Uv_vec& a, const Uv_vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  std::complex<double> stereographic(const Uv_vec& d) const
  {
    return std::complex<double>(dot(d, e1), dot(d, e2)) / (1 - dot(d, e3));
  }
  // (u, v) of a direction that is neither pole.
  std::array<double, 2> uv(const Uv_vec& d) const
  {
    const double pi = 3.14159265358979323846;
    const std::complex<double> w = stereographic(d) - south;
    const double r = std::abs(w);
    return {{0.5 + std::arg(w) / (2 * pi), 0.5 + std::atan2(r * r - 1, 2 * r) / pi}};
  }
};

// The tile coordinates of a direction on cube face `face` (0..5: +x, +y, +z, -x, -y, -z), in
// [-1, 1]^2 inside the face; false where the gnomonic projection does not reach (the direction is
// not in front of the face).
inline bool cube_tile(int face, const Uv_vec& d, std::array<double, 2>& st)
{
  // (u axis, v axis, face axis) right-handed, so that the projection keeps the orientation.
  static const int axes[6][2] = {{1, 2}, {2, 0}, {0, 1}, {2, 1}, {0, 2}, {1, 0}};
  const int axis = face % 3;
  const double depth = face < 3 ? d[axis] : -d[axis];
  if(!(depth > 0)) return false;
  st = {{d[axes[face][0]] / depth, d[axes[face][1]] / depth}};
  return true;
}

// The uv of each corner, three per face, in the order of `faces(tm)`, before anything is written.
template <typename Halfedge>
using Uv_corners = std::vector<std::pair<Halfedge, std::array<double, 2>>>;

// The unit direction of `v` on the spherical map: the layouts need only its direction, in doubles.
template <typename VertexSphereMap, typename Vertex>
Uv_vec sphere_direction(const VertexSphereMap& spm, Vertex v)
{
  const auto& p = get(spm, v);
  return uv_vec(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

// Whether `b` is a neighbour of `a`, that is the two share a face in a triangle mesh: such poles would leave a
// face with both poles, whose uv triangle is degenerate.
template <typename TriangleMesh, typename Vertex>
bool share_a_face(const TriangleMesh& tm, Vertex a, Vertex b)
{
  for(Vertex w : vertices_around_target(halfedge(a, tm), tm))
    if(w == b) return true;
  return false;
}

// The number of uv triangles of `corners` that are not positive by the exact 2D orientation: the report's
// count, and the measure by which the equirectangular layout chooses its poles.
template <typename Halfedge>
std::size_t inverted_faces(const Uv_corners<Halfedge>& corners)
{
  typedef Exact_predicates_inexact_constructions_kernel::Point_2 P2;
  auto point = [&corners](std::size_t k) { return P2(corners[k].second[0], corners[k].second[1]); };
  std::size_t n = 0;
  for(std::size_t i = 0; i < corners.size(); i += 3)
    n += CGAL::orientation(point(i), point(i + 1), point(i + 2)) != LEFT_TURN;
  return n;
}

// The 43 axes near which the north pole is sought: +z first (the default pole), then the 42 vertices of the
// icosphere of level 1, so that the candidates are spread all around the sphere.
inline std::vector<Uv_vec> pole_axes()
{
  std::vector<Uv_vec> axes = {{{0, 0, 1}}};
  const double t = (1 + std::sqrt(5.)) / 2;
  const Uv_vec ico[12] = {{{-1, t, 0}}, {{1, t, 0}}, {{-1, -t, 0}}, {{1, -t, 0}}, {{0, -1, t}}, {{0, 1, t}},
                          {{0, -1, -t}}, {{0, 1, -t}}, {{t, 0, -1}}, {{t, 0, 1}}, {{-t, 0, -1}}, {{-t, 0, 1}}};
  for(int a = 0; a < 12; ++a)
  {
    axes.push_back(uv_vec(ico[a][0], ico[a][1], ico[a][2]));
    for(int b = a + 1; b < 12; ++b)
    {
      const Uv_vec m = {{ico[a][0] + ico[b][0], ico[a][1] + ico[b][1], ico[a][2] + ico[b][2]}};
      if(Pole_frame::dot(m, m) > 7) axes.push_back(uv_vec(m[0], m[1], m[2]));  // an edge midpoint
    }
  }
  return axes;
}

// The north poles to try, in order: the `north_pole` parameter if given, else the vertices nearest the
// `pole_axes()`, each once, so that the layout with the fewest inverted faces can be kept.
template <typename TriangleMesh, typename VertexSphereMap, typename NamedParameters>
std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>
north_pole_candidates(const TriangleMesh& tm, const VertexSphereMap& spm, const NamedParameters& np)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  std::vector<vertex_descriptor> norths;
  const auto given_north = parameters::get_parameter(np, smsp_np::north_pole);
  if(!parameters::is_default_parameter<NamedParameters, smsp_np::north_pole_t>::value)
    norths.push_back(parameters::choose_parameter(given_north, GT::null_vertex()));
  else
  {
    for(const Uv_vec& axis : pole_axes())
    {
      vertex_descriptor nearest = *vertices(tm).begin();
      for(vertex_descriptor v : vertices(tm))
        if(Pole_frame::dot(sphere_direction(spm, v), axis) > Pole_frame::dot(sphere_direction(spm, nearest), axis))
          nearest = v;
      if(std::find(norths.begin(), norths.end(), nearest) == norths.end()) norths.push_back(nearest);
    }
  }
  return norths;
}

// The south pole for `north`: the `south_pole` parameter if given, else the vertex nearest the antipode of
// `north` among those that share no face with it; the null vertex if there is none, which the caller refuses.
template <typename TriangleMesh, typename VertexSphereMap, typename NamedParameters>
typename boost::graph_traits<TriangleMesh>::vertex_descriptor
south_pole_for(const TriangleMesh& tm, const VertexSphereMap& spm,
               typename boost::graph_traits<TriangleMesh>::vertex_descriptor north, const NamedParameters& np)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  vertex_descriptor south = GT::null_vertex();
  for(vertex_descriptor v : vertices(tm))
    if(v != north && !share_a_face(tm, v, north)
       && (south == GT::null_vertex()
           || Pole_frame::dot(sphere_direction(spm, v), sphere_direction(spm, north))
                < Pole_frame::dot(sphere_direction(spm, south), sphere_direction(spm, north))))
      south = v;
  return parameters::choose_parameter(parameters::get_parameter(np, smsp_np::south_pole), south);
}

// The equirectangular corners for the poles `north` and `south` (replacing those in `corners`); returns the
// number of faces moved across the seam, which the report gives for the poles that are kept.
template <typename TriangleMesh, typename VertexSphereMap, typename UvCorners>
std::size_t equirectangular_corners(const TriangleMesh& tm, const VertexSphereMap& spm,
                                    typename boost::graph_traits<TriangleMesh>::vertex_descriptor north,
                                    typename boost::graph_traits<TriangleMesh>::vertex_descriptor south,
                                    UvCorners& corners)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  const Pole_frame frame(sphere_direction(spm, north), sphere_direction(spm, south));
  corners.clear();
  std::size_t seam_faces = 0;
  for(auto f : faces(tm))
  {
    halfedge_descriptor h[3];
    h[0] = halfedge(f, tm), h[1] = next(h[0], tm), h[2] = next(h[1], tm);
    std::array<double, 2> uv[3];
    int pole = -1;
    for(int k = 0; k < 3; ++k)
    {
      const vertex_descriptor v = target(h[k], tm);
      if(v == north || v == south)
      {
        pole = k;
        uv[k] = {{0, v == north ? 1. : 0.}};
      }
      else
        uv[k] = frame.uv(sphere_direction(spm, v));
    }
    double low = 2, high = -1;
    for(int k = 0; k < 3; ++k)
      if(k != pole) low = (std::min)(low, uv[k][0]), high = (std::max)(high, uv[k][0]);
    if(high - low > 0.5)
    {
      ++seam_faces;
      for(int k = 0; k < 3; ++k)
        if(k != pole && uv[k][0] < 0.5) uv[k][0] += 1;
    }
    if(pole >= 0) uv[pole][0] = (uv[(pole + 1) % 3][0] + uv[(pole + 2) % 3][0]) / 2;
    for(int k = 0; k < 3; ++k) corners.emplace_back(h[k], uv[k]);
  }
  return seam_faces;
}

// The equirectangular corners of the first candidate north pole with the fewest inverted faces, and their
// seam-face count in `seam_faces`; false, as soon as a candidate's poles are equal or share a face.
template <typename TriangleMesh, typename VertexSphereMap, typename NamedParameters, typename UvCorners>
bool equirectangular_layout(const TriangleMesh& tm, const VertexSphereMap& spm, const NamedParameters& np,
                            UvCorners& corners, std::size_t& seam_faces)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  UvCorners trial;
  std::size_t fewest = std::size_t(-1);
  for(vertex_descriptor north : north_pole_candidates(tm, spm, np))
  {
    const vertex_descriptor south = south_pole_for(tm, spm, north, np);
    if(south == GT::null_vertex() || south == north || share_a_face(tm, south, north)) return false;
    const std::size_t trial_seam_faces = equirectangular_corners(tm, spm, north, south, trial);
    const std::size_t n = inverted_faces(trial);
    if(n < fewest)
    {
      fewest = n;
      corners.swap(trial);
      seam_faces = trial_seam_faces;
    }
    if(n == 0) break;
  }
  return true;
}

typedef std::array<std::array<double, 2>, 3> Cube_tile_corners;

// The cube face (0..5) where the corners `d` of a face reach least past the border, with their tile coordinates
// in `best_st` and that reach in `best_reach`; -1 if all reach past `best_reach` as given, the largest allowed.
inline int nearest_cube_face(const Uv_vec (&d)[3], double& best_reach, Cube_tile_corners& best_st)
{
  int best = -1;
  for(int face = 0; face < 6; ++face)
  {
    double reach = 0;
    Cube_tile_corners trial;
    for(int k = 0; k < 3 && reach <= best_reach; ++k)
      reach = cube_tile(face, d[k], trial[k]) ? (std::max)({reach, std::abs(trial[k][0]), std::abs(trial[k][1])})
                                              : HUGE_VAL;
    if(reach <= best_reach) best = face, best_reach = reach, best_st = trial;
  }
  return best;
}

// The cube corners, each face on its `nearest_cube_face()`, in tiles that keep the margin the farthest reach
// needs (a quarter of the cube face at least); false, with their count, if faces reach past 3 everywhere.
template <typename TriangleMesh, typename VertexSphereMap, typename UvCorners>
bool cube_layout(const TriangleMesh& tm, const VertexSphereMap& spm, UvCorners& corners, std::size_t& seam_faces,
                 std::size_t& too_large)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  const double largest_margin = 3;  // reach allowed; the tile is 5% wider
  std::vector<int> tile;
  std::vector<Cube_tile_corners> st;
  double margin = 1.25;
  too_large = 0;
  for(auto f : faces(tm))
  {
    const halfedge_descriptor h0 = halfedge(f, tm);
    const Uv_vec d[3] = {sphere_direction(spm, target(h0, tm)), sphere_direction(spm, target(next(h0, tm), tm)),
                         sphere_direction(spm, target(next(next(h0, tm), tm), tm))};
    double best_reach = largest_margin;
    Cube_tile_corners best_st;
    const int best = nearest_cube_face(d, best_reach, best_st);
    too_large += best < 0;
    seam_faces += best_reach > 1;
    margin = (std::max)(margin, 1.05 * best_reach);  // the farthest corner inside the tile, not on its border
    tile.push_back(best);
    st.push_back(best_st);
  }
  if(too_large > 0) return false;
  const double scale = 0.5 / margin;  // [-margin, margin]^2 fills the tile
  std::size_t i = 0;
  for(auto f : faces(tm))
  {
    halfedge_descriptor h = halfedge(f, tm);
    for(int k = 0; k < 3; ++k, h = next(h, tm))
      corners.emplace_back(h, std::array<double, 2>{{(tile[i] % 3 + 0.5 + scale * st[i][k][0]) / 3,
                                                     (1 - tile[i] / 3 + 0.5 + scale * st[i][k][1]) / 2}});
    ++i;
  }
  return true;
}

// Writes each corner's uv to `uvm`; returns the number of distinct (vertex, uv) pairs, the vertices of the
// texture with the seam duplicates.
template <typename TriangleMesh, typename UvCorners, typename HalfedgeUvMap>
std::size_t write_uv(const TriangleMesh& tm, const UvCorners& corners, HalfedgeUvMap& uvm)
{
  typedef typename boost::property_traits<HalfedgeUvMap>::value_type Uv;
  std::set<std::pair<typename boost::graph_traits<TriangleMesh>::vertex_descriptor, std::array<double, 2>>> distinct;
  for(const auto& corner : corners)
  {
    put(uvm, corner.first, Uv(corner.second[0], corner.second[1]));
    distinct.emplace(target(corner.first, tm), corner.second);
  }
  return distinct.size();
}

// The report's line for the user: the layout and its counts, against the vertices of `tm`.
template <typename TriangleMesh>
std::string uv_message(const TriangleMesh& tm, Uv_layout layout, const Uv_report& report)
{
  return std::string(layout == Uv_layout::CUBE ? "cube" : "equirectangular") + " layout: "
         + std::to_string(report.texture_vertices) + " texture vertices for " + std::to_string(num_vertices(tm))
         + " vertices, " + std::to_string(report.seam_faces) + " faces across a seam, "
         + std::to_string(report.inverted_faces) + " inverted";
}

} // namespace internal

/// \ingroup PkgSphericalParameterizationApplications
/// \brief texture coordinates of `tm` from its certified spherical map `spm`: one uv per corner,
/// written to `uvm` at the halfedge whose target is the corner's vertex (the corner of
/// `face(h)`).
///
/// A texture needs uv triangles that do not wrap around: where a face crosses a seam of the
/// layout, its corners get coordinates of their own (the vertex is duplicated in the texture).
/// - `Uv_layout::EQUIRECTANGULAR`: a face whose longitudes straddle the seam gets u + 1 at the
///   corners west of it, so that its uv triangle extends past u = 1 (textures repeat in u). The
///   poles are two vertices, so that no face contains a pole (its uv triangle would be
///   degenerate): a pole corner gets the mean u of its face's other corners. When the two pole
///   vertices are not antipodal, longitudes and latitudes are those of the sphere after the
///   Moebius transformation that fixes the north pole and takes the south pole to its antipode,
///   close to the identity when the poles are nearly antipodal.
/// - `Uv_layout::CUBE`: the corners of each face are projected from the centre onto the plane of
///   one cube face. The projection sends arcs
///   of great circles to segments, so a positive spherical triangle gives a positive uv
///   triangle, also across the tile's border. Each face goes to the cube face where it reaches
///   least past the border, and the tiles keep around the cube face the margin that the
///   farthest reach needs: a quarter of the cube face's width, more for maps of large faces.
///
/// The uv triangles are checked with the exact 2D orientation predicate, and the count of those
/// that are not positive is in the report. The cube layout has none (up to the rounding of the
/// coordinates to doubles, which the check would count). The equirectangular layout bends the
/// arcs of great circles, and inverts the uv triangle of a spherical triangle that is a long
/// sliver; by default its poles are chosen among 43 axes for the fewest.
///
/// The status is `ERROR_NOT_BIJECTIVE` if the exact certificate rejects `spm`, and
/// `ERROR_INVALID_PARAMETER` if the pole vertices are equal or share a face, or a face reaches
/// more than 3 times the half-width of every cube face (a map of very few faces); then `uvm` is
/// not written.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam VertexSphereMap a model of `ReadablePropertyMap` from vertices to points
/// \tparam HalfedgeUvMap a model of `WritablePropertyMap` from halfedges to a 2D point type
///         constructible from two `double`
///
/// \param tm the mesh
/// \param spm its spherical map, certified bijective
/// \param layout the layout of the texture square
/// \param uvm receives the uv of each corner, at the halfedge whose target is its vertex
/// \param np an optional sequence of named parameters among:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{north_pole}
///     \cgalParamDescription{the vertex at the north pole of the equirectangular layout}
///     \cgalParamDefault{the vertex of the largest z in `spm`}
///   \cgalParamNEnd
///   \cgalParamNBegin{south_pole}
///     \cgalParamDescription{the vertex at the south pole}
///     \cgalParamDefault{the vertex nearest the antipode of the north pole, among those that
///                       share no face with it}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename TriangleMesh, typename VertexSphereMap, typename HalfedgeUvMap,
          typename NamedParameters = parameters::Default_named_parameters>
Uv_report sphere_uv(const TriangleMesh& tm, VertexSphereMap spm, Uv_layout layout, HalfedgeUvMap uvm,
                    const NamedParameters& np = parameters::default_values())
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  Uv_report report;
  auto fail = [&report](Error_code status, const std::string& message) {
    report.status = status;
    report.message = message;
    return report;
  };
  const Certificate certificate = certify_spherical_embedding(tm, spm);
  if(!certificate.is_bijective) return fail(ERROR_NOT_BIJECTIVE, "the spherical map is " + certificate.verdict());

  internal::Uv_corners<halfedge_descriptor> corners;
  if(layout == Uv_layout::EQUIRECTANGULAR)
  {
    if(!internal::equirectangular_layout(tm, spm, np, corners, report.seam_faces))
      return fail(ERROR_INVALID_PARAMETER,
                  "the poles of the equirectangular layout must be two vertices that share no face");
  }
  else
  {
    std::size_t too_large = 0;
    if(!internal::cube_layout(tm, spm, corners, report.seam_faces, too_large))
      return fail(ERROR_INVALID_PARAMETER, std::to_string(too_large) + " faces are too large for a cube tile "
                                                                       "(refine the mesh)");
  }

  // Checked, written and reported.
  report.inverted_faces = internal::inverted_faces(corners);
  report.texture_vertices = internal::write_uv(tm, corners, uvm);
  report.message = internal::uv_message(tm, layout, report);
  return report;
}

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_SPHERE_UV_H
