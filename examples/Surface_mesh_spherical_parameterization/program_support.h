// What the programs (the tool, render_spheres, the benchmarks) share; not part of the package.
#ifndef SMSP_PROGRAM_SUPPORT_H
#define SMSP_PROGRAM_SUPPORT_H

#include <CGAL/Surface_mesh_spherical_parameterization/weights.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>

#include <boost/program_options.hpp>

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <unistd.h>

// Parses `options` and the positional arguments, into `files`; false with the reason in `error`.
inline bool parse_command_line(int argc, char** argv, const boost::program_options::options_description& options,
                               std::vector<std::string>& files, boost::program_options::variables_map& vm,
                               std::string& error)
{
  namespace po = boost::program_options;
  po::options_description all;
  all.add(options).add_options()("files", po::value<std::vector<std::string>>(&files));
  po::positional_options_description positional;
  positional.add("files", -1);
  try
  {
    po::store(po::command_line_parser(argc, argv).options(all).positional(positional).run(), vm);
    po::notify(vm);
  }
  catch(const std::exception& e)
  {
    error = e.what();
    return false;
  }
  return true;
}

// The weight type that weight_type_name() names `name`; false if none does.
inline bool weight_type_from_name(const std::string& name, CGAL::Surface_mesh_spherical_parameterization::Weight_type& w)
{
  typedef CGAL::Surface_mesh_spherical_parameterization::Weight_type W;
  for(W t : {W::TUTTE, W::COTANGENT, W::INVERSE_LENGTH, W::AUTHALIC})
    if(name == CGAL::Surface_mesh_spherical_parameterization::weight_type_name(t))
    {
      w = t;
      return true;
    }
  return false;
}

// The length of the diagonal of the mesh's bounding box: the scale of distances in the reports.
template <typename TriangleMesh>
double bounding_box_diagonal(const TriangleMesh& mesh)
{
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
  return std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin())
                   + CGAL::square(box.zmax() - box.zmin()));
}

// x with `digits` decimals, or in scientific notation from 10^5.
inline std::string fixed(double x, int digits)
{
  char buffer[64];
  if(x >= 1e5)
    std::snprintf(buffer, sizeof(buffer), "%.2g", x);
  else
    std::snprintf(buffer, sizeof(buffer), "%.*f", digits, x);
  return buffer;
}

// x as a user would type it (0.03, not 0.029999999999999999): for option defaults in --help.
inline std::string as_typed(double x)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.15g", x);
  return buffer;
}

// Outputs: checked before the work (check_writable(), make_output_directory()), then written
// under a temporary name beside them and renamed (write_replacing()), so that a run that fails
// or is stopped midway leaves an existing output as it was and never a half-written file.

// `file` with ".partial" before its extension: the writers choose the format by the extension.
inline std::string temporary_name(const std::string& file)
{
  const std::filesystem::path p(file);
  return (p.parent_path() / (p.stem().string() + ".partial" + p.extension().string())).string();
}

// Whether `file` can be written: its temporary file is created, then removed.
inline bool check_writable(const std::string& file, std::string& error)
{
  const std::string temporary = temporary_name(file);
  const bool writable = std::ofstream(temporary).good();
  std::remove(temporary.c_str());
  if(!writable) error = "cannot write " + file + " (does its directory exist, is it writable?)";
  return writable;
}

// Creates `dir` and its parents if needed.
inline bool make_output_directory(const std::string& dir, std::string& error)
{
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if(!ec && std::filesystem::is_directory(dir)) return true;
  error = "cannot create the directory " + dir + (ec ? ": " + ec.message() : std::string(""));
  return false;
}

// Writes `file` by `write(temporary name)`, then renames it over `file`; false, and `file`
// untouched, if either fails.
template <typename Write>
bool write_replacing(const std::string& file, Write write)
{
  const std::string temporary = temporary_name(file);
  if(write(temporary) && std::rename(temporary.c_str(), file.c_str()) == 0) return true;
  std::remove(temporary.c_str());
  return false;
}

// The default memory limit, three quarters of the physical memory, leaves room for the rest of
// the machine; 0 if unknown.
inline double default_memory_limit_mb()
{
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? 0.75 * double(pages) * double(page) / 1e6 : 0;
}

// Process tuning, which changes the whole program's allocator: a library must not do it for its
// users. Called once at the start: makes glibc's malloc keep the memory that the solvers free, for
// reuse, instead of returning it to the system; false where it cannot (not glibc).
//
// Each Newton step allocates and frees buffers of megabytes (the Newton matrix, trial
// positions, tangent bases). glibc serves large blocks with fresh pages and returns them when
// freed, so each new block costs a page fault for each 4 KB page written first; on a virtual
// machine that is a large part of a factorization's time. Memory no longer in use then stays
// in the process for later allocations, and the peak can grow.
inline bool keep_freed_memory()
{
#ifdef __GLIBC__
  const int limit = 1 << 30;  // blocks below 1 GiB come from the heap, which is never trimmed
  return mallopt(M_MMAP_THRESHOLD, limit) == 1 && mallopt(M_TRIM_THRESHOLD, limit) == 1;
#else
  return false;
#endif
}

#endif
