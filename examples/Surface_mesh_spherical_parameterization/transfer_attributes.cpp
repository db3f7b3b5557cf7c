// Transfers per-vertex values from mesh A to mesh B through their certified spherical maps and a
// rotation between the spheres (from landmark pairs, or the best one the search finds), and
// writes B as PLY with them: by default A's positions as colors (what of A each vertex of B
// corresponds to); with --attribute, the columns of a table with one row per vertex of A.
//
//   transfer_attributes [--attribute TABLE] [--landmarks PAIRS] [--optimize MODE] A B OUT.ply
#include "correspondence_support.h"
#include "program_support.h"

#include <CGAL/IO/Color.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <Eigen/Dense>

namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;

// The values of A's vertices, in the property map "v:values": A's positions scaled to its
// bounding box (as colors) without a table, else the table's rows.
Mesh::Property_map<Mesh::Vertex_index, Eigen::VectorXd> attach_values(Mesh& mesh,
                                                                 const std::vector<std::vector<double>>& table)
{
  auto values = mesh.add_property_map<Mesh::Vertex_index, Eigen::VectorXd>("v:values").first;
  if(table.empty())
  {
    const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
    for(Mesh::Vertex_index v : vertices(mesh))
    {
      const K::Point_3& p = mesh.point(v);
      values[v] = Eigen::Vector3d((p.x() - box.xmin()) / (box.xmax() - box.xmin()),
                                  (p.y() - box.ymin()) / (box.ymax() - box.ymin()),
                                  (p.z() - box.zmin()) / (box.zmax() - box.zmin()));
    }
  }
  else
    for(Mesh::Vertex_index v : vertices(mesh))
      values[v] = Eigen::Map<const Eigen::VectorXd>(table[v.idx()].data(), Eigen::Index(table[v.idx()].size()));
  return values;
}

// B with its transferred values as the PLY writer writes them: colors (columns == 0), or one
// double property per column.
Mesh mesh_with_values(const Mesh& b, Mesh::Property_map<Mesh::Vertex_index, Eigen::VectorXd> values,
                      std::size_t columns)
{
  Mesh out = b;
  auto copied_sphere = out.add_property_map<Mesh::Vertex_index, K::Point_3>("v:smsp_sphere").first;
  auto copied_values = out.add_property_map<Mesh::Vertex_index, Eigen::VectorXd>("v:values").first;
  out.remove_property_map(copied_sphere);
  out.remove_property_map(copied_values);
  if(columns == 0)
  {
    auto color = out.add_property_map<Mesh::Vertex_index, CGAL::IO::Color>("v:color").first;
    for(Mesh::Vertex_index v : vertices(out))
    {
      const Eigen::Vector3d c = values[v].cwiseMax(0.).cwiseMin(1.) * 255 + Eigen::Vector3d::Constant(0.5);
      color[v] = CGAL::IO::Color((unsigned char)c[0], (unsigned char)c[1], (unsigned char)c[2]);
    }
  }
  else
    for(std::size_t k = 0; k < columns; ++k)
    {
      auto column = out.add_property_map<Mesh::Vertex_index, double>("v:attribute_" + std::to_string(k)).first;
      for(Mesh::Vertex_index v : vertices(out)) column[v] = values[v][Eigen::Index(k)];
    }
  return out;
}

int main(int argc, char** argv)
{
  namespace po = boost::program_options;
  std::string attribute_file, landmark_file, optimize = "area";
  po::options_description options("transfer_attributes [options] A B OUT.ply");
  options.add_options()("help,h", "this help")
    ("attribute", po::value<std::string>(&attribute_file),
     "a table of numbers, one row per vertex of A (default: A's positions as colors)")
    ("landmarks", po::value<std::string>(&landmark_file),
     "pairs of vertex indices of A and B, one pair per line, at least 3 (default: the search)")
    ("optimize", po::value<std::string>(&optimize)->default_value(optimize), "distortion optimizer: none, area, conformal or isometric");
  std::vector<std::string> files;
  po::variables_map vm;
  std::string error;
  if(!parse_command_line(argc, argv, options, files, vm, error) || vm.count("help") || files.size() != 3
     || !optimizer_name_is_known(optimize))
  {
    std::cerr << (error.empty() ? "" : error + "\n") << options;
    return vm.count("help") ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  Mapped_mesh a, b;
  std::vector<std::vector<double>> table;
  SMSP::Sphere_rotation rotation;
  if(!check_writable(files[2], error) || !read_and_map(files[0], optimize, a, error)
     || (!attribute_file.empty() && !read_table(attribute_file, table, error))
     || !read_and_map(files[1], optimize, b, error) || !sphere_rotation(a, b, landmark_file, rotation, error))
  {
    std::cerr << error << std::endl;
    return EXIT_FAILURE;
  }
  if(!attribute_file.empty() && table.size() != num_vertices(a.mesh))
  {
    std::cerr << attribute_file << ": " << table.size() << " rows, but mesh A has " << num_vertices(a.mesh)
              << " vertices" << std::endl;
    return EXIT_FAILURE;
  }

  const auto values_a = attach_values(a.mesh, table);
  auto values_b = b.mesh.add_property_map<Mesh::Vertex_index, Eigen::VectorXd>("v:values").first;
  const SMSP::Error_code transferred =
    SMSP::transfer_attribute(a.mesh, a.sphere, values_a, b.mesh, b.sphere, rotation, values_b);
  if(transferred != SMSP::OK)
  {
    std::cerr << "transfer: " << SMSP::get_error_message(transferred) << std::endl;
    return EXIT_FAILURE;
  }

  const Mesh out = mesh_with_values(b.mesh, values_b, table.empty() ? 0 : table[0].size());
  if(!write_replacing(files[2], [&](const std::string& file) {
       return CGAL::IO::write_PLY(file, out, CGAL::parameters::stream_precision(17));
     }))
  {
    std::cerr << files[2] << ": cannot write the file" << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "wrote " << files[2] << ": " << out.number_of_vertices() << " vertices of B with "
            << (table.empty() ? std::string("A's positions as colors")
                              : std::to_string(table[0].size()) + " columns of values")
            << std::endl;
  return EXIT_SUCCESS;
}
