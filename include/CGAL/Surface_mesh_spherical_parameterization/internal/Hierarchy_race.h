// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_HIERARCHY_RACE_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_HIERARCHY_RACE_H

#include <CGAL/Surface_mesh_spherical_parameterization/Solver_report.h>

#include <algorithm>
#include <atomic>
#include <limits>
#include <mutex>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace internal {

// Two solves of one system at once (solve 0 and solve 1, on two threads). Each counts its
// work, in units that do not depend on timing, and stops once its work exceeds the work with
// which the other converged. So the result is the converged solve of least work (ties to solve
// 0), the same whatever the threads' speeds, as if each had run alone to its end.
class Hierarchy_race
{
public:
  // Seconds between two checks of whether a solve has lost: short against a solve, long
  // against the cost of a check.
  static constexpr double race_interval = 0.1;

  explicit Hierarchy_race(const Solver_options& options) : m_options(options) {}

  void add_work(int k, double work) { m_work[k].store(m_work[k].load() + work); }
  double work(int k) const { return m_work[k].load(); }

  // Solve k cannot win any more (or the race was cancelled).
  bool lost(int k) const { return m_cancelled.load() || m_work[k].load() > m_converged[1 - k].load(); }

  void converged(int k) { m_converged[k].store(m_work[k].load()); }

  // Solve k has returned (converged or not): the other has both cores to itself.
  void ended(int k) { m_ended[k].store(true); }
  bool has_ended(int k) const { return m_ended[k].load(); }
  void cancel() { m_cancelled.store(true); }

  // The options of solve k: the limits of both, and a progress callback that ends solve k
  // when it has lost (the fallback solvers check nothing else), called often enough that the
  // loser stops soon after the winner is certified (`race_interval`); it
  // passes the user's callback, at the user's interval and one call at a time, the counts of
  // both solves and the lower of their residuals; if that returns false, both stop.
  Solver_options options(int k)
  {
    Solver_options o = m_options;
    o.progress_interval = (std::min)(m_options.progress_interval, race_interval);
    o.progress = [this, k](const Solver_progress& p) {
      if(lost(k)) return false;
      if(!m_options.progress) return true;
      std::lock_guard<std::mutex> lock(m_mutex);
      if(m_cancelled.load()) return false;  // the user's callback said so to the other solve
      m_last[k] = p;
      m_reported[k] = true;
      if(p.seconds - m_last_call < m_options.progress_interval) return true;
      m_last_call = p.seconds;
      Solver_progress both = p;
      if(m_reported[1 - k])
      {
        const Solver_progress& q = m_last[1 - k];
        both.sweeps += q.sweeps;
        both.newton_iterations += q.newton_iterations;
        both.residual = (std::min)(p.residual, q.residual);
        both.seconds = (std::max)(p.seconds, q.seconds);
      }
      if(m_options.progress(both)) return true;
      cancel();
      return false;
    };
    return o;
  }

private:
  Solver_options m_options;
  std::atomic<double> m_work[2] = {{0.}, {0.}};
  std::atomic<double> m_converged[2] = {{std::numeric_limits<double>::infinity()},
                                        {std::numeric_limits<double>::infinity()}};
  std::atomic<bool> m_ended[2] = {{false}, {false}};
  std::atomic<bool> m_cancelled{false};
  std::mutex m_mutex;
  Solver_progress m_last[2];
  bool m_reported[2] = {false, false};
  double m_last_call = 0;
};

} // namespace internal
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_HIERARCHY_RACE_H
