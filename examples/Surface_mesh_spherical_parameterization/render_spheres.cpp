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
#include <array>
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

struct Options
{
  std::string methods_list = "tutte,cotangent,inverse-length,authalic,stereographic,two-hemispheres",
              color_mode = "position", output = "render.png", view;
  int size = 300;
  double max_seconds = 60;
  std::vector<std::string> files;
  double azimuth = 0, elevation = 0;  // from `view`, by check_options()

  // The checkerboard modes, which need each method's texture coordinates.
  bool textured() const { return color_mode == "cube" || color_mode == "equirectangular"; }
};

// Reads the command line into `o`. False if the program stops here, with its exit code in
// `status`: after --help, or on a command line that does not parse.
bool parse_options(int argc, char** argv, Options& o, int& status)
{
  po::options_description visible("render_spheres [options] MESH\n\nRenders MESH and its spherical embeddings side by "
                                  "side into a PNG (no display needed).\n\nOptions");
  visible.add_options()
    ("help,h", "print this help")
    ("methods", po::value<std::string>(&o.methods_list)->default_value(o.methods_list),
     "comma-separated: tutte, cotangent, inverse-length, authalic (nullspace method with these weights), "
     "stereographic, two-hemispheres (the baselines), area, conformal, isometric (that distortion optimizer's map)")
    ("color", po::value<std::string>(&o.color_mode)->default_value("position"),
     "position (embeddings colored by original position) | area (log2 area ratio on the mesh) | angle (angle "
     "distortion on the mesh) | cube, equirectangular (the mesh textured with a checkerboard through sphere_uv()'s "
     "layout)")
    ("panel-size", po::value<int>(&o.size)->default_value(300), "panel width and height in pixels")
    ("view", po::value<std::string>(&o.view)->default_value("30,15"), "camera azimuth,elevation in degrees")
    ("max-seconds", po::value<double>(&o.max_seconds)->default_value(60), "time limit of each nullspace solve")
    ("output,o", po::value<std::string>(&o.output)->default_value("render.png"), "the PNG file to write");
  po::variables_map vm;
  std::string error;
  if(!parse_command_line(argc, argv, visible, o.files, vm, error))
  {
    std::cerr << "render_spheres: bad command line: " << error << "\n";
    status = 1;
    return false;
  }
  if(vm.count("help")) { std::cout << visible << "\n"; status = 0; return false; }
  return true;
}

// Checks the options before the mesh is read (the method names are checked as they are
// mapped) and reads the camera angles out of --view; false, with the reason printed, if one is wrong.
bool check_options(Options& o)
{
  std::string error;
  if(o.files.size() != 1) { std::cerr << "render_spheres: expected one MESH (see --help)\n"; return false; }
  if(!check_writable(o.output, error)) { std::cerr << "render_spheres: " << error << "\n"; return false; }
  if(o.size < 8 || o.size > 4096) { std::cerr << "render_spheres: --panel-size must be in [8, 4096]\n"; return false; }
  if(o.color_mode != "position" && o.color_mode != "area" && o.color_mode != "angle" && !o.textured())
  { std::cerr << "render_spheres: unknown --color '" << o.color_mode << "'\n"; return false; }
  char comma = 0;
  std::istringstream view_in(o.view);
  if(!(view_in >> o.azimuth >> comma >> o.elevation) || comma != ',')
  { std::cerr << "render_spheres: --view must be AZIMUTH,ELEVATION\n"; return false; }
  return true;
}

struct Method_run
{
  std::string name;
  std::vector<Vec> sphere;                                   // per vertex index
  std::vector<std::array<Eigen::Vector2d, 3>> corner_uv;  // per face, for the textured modes
};

// The corner texture coordinates of the map `spm` in the layout of `color_mode` (cube or
// equirectangular), per face from the corner before halfedge(f), into `run`; false if
// sphere_uv() cannot lay the map out.
bool add_corner_uv(Mesh& mesh, Sphere_map spm, const std::string& color_mode, Method_run& run)
{
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  const SMSP::Uv_report layout = SMSP::sphere_uv(
    mesh, spm, color_mode == "cube" ? SMSP::Uv_layout::CUBE : SMSP::Uv_layout::EQUIRECTANGULAR, uv);
  std::cout << run.name << ": " << layout.message << "\n";
  if(layout.status != SMSP::OK) return false;
  for(auto f : CGAL::faces(mesh))
  {
    std::array<Eigen::Vector2d, 3> corners;
    int k = 0;
    for(auto h : halfedges_around_face(prev(halfedge(f, mesh), mesh), mesh))
      corners[k++] = Eigen::Vector2d(uv[h].x(), uv[h].y());
    run.corner_uv.push_back(corners);
  }
  mesh.remove_property_map(uv);
  return true;
}

// The embedding of `mesh` by the method `name`, certified or not (the picture shows what the
// method gives); false, with the reason printed, if the name is unknown or the method fails.
bool map_method(Mesh& mesh, const std::string& name, const Options& o, Method_run& run)
{
  SMSP::Weight_type weights = SMSP::Weight_type::TUTTE;
  // "area", "conformal" and "isometric": that distortion optimizer's map.
  const bool optimized = name == "area" || name == "conformal" || name == "isometric";
  const bool baseline = name == "stereographic" || name == "two-hemispheres";
  if(!optimized && !baseline && !weight_type_from_name(name, weights))
  { std::cerr << "render_spheres: unknown method '" << name << "' (see --help)\n"; return false; }
  auto spm = mesh.add_property_map<V, K::Point_3>("v:smsp_sphere", K::Point_3(0, 0, 1)).first;
  std::string message;
  const SMSP::Error_code status =
    map_to_sphere(mesh, spm, baseline ? name : "nullspace", weights, optimized ? name : "none", o.max_seconds, message);
  if(status != SMSP::OK && status != SMSP::ERROR_NOT_BIJECTIVE && status != SMSP::ERROR_NOT_CONVERGED)
  { std::cerr << "render_spheres: " << name << ": " << message << "\n"; return false; }
  std::cout << name << ": " << message << "\n";
  run = Method_run{name, std::vector<Vec>(num_vertices(mesh)), {}};
  for(V v : vertices(mesh)) run.sphere[v.idx()] = to_vec(spm[v]).normalized();
  if(o.textured() && !add_corner_uv(mesh, spm, o.color_mode, run)) return false;
  mesh.remove_property_map(spm);
  return true;
}

// Each method of --methods, in its order; false at the first that fails.
bool map_methods(Mesh& mesh, const Options& o, std::vector<Method_run>& runs)
{
  std::stringstream list(o.methods_list);
  for(std::string name; std::getline(list, name, ',');)
  {
    Method_run run;
    if(!map_method(mesh, name, o, run)) return false;
    runs.push_back(run);
  }
  return true;
}

// What all panels share: the mesh centred and scaled into the unit ball, its vertex colors,
// the directions of its vertices from the centre, its triangles, and the camera.
struct Layout
{
  std::vector<Vec> unit, vertex_color, direction;  // per vertex index
  std::vector<std::array<std::size_t, 3>> triangles;
  Eigen::Matrix3d camera;
};

// The layout of `mesh`, seen from the --view angles.
Layout lay_out(const Mesh& mesh, const Options& o)
{
  const std::size_t n = num_vertices(mesh);
  Vec low = Vec::Constant(HUGE_VAL), high = -low;
  for(V v : vertices(mesh)) { low = low.cwiseMin(to_vec(mesh.point(v))); high = high.cwiseMax(to_vec(mesh.point(v))); }
  const Vec centre = (low + high) / 2;
  double radius = 0;
  for(V v : vertices(mesh)) radius = std::max(radius, (to_vec(mesh.point(v)) - centre).norm());
  Layout l;
  l.unit.resize(n);
  l.vertex_color.resize(n);
  l.direction.resize(n);
  for(V v : vertices(mesh))
  {
    const Vec p = to_vec(mesh.point(v));
    l.unit[v.idx()] = (p - centre) / radius;
    l.direction[v.idx()] = (p - centre).normalized();
    l.vertex_color[v.idx()] = position_color((p - low) / std::max((high - low).maxCoeff(), 1e-300));
  }
  for(auto f : CGAL::faces(mesh))
  {
    auto h = halfedge(f, mesh);
    l.triangles.push_back({source(h, mesh).idx(), target(h, mesh).idx(), target(next(h, mesh), mesh).idx()});
  }
  const double az = o.azimuth * pi / 180, el = o.elevation * pi / 180;
  l.camera = (Eigen::AngleAxisd(el, Vec::UnitX()) * Eigen::AngleAxisd(-az, Vec::UnitY())).toRotationMatrix();
  return l;
}

// Each face's corners colored by their original positions.
void add_vertex_colors(const Layout& l, Scene& sc)
{
  for(const auto& t : l.triangles)
    sc.corner_color.push_back({l.vertex_color[t[0]], l.vertex_color[t[1]], l.vertex_color[t[2]]});
}

// Panel 0, and the base of the per-face modes: the mesh seen by the camera, smooth shaded.
Scene mesh_scene(const Layout& l)
{
  const std::size_t n = l.unit.size();
  Scene sc;
  sc.faces = l.triangles;
  sc.normal.assign(n, Vec::Zero());
  for(const auto& t : l.triangles)
  {
    const Vec nf = (l.unit[t[1]] - l.unit[t[0]]).cross(l.unit[t[2]] - l.unit[t[0]]);
    for(std::size_t v : t) sc.normal[v] += nf;
  }
  for(std::size_t i = 0; i < n; ++i)
  {
    sc.position.push_back(l.camera * l.unit[i]);
    sc.normal[i] = l.camera * sc.normal[i].normalized();
  }
  add_vertex_colors(l, sc);
  return sc;
}

// --color position: the embedding `x`, rotated onto the mesh's directions and seen by the camera.
Scene position_scene(const Layout& l, const std::vector<Vec>& x)
{
  // Least-squares rotation taking the sphere points to the mesh directions (Procrustes).
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  for(std::size_t i = 0; i < x.size(); ++i) M += l.direction[i] * x[i].transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  const Eigen::Matrix3d R = l.camera * svd.matrixU() * D * svd.matrixV().transpose();
  Scene sc;
  sc.faces = l.triangles;
  for(std::size_t i = 0; i < x.size(); ++i) { sc.position.push_back(R * x[i]); sc.normal.push_back(R * x[i]); }
  add_vertex_colors(l, sc);
  return sc;
}

// --color cube or equirectangular: the mesh with the checkerboard of the method's uv layout.
Scene textured_scene(const Layout& l, const Method_run& run, const std::string& color_mode)
{
  Scene sc = mesh_scene(l);
  sc.corner_uv = run.corner_uv;
  // Squares of 1/16 of a cube tile (1/3 x 1/2), or of 7.5 degrees.
  sc.checker = color_mode == "cube" ? Eigen::Vector2d(1. / 48, 1. / 32) : Eigen::Vector2d(1. / 48, 1. / 24);
  return sc;
}

// The mean |spherical - mesh angle| of the corners of triangle t, in degrees, with `x` its
// sphere points.
double mean_angle_error(const Layout& l, const std::vector<Vec>& x, const std::array<std::size_t, 3>& t)
{
  double sum = 0;
  for(int k = 0; k < 3; ++k)
  {
    const Vec &p0 = l.unit[t[k]], &p1 = l.unit[t[(k + 1) % 3]], &p2 = l.unit[t[(k + 2) % 3]];
    const Vec &s0 = x[t[k]], &s1 = x[t[(k + 1) % 3]], &s2 = x[t[(k + 2) % 3]];
    const Vec t1 = s1 - s0.dot(s1) * s0, t2 = s2 - s0.dot(s2) * s0;
    const double sphere_angle = std::atan2(t1.cross(t2).norm(), t1.dot(t2));
    const double mesh_angle = std::atan2((p1 - p0).cross(p2 - p0).norm(), (p1 - p0).dot(p2 - p0));
    sum += std::abs(sphere_angle - mesh_angle) * 180 / pi;
  }
  return sum / 3;
}

// --color area or angle: the mesh, each face colored by its distortion under the embedding `x`.
Scene distortion_scene(const Layout& l, const std::vector<Vec>& x, const std::string& color_mode)
{
  Scene sc = mesh_scene(l);
  double mesh_total = 0;
  std::vector<double> mesh_area;
  for(const auto& t : l.triangles)
  {
    mesh_area.push_back((l.unit[t[1]] - l.unit[t[0]]).cross(l.unit[t[2]] - l.unit[t[0]]).norm() / 2);
    mesh_total += mesh_area.back();
  }
  for(std::size_t f = 0; f < l.triangles.size(); ++f)
  {
    const Vec &a = x[l.triangles[f][0]], &b = x[l.triangles[f][1]], &c = x[l.triangles[f][2]];
    Vec col;
    if(color_mode == "area")
    {
      const double solid = 2 * std::atan2(std::abs(a.dot(b.cross(c))), 1 + a.dot(b) + b.dot(c) + c.dot(a));
      col = diverging(std::log2(std::max(solid / (4 * pi) / (mesh_area[f] / mesh_total), 1e-30)) / 3);
    }
    else
      col = diverging(mean_angle_error(l, x, l.triangles[f]) / 60);
    sc.corner_color[f] = {col, col, col};
  }
  return sc;
}

// The panel of one method, as --color asks.
Scene method_scene(const Layout& l, const Method_run& run, const Options& o)
{
  if(o.color_mode == "position") return position_scene(l, run.sphere);
  if(o.textured()) return textured_scene(l, run, o.color_mode);
  return distortion_scene(l, run.sphere, o.color_mode);
}

// The mesh, then each method, side by side.
Image render_panels(const Layout& l, const std::vector<Method_run>& runs, const Options& o)
{
  Image image(o.size * int(1 + runs.size()), o.size);
  rasterize(mesh_scene(l), image, 0, o.size);
  for(std::size_t m = 0; m < runs.size(); ++m) rasterize(method_scene(l, runs[m], o), image, int(m + 1), o.size);
  return image;
}

} // namespace

int main(int argc, char** argv)
{
  Options options;
  int status = 0;
  if(!parse_options(argc, argv, options, status)) return status;
  if(!check_options(options)) return 1;

  Mesh mesh;
  const SMSP::Validation_report input = SMSP::IO::read_triangle_mesh(options.files[0], mesh);
  if(!input.is_valid())
  {
    std::cerr << "render_spheres: " << options.files[0] << ": " << input.message << "\n";
    return 1;
  }
  std::vector<Method_run> runs;
  if(!map_methods(mesh, options, runs)) return 1;

  const Image image = render_panels(lay_out(mesh, options), runs, options);
  if(!write_replacing(options.output, [&](const std::string& file) { return write_png(file, image); }))
  {
    std::cerr << "render_spheres: cannot write " << options.output << "\n";
    return 1;
  }
  std::cout << "wrote " << options.output << " (" << image.width << " x " << image.height << ")\n";
  return 0;
}
