// The scaling series of the benchmarks: a mesh Loop-subdivided 1, 2, ... times, written to the
// temporary directory, and the growth exponent of a time over such a series.

#ifndef SMSP_BENCHMARK_LOOP_SERIES_H
#define SMSP_BENCHMARK_LOOP_SERIES_H

#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh_spherical_parameterization/IO/read_triangle_mesh.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

// Files of `file` subdivided 1 to `loops` times (empty if it cannot be read); the caller removes
// them (remove_files()).
template <typename Point>
std::vector<std::string> loop_series(const std::string& file, int loops)
{
  CGAL::Surface_mesh<Point> mesh;
  std::vector<std::string> files;
  if(!CGAL::Surface_mesh_spherical_parameterization::IO::read_triangle_mesh(file, mesh).is_valid()) return files;
  for(int k = 1; k <= loops; ++k)
  {
    CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(1));
    const std::string out = (std::filesystem::temp_directory_path()
                             / ("loop" + std::to_string(k) + "_" + std::filesystem::path(file).filename().string())).string();
    CGAL::IO::write_polygon_mesh(out, mesh, CGAL::parameters::stream_precision(17));
    files.push_back(out);
  }
  return files;
}

inline void remove_files(const std::vector<std::string>& files)
{
  for(const std::string& f : files) std::remove(f.c_str());
}

// Least-squares slope of log(seconds) over log(vertices), for (vertices, seconds) pairs.
inline double growth_exponent(const std::vector<std::pair<double, double>>& series)
{
  double mx = 0, my = 0, sxy = 0, sxx = 0;
  for(const auto& p : series) { mx += std::log(p.first) / series.size(); my += std::log(p.second) / series.size(); }
  for(const auto& p : series)
  {
    sxy += (std::log(p.first) - mx) * (std::log(p.second) - my);
    sxx += (std::log(p.first) - mx) * (std::log(p.first) - mx);
  }
  return sxy / sxx;
}

#endif // SMSP_BENCHMARK_LOOP_SERIES_H
