// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_STOP_CONDITION_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_STOP_CONDITION_H

#include <CGAL/Surface_mesh_spherical_parameterization/Solver_report.h>

#include <chrono>
#include <functional>
#include <utility>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace internal {

// The time limit and the progress callback of `Solver_options`, checked by the solvers
// between their steps.
class Stop_condition
{
public:
  explicit Stop_condition(const Solver_options& options) : m_options(options) {}

  void start()
  {
    m_start = Clock::now();
    m_last_progress = 0;
  }

  double seconds() const { return std::chrono::duration<double>(Clock::now() - m_start).count(); }

  // The level being solved, for the progress callback (0: not a multilevel solve).
  void set_level_vertices(std::size_t n) { m_level_vertices = n; }

  // One more reason to stop, asked first at every check (see internal::Hierarchy_race).
  void set_abort(std::function<bool()> abort) { m_abort = std::move(abort); }

  // true if the solve must stop now; sets `r.cancelled`.
  bool operator()(Solver_report& r, double residual, double energy = std::numeric_limits<double>::infinity())
  {
    if(r.cancelled) return true;
    if(m_abort && m_abort()) return r.cancelled = true;
    const double now = seconds();
    if(now > m_options.max_seconds) return r.cancelled = true;
    if(m_options.progress && now - m_last_progress >= m_options.progress_interval)
    {
      m_last_progress = now;
      const Solver_progress p{r.sweeps, r.newton_iterations, residual, now, m_level_vertices, energy};
      if(!m_options.progress(p)) return r.cancelled = true;
    }
    return false;
  }

private:
  typedef std::chrono::steady_clock Clock;
  const Solver_options& m_options;
  Clock::time_point m_start = Clock::now();
  double m_last_progress = 0;
  std::function<bool()> m_abort;
  std::size_t m_level_vertices = 0;
};

} // namespace internal
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_STOP_CONDITION_H
