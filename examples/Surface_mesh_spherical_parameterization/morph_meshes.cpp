// Morphs mesh A into mesh B through their certified spherical maps: both resampled on one
// icosphere (B's through the rotation between the spheres, from landmarks or the search), B
// moved and scaled onto A's centroid and size, then interpolated linearly; writes OUTDIR/frame_000.off ... and a PNG strip of the frames, colored
// by the direction on the sphere, so that corresponding points have the same color.
//
//   morph_meshes [--frames N] [--level K] [--landmarks PAIRS] [--optimize MODE] A B OUTDIR
#include "correspondence_support.h"
#include "png_render.h"
#include "program_support.h"

#include <CGAL/Surface_mesh_spherical_parameterization/make_icosphere.h>
#include <CGAL/Surface_mesh_spherical_parameterization/resample_on_sphere.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdio>

namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;

// The common resampling of A and B: direction d of `sampling` on A, rotation.apply(d) on B.
bool resample_both(const Mapped_mesh& a, const Mapped_mesh& b, const SMSP::Sphere_rotation& rotation,
                   const Mesh& sampling, Mesh& on_a, Mesh& on_b, std::string& error)
{
  Mesh sampling_b = sampling;
  for(Mesh::Vertex_index v : vertices(sampling_b))
  {
    const K::Point_3& p = sampling.point(v);
    const std::array<double, 3> r = rotation.apply({{p.x(), p.y(), p.z()}});
    sampling_b.point(v) = K::Point_3(r[0], r[1], r[2]);
  }
  const SMSP::Resampling_report ra = SMSP::resample_on_sphere(a.mesh, a.sphere, sampling, on_a);
  const SMSP::Resampling_report rb = SMSP::resample_on_sphere(b.mesh, b.sphere, sampling_b, on_b);
  error = ra.is_valid() ? rb.message : ra.message;
  return ra.is_valid() && rb.is_valid();
}

// B moved and scaled onto A's centroid and root mean square size, so that meshes of other
// units morph into each other's shape, not size.
void align_size(const Mesh& on_a, Mesh& on_b)
{
  auto centre_and_size = [](const Mesh& m, Eigen::Vector3d& centre) {
    centre.setZero();
    for(Mesh::Vertex_index v : vertices(m)) centre += Eigen::Vector3d(m.point(v).x(), m.point(v).y(), m.point(v).z());
    centre /= double(m.number_of_vertices());
    double sum = 0;
    for(Mesh::Vertex_index v : vertices(m))
      sum += (Eigen::Vector3d(m.point(v).x(), m.point(v).y(), m.point(v).z()) - centre).squaredNorm();
    return std::sqrt(sum / double(m.number_of_vertices()));
  };
  Eigen::Vector3d centre_a, centre_b;
  const double size_a = centre_and_size(on_a, centre_a), size_b = centre_and_size(on_b, centre_b);
  for(Mesh::Vertex_index v : vertices(on_b))
  {
    const Eigen::Vector3d p =
      centre_a + (Eigen::Vector3d(on_b.point(v).x(), on_b.point(v).y(), on_b.point(v).z()) - centre_b) * (size_a / size_b);
    on_b.point(v) = K::Point_3(p.x(), p.y(), p.z());
  }
}

// The scene of one frame seen by `camera` (the frames' common bounding sphere at `centre`,
// `radius`), each corner colored by its direction on the sphere `sampling`.
Scene frame_scene(const Mesh& frame, const Mesh& sampling, const Eigen::Matrix3d& camera, const Eigen::Vector3d& centre,
                  double radius)
{
  Scene scene;
  for(Mesh::Vertex_index v : vertices(frame))
  {
    const Eigen::Vector3d p(frame.point(v).x(), frame.point(v).y(), frame.point(v).z());
    scene.position.push_back(camera * (p - centre) / radius);
    scene.normal.push_back(Eigen::Vector3d::Zero());
  }
  for(Mesh::Face_index f : faces(frame))
  {
    std::array<std::size_t, 3> t3;
    std::array<Eigen::Vector3d, 3> colors;
    int k = 0;
    for(Mesh::Vertex_index v : vertices_around_face(halfedge(f, frame), frame))
    {
      const K::Point_3& d = sampling.point(v);
      colors[k] = Eigen::Vector3d(0.5 + 0.4 * d.x(), 0.5 + 0.4 * d.y(), 0.5 + 0.4 * d.z());
      t3[k++] = v.idx();
    }
    const Eigen::Vector3d n =
      (scene.position[t3[1]] - scene.position[t3[0]]).cross(scene.position[t3[2]] - scene.position[t3[0]]);
    for(std::size_t v : t3) scene.normal[v] += n;
    scene.faces.push_back(t3);
    scene.corner_color.push_back(colors);
  }
  for(auto& n : scene.normal) n.normalize();
  return scene;
}

// The frames from on_a to on_b, each written to DIR/frame_NNN.off, and their pictures side by
// side in DIR/frames.png (one camera for all); false with `error` if a file cannot be written.
bool write_frames(const Mesh& on_a, const Mesh& on_b, const Mesh& sampling, std::size_t frames, int panel,
                  const std::string& dir, std::string& error)
{
  Eigen::Vector3d low = Eigen::Vector3d::Constant(HUGE_VAL), high = -low;
  for(const Mesh* m : {&on_a, &on_b})
    for(Mesh::Vertex_index v : vertices(*m))
    {
      const Eigen::Vector3d p(m->point(v).x(), m->point(v).y(), m->point(v).z());
      low = low.cwiseMin(p), high = high.cwiseMax(p);
    }
  const Eigen::Vector3d centre = (low + high) / 2;
  const double radius = (high - low).norm() / 2;
  const Eigen::Matrix3d camera =
    (Eigen::AngleAxisd(0.26, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(-0.52, Eigen::Vector3d::UnitY())).toRotationMatrix();
  Image strip(panel * int(frames), panel);
  Mesh frame = on_a;
  for(std::size_t i = 0; i < frames; ++i)
  {
    const double t = double(i) / double(frames - 1);
    for(Mesh::Vertex_index v : vertices(frame))
      frame.point(v) = CGAL::barycenter(on_a.point(v), 1 - t, on_b.point(v), t);
    const Scene scene = frame_scene(frame, sampling, camera, centre, radius);
    rasterize(scene, strip, int(i), panel);
    char name[32];
    std::snprintf(name, sizeof(name), "/frame_%03zu.off", i);
    if(!write_replacing(dir + name, [&](const std::string& file) {
         return CGAL::IO::write_polygon_mesh(file, frame, CGAL::parameters::stream_precision(17));
       }))
    {
      error = dir + name + ": cannot write the file";
      return false;
    }
  }
  const std::string strip_file = dir + "/frames.png";
  if(!write_replacing(strip_file, [&](const std::string& file) { return write_png(file, strip); }))
  {
    error = strip_file + ": cannot write the file";
    return false;
  }
  return true;
}

int main(int argc, char** argv)
{
  namespace po = boost::program_options;
  std::string landmark_file, optimize = "area";
  std::size_t frames = 5, level = 5;
  int panel = 200;
  po::options_description options("morph_meshes [options] A B OUTDIR");
  options.add_options()("help,h", "this help")
    ("frames", po::value<std::size_t>(&frames)->default_value(frames), "number of frames, A first and B last (at least 2)")
    ("level", po::value<std::size_t>(&level)->default_value(level), "icosphere level of the common resampling (at most 9)")
    ("landmarks", po::value<std::string>(&landmark_file),
     "pairs of vertex indices of A and B, one pair per line, at least 3 (default: the search)")
    ("optimize", po::value<std::string>(&optimize)->default_value(optimize), "distortion optimizer: none, area, conformal or isometric")
    ("panel-size", po::value<int>(&panel)->default_value(panel), "pixels per frame in the PNG strip");
  std::vector<std::string> files;
  po::variables_map vm;
  std::string error;
  if(!parse_command_line(argc, argv, options, files, vm, error) || vm.count("help") || files.size() != 3
     || !optimizer_name_is_known(optimize) || frames < 2 || frames > 1000 || level > 9 || panel < 8 || panel > 2048)
  {
    std::cerr << (error.empty() ? "" : error + "\n") << options;
    return vm.count("help") ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  // The output directory made, and its files checked, before the meshes are mapped.
  const std::string strip_file = files[2] + "/frames.png";
  if(!make_output_directory(files[2], error) || !check_writable(strip_file, error))
  {
    std::cerr << error << std::endl;
    return EXIT_FAILURE;
  }
  Mapped_mesh a, b;
  SMSP::Sphere_rotation rotation;
  if(!read_and_map(files[0], optimize, a, error) || !read_and_map(files[1], optimize, b, error)
     || !sphere_rotation(a, b, landmark_file, rotation, error))
  {
    std::cerr << error << std::endl;
    return EXIT_FAILURE;
  }

  Mesh sampling, on_a, on_b;
  SMSP::make_icosphere(level, sampling);
  if(!resample_both(a, b, rotation, sampling, on_a, on_b, error))
  {
    std::cerr << "resampling: " << error << std::endl;
    return EXIT_FAILURE;
  }

  align_size(on_a, on_b);

  if(!write_frames(on_a, on_b, sampling, frames, panel, files[2], error))
  {
    std::cerr << error << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "wrote " << frames << " frames of " << on_a.number_of_vertices() << " vertices and " << files[2]
            << "/frames.png" << std::endl;
  return EXIT_SUCCESS;
}
