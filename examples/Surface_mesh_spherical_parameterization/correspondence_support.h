// What transfer_attributes and morph_meshes share: tables of numbers from text files, and the
// rotation between the two spheres from a landmark file or the search; not part of the package.
#ifndef SMSP_CORRESPONDENCE_SUPPORT_H
#define SMSP_CORRESPONDENCE_SUPPORT_H

#include "mapped_mesh.h"

#include <CGAL/Surface_mesh_spherical_parameterization/sphere_correspondence.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

// The rows of numbers of a text file (blank lines skipped), all of the same length; false with
// the reason in `error`.
inline bool read_table(const std::string& file, std::vector<std::vector<double>>& table, std::string& error)
{
  std::ifstream in(file);
  if(!in)
  {
    error = file + ": cannot open the file";
    return false;
  }
  std::string line;
  for(std::size_t row = 1; std::getline(in, line); ++row)
  {
    if(line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(line);
    std::vector<double> values;
    for(double x; fields >> x;) values.push_back(x);
    if(!fields.eof() || values.empty() || (!table.empty() && table[0].size() != values.size()))
    {
      error = file + ", line " + std::to_string(row) + ": expected "
              + (table.empty() ? std::string("numbers") : std::to_string(table[0].size()) + " numbers");
      return false;
    }
    table.push_back(values);
  }
  return true;
}

// The rotation from A's sphere to B's: from the landmark file (rows of two vertex indices, A's
// then B's) if there is one, else the search; false with the reason in `error`.
inline bool sphere_rotation(const Mapped_mesh& a, const Mapped_mesh& b, const std::string& landmark_file,
                            CGAL::Surface_mesh_spherical_parameterization::Sphere_rotation& rotation, std::string& error)
{
  namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;
  if(landmark_file.empty())
    rotation = SMSP::best_sphere_rotation(a.mesh, a.sphere, b.mesh, b.sphere);
  else
  {
    std::vector<std::vector<double>> table;
    if(!read_table(landmark_file, table, error)) return false;
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    for(const std::vector<double>& row : table)
    {
      if(row.size() != 2 || row[0] < 0 || row[1] < 0 || row[0] != std::floor(row[0]) || row[1] != std::floor(row[1]))
      {
        error = landmark_file + ": expected two vertex indices per line";
        return false;
      }
      pairs.emplace_back(std::size_t(row[0]), std::size_t(row[1]));
    }
    rotation = SMSP::rotation_from_landmarks(a.mesh, a.sphere, b.mesh, b.sphere, pairs);
  }
  std::cout << "rotation: " << rotation.message << std::endl;
  error = "rotation: " + rotation.message;
  return rotation.is_valid();
}

#endif
