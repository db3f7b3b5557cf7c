// Renders a mesh and its spherical embeddings side by side into a PNG, without a display
// (software rasterization: z-buffer, Lambert shading, 2x2 supersampling), like Figs. 1 and 3 of
// Gotsman, Gu and Sheffer 2003.
//
//   render_spheres [--methods LIST] [--color position|area|angle] [--panel-size N] [-o FILE.png] MESH
//
// Panel 0 is the mesh, colored by a smooth function of its original vertex positions (one
// wave per color channel along x, y and z). Then one panel per method, in the order of --methods:
// - color position: the spherical embedding with the same vertex colors (so corresponding
//   points share a color), rotated onto the mesh's directions (the least-squares rotation from
//   the sphere points to the directions of the vertices from the mesh centre) and seen from the
//   same camera;
// - color area: the mesh colored per face by log2 of the area ratio (sphere area / 4 pi over
//   face area / mesh area): blue = shrunk on the sphere, white = kept, red = enlarged, saturated
//   at a factor 8;
// - color angle: the mesh colored per face by the mean |spherical - mesh angle| of its corners,
//   white = 0 to red = 60 degrees or more.

#include <CGAL/Surface_mesh_spherical_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/Surface_mesh_spherical_parameterization/sphere_uv.h>
#include "mapped_mesh.h"
#include "png_render.h"
#include "program_support.h"

#include <Eigen/Dense>
#include <boost/program_options.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

typedef Mesh::Vertex_index V;
namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;
namespace po = boost::program_options;
typedef Eigen::Vector3d Vec;

namespace {

const double pi = 3.14159265358979323846;

Vec to_vec(const K::Point_3& p) { return Vec(p.x(), p.y(), p.z()); }

// The color of an original position u, scaled into [0, 1]^3 by the largest bounding-box side:
// one smooth wave per channel (red along x, green along y, blue along z), 1.5 periods across
// the box, so that distinct parts get distinct colors.
Vec position_color(const Vec& u)
{
  Vec c;
  for(int k = 0; k < 3; ++k) c[k] = 0.5 + 0.45 * std::sin(2 * pi * (1.5 * u[k] + k / 3.));
  return c;
}

// Blue (shrunk) - white - red (enlarged), t in [-1, 1].
Vec diverging(double t)
{
  t = std::clamp(t, -1., 1.);
  const Vec white(0.97, 0.97, 0.97), blue(0.23, 0.30, 0.75), red(0.71, 0.02, 0.15);
  return t < 0 ? white + (-t) * (blue - white) : white + t * (red - white);
}

struct Method_run
{
  std::string name;
  std::vector<Vec> sphere;                                   // per vertex index
  std::vector<std::array<Eigen::Vector2d, 3>> corner_uv;  // per face, for the textured modes
};

} // namespace

int main(int argc, char** argv)
{
  std::string methods_list = "tutte,cotangent,inverse-length,authalic,stereographic,two-hemispheres", color_mode = "position",
              output = "render.png", view;
  int size = 300;
  double max_seconds = 60;
  std::vector<std::string> files;
  po::options_description visible("render_spheres [options] MESH\n\nRenders MESH and its spherical embeddings side by "
                                  "side into a PNG (no display needed).\n\nOptions");
  visible.add_options()
    ("help,h", "print this help")
    ("methods", po::value<std::string>(&methods_list)->default_value(methods_list),
     "comma-separated: tutte, cotangent, inverse-length, authalic (nullspace method with these weights), "
     "stereographic, two-hemispheres (the baselines), area, conformal, isometric (that distortion optimizer's map)")
    ("color", po::value<std::string>(&color_mode)->default_value("position"),
     "position (embeddings colored by original position) | area (log2 area ratio on the mesh) | angle (angle "
     "distortion on the mesh) | cube, equirectangular (the mesh textured with a checkerboard through sphere_uv()'s "
     "layout)")
    ("panel-size", po::value<int>(&size)->default_value(300), "panel width and height in pixels")
    ("view", po::value<std::string>(&view)->default_value("30,15"), "camera azimuth,elevation in degrees")
    ("max-seconds", po::value<double>(&max_seconds)->default_value(60), "time limit of each nullspace solve")
    ("output,o", po::value<std::string>(&output)->default_value("render.png"), "the PNG file to write");
  po::variables_map vm;
  std::string error;
  if(!parse_command_line(argc, argv, visible, files, vm, error))
  {
    std::cerr << "render_spheres: bad command line: " << error << "\n";
    return 1;
  }
  if(vm.count("help")) { std::cout << visible << "\n"; return 0; }
  if(files.size() != 1) { std::cerr << "render_spheres: expected one MESH (see --help)\n"; return 1; }
  if(!check_writable(output, error)) { std::cerr << "render_spheres: " << error << "\n"; return 1; }
  if(size < 8 || size > 4096) { std::cerr << "render_spheres: --panel-size must be in [8, 4096]\n"; return 1; }
  const bool textured = color_mode == "cube" || color_mode == "equirectangular";
  if(color_mode != "position" && color_mode != "area" && color_mode != "angle" && !textured)
  { std::cerr << "render_spheres: unknown --color '" << color_mode << "'\n"; return 1; }
  double azimuth = 0, elevation = 0;
  char comma = 0;
  std::istringstream view_in(view);
  if(!(view_in >> azimuth >> comma >> elevation) || comma != ',')
  { std::cerr << "render_spheres: --view must be AZIMUTH,ELEVATION\n"; return 1; }

  Mesh mesh;
  const SMSP::Validation_report input = SMSP::IO::read_triangle_mesh(files[0], mesh);
  if(!input.is_valid()) { std::cerr << "render_spheres: " << files[0] << ": " << input.message << "\n"; return 1; }
  const std::size_t n = num_vertices(mesh);

  // Each method's embedding (certified or not: the picture shows what the method gives).
  std::vector<Method_run> runs;
  std::stringstream list(methods_list);
  for(std::string name; std::getline(list, name, ',');)
  {
    SMSP::Weight_type weights = SMSP::Weight_type::TUTTE;
    // "area", "conformal" and "isometric": that distortion optimizer's map.
    const bool optimized = name == "area" || name == "conformal" || name == "isometric";
    const bool baseline = name == "stereographic" || name == "two-hemispheres";
    if(!optimized && !baseline && !weight_type_from_name(name, weights))
    { std::cerr << "render_spheres: unknown method '" << name << "' (see --help)\n"; return 1; }
    auto spm = mesh.add_property_map<V, K::Point_3>("v:smsp_sphere", K::Point_3(0, 0, 1)).first;
    std::string message;
    const SMSP::Error_code status =
      map_to_sphere(mesh, spm, baseline ? name : "nullspace", weights, optimized ? name : "none", max_seconds, message);
    if(status != SMSP::OK && status != SMSP::ERROR_NOT_BIJECTIVE && status != SMSP::ERROR_NOT_CONVERGED)
    { std::cerr << "render_spheres: " << name << ": " << message << "\n"; return 1; }
    std::cout << name << ": " << message << "\n";
    Method_run run{name, std::vector<Vec>(n), {}};
    for(V v : vertices(mesh)) run.sphere[v.idx()] = to_vec(spm[v]).normalized();
    if(textured)
    {
      auto uv = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
      const SMSP::Uv_report layout = SMSP::sphere_uv(
        mesh, spm, color_mode == "cube" ? SMSP::Uv_layout::CUBE : SMSP::Uv_layout::EQUIRECTANGULAR, uv);
      std::cout << name << ": " << layout.message << "\n";
      if(layout.status != SMSP::OK) return 1;
      for(auto f : CGAL::faces(mesh))
      {
        std::array<Eigen::Vector2d, 3> corners;
        int k = 0;
        for(auto h : halfedges_around_face(prev(halfedge(f, mesh), mesh), mesh))
          corners[k++] = Eigen::Vector2d(uv[h].x(), uv[h].y());
        run.corner_uv.push_back(corners);
      }
      mesh.remove_property_map(uv);
    }
    runs.push_back(run);
    mesh.remove_property_map(spm);
  }

  // The mesh, centred and scaled into the unit ball, and its vertex colors.
  Vec low = Vec::Constant(HUGE_VAL), high = -low;
  for(V v : vertices(mesh)) { low = low.cwiseMin(to_vec(mesh.point(v))); high = high.cwiseMax(to_vec(mesh.point(v))); }
  const Vec centre = (low + high) / 2;
  double radius = 0;
  for(V v : vertices(mesh)) radius = std::max(radius, (to_vec(mesh.point(v)) - centre).norm());
  std::vector<Vec> unit(n), vertex_color(n), direction(n);
  for(V v : vertices(mesh))
  {
    const Vec p = to_vec(mesh.point(v));
    unit[v.idx()] = (p - centre) / radius;
    direction[v.idx()] = (p - centre).normalized();
    vertex_color[v.idx()] = position_color((p - low) / std::max((high - low).maxCoeff(), 1e-300));
  }
  std::vector<std::array<std::size_t, 3>> triangles;
  for(auto f : CGAL::faces(mesh))
  {
    auto h = halfedge(f, mesh);
    triangles.push_back({source(h, mesh).idx(), target(h, mesh).idx(), target(next(h, mesh), mesh).idx()});
  }
  const double az = azimuth * pi / 180, el = elevation * pi / 180;
  const Eigen::Matrix3d camera = (Eigen::AngleAxisd(el, Vec::UnitX()) * Eigen::AngleAxisd(-az, Vec::UnitY())).toRotationMatrix();

  auto mesh_scene = [&]() {
    Scene sc;
    sc.faces = triangles;
    sc.normal.assign(n, Vec::Zero());
    for(const auto& t : triangles)
    {
      const Vec nf = (unit[t[1]] - unit[t[0]]).cross(unit[t[2]] - unit[t[0]]);
      for(std::size_t v : t) sc.normal[v] += nf;
    }
    for(std::size_t i = 0; i < n; ++i)
    {
      sc.position.push_back(camera * unit[i]);
      sc.normal[i] = camera * sc.normal[i].normalized();
    }
    for(const auto& t : triangles) sc.corner_color.push_back({vertex_color[t[0]], vertex_color[t[1]], vertex_color[t[2]]});
    return sc;
  };

  Image image(size * int(1 + runs.size()), size);
  rasterize(mesh_scene(), image, 0, size);
  for(std::size_t m = 0; m < runs.size(); ++m)
  {
    const std::vector<Vec>& x = runs[m].sphere;
    Scene sc;
    if(color_mode == "position")
    {
      // Least-squares rotation taking the sphere points to the mesh directions (Procrustes).
      Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
      for(std::size_t i = 0; i < n; ++i) M += direction[i] * x[i].transpose();
      Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
      D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
      const Eigen::Matrix3d R = camera * svd.matrixU() * D * svd.matrixV().transpose();
      sc.faces = triangles;
      for(std::size_t i = 0; i < n; ++i) { sc.position.push_back(R * x[i]); sc.normal.push_back(R * x[i]); }
      for(const auto& t : triangles) sc.corner_color.push_back({vertex_color[t[0]], vertex_color[t[1]], vertex_color[t[2]]});
    }
    else if(textured)
    {
      sc = mesh_scene();
      sc.corner_uv = runs[m].corner_uv;
      // Squares of 1/16 of a cube tile (1/3 x 1/2), or of 7.5 degrees.
      sc.checker = color_mode == "cube" ? Eigen::Vector2d(1. / 48, 1. / 32) : Eigen::Vector2d(1. / 48, 1. / 24);
    }
    else
    {
      sc = mesh_scene();
      double mesh_total = 0;
      std::vector<double> mesh_area;
      for(const auto& t : triangles)
      {
        mesh_area.push_back((unit[t[1]] - unit[t[0]]).cross(unit[t[2]] - unit[t[0]]).norm() / 2);
        mesh_total += mesh_area.back();
      }
      for(std::size_t f = 0; f < triangles.size(); ++f)
      {
        const Vec &a = x[triangles[f][0]], &b = x[triangles[f][1]], &c = x[triangles[f][2]];
        Vec col;
        if(color_mode == "area")
        {
          const double solid = 2 * std::atan2(std::abs(a.dot(b.cross(c))), 1 + a.dot(b) + b.dot(c) + c.dot(a));
          col = diverging(std::log2(std::max(solid / (4 * pi) / (mesh_area[f] / mesh_total), 1e-30)) / 3);
        }
        else
        {
          double sum = 0;
          const Vec* q[3] = {&a, &b, &c};
          for(int k = 0; k < 3; ++k)
          {
            const Vec &p0 = unit[triangles[f][k]], &p1 = unit[triangles[f][(k + 1) % 3]], &p2 = unit[triangles[f][(k + 2) % 3]];
            const Vec &s0 = *q[k], &s1 = *q[(k + 1) % 3], &s2 = *q[(k + 2) % 3];
            const Vec t1 = s1 - s0.dot(s1) * s0, t2 = s2 - s0.dot(s2) * s0;
            const double sphere_angle = std::atan2(t1.cross(t2).norm(), t1.dot(t2));
            const double mesh_angle = std::atan2((p1 - p0).cross(p2 - p0).norm(), (p1 - p0).dot(p2 - p0));
            sum += std::abs(sphere_angle - mesh_angle) * 180 / pi;
          }
          col = diverging(sum / 3 / 60);
        }
        sc.corner_color[f] = {col, col, col};
      }
    }
    rasterize(sc, image, int(m + 1), size);
  }
  if(!write_replacing(output, [&](const std::string& file) { return write_png(file, image); }))
  {
    std::cerr << "render_spheres: cannot write " << output << "\n";
    return 1;
  }
  std::cout << "wrote " << output << " (" << image.width << " x " << image.height << ")\n";
  return 0;
}
