// Writes the header mutations of file_mutations.h, made from a bundled mesh, as seeds of
// fuzz_read: the first byte names the format, the rest is the file.
//   make_read_seeds MESH.off DIR
#include "../file_mutations.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <fstream>
#include <iostream>

int main(int argc, char** argv)
{
  if(argc != 3) { std::cerr << "usage: make_read_seeds MESH.off DIR" << std::endl; return 1; }
  std::vector<CGAL::Simple_cartesian<double>::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  if(!CGAL::IO::read_polygon_soup(argv[1], points, polygons)) { std::cerr << "cannot read " << argv[1] << std::endl; return 1; }
  smsp_test::Soup soup;
  for(const auto& p : points) soup.points.push_back({p.x(), p.y(), p.z()});
  for(const auto& f : polygons)
    if(f.size() == 3) soup.triangles.push_back({f[0], f[1], f[2]});
  const std::vector<smsp_test::Mutated_file> files = smsp_test::header_mutations(soup);
  const std::string formats = ".off.obj.ply.stl";
  for(std::size_t i = 0; i < files.size(); ++i)
  {
    std::ofstream out(std::string(argv[2]) + "/mutation_" + std::to_string(i) + ".seed", std::ios::binary);
    out.put(char(formats.find(files[i].extension) / 4));
    out.write(files[i].bytes.data(), std::streamsize(files[i].bytes.size()));
  }
  std::cout << files.size() << " header mutations of " << argv[1] << " written to " << argv[2] << std::endl;
  return 0;
}
