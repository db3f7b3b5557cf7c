// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_TWO_HALVES_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_TWO_HALVES_H

#include <cstddef>
#include <exception>
#include <thread>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace internal {

// Calls part(0, 0, n / 2) and part(1, n / 2, n): on two threads if `parallel`, the machine has
// two cores and n is at least `min_size` (a thread costs tens of microseconds), else one after
// the other. Callers combine the results of the two parts in that order, so that the result is
// the same to the bit whatever the threads used.
template <typename Part>
void on_two_halves(std::size_t n, bool parallel, Part part, std::size_t min_size = 4096)
{
  const std::size_t half = n / 2;
  if(!parallel || n < min_size || std::thread::hardware_concurrency() < 2)
  {
    part(0, std::size_t(0), half);
    part(1, half, n);
    return;
  }
  std::exception_ptr error[2];
  auto run = [&](int k, std::size_t begin, std::size_t end) {
    try
    {
      part(k, begin, end);
    }
    catch(...)
    {
      error[k] = std::current_exception();
    }
  };
  std::thread second(run, 1, half, n);
  run(0, std::size_t(0), half);
  second.join();
  for(const std::exception_ptr& e : error)
    if(e) std::rethrow_exception(e);
}

} // namespace internal
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_TWO_HALVES_H
