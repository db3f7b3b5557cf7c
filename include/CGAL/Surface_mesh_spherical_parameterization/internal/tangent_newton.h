// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_TANGENT_NEWTON_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_TANGENT_NEWTON_H

#include <CGAL/Surface_mesh_spherical_parameterization/internal/Spherical_system.h>

#include <CGAL/Eigen_sparse_matrix.h>
#include <CGAL/assertions.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {
namespace internal {

// Riemannian Newton on the product of unit spheres for the 4n equations with alpha eliminated:
// 2 tangent unknowns per vertex, Hessian blocks (d_i - alpha_i) I_2 on the diagonal and
// -w_ij T_i^T T_j off it. Rotations are a 3-dimensional null space; the gauge fixes vertex a
// and the component of vertex b along the rotation about x_a, and drops the matching three
// equations, which the identity sum_i x_i x (L x)_i = 0 makes redundant at a solution (away
// from one, see correct_gauge()).
template <typename LinearSolverTraits>
class Tangent_newton
{
public:
  // With `mobius_steps`, the part of each step that is a Mobius boost (see split_boost()) is
  // taken as that conformal map, and its length is searched apart from the rest of the step.
  // With `refreeze`, a shift whose steps all fail freezes the vertices of the faces that turn
  // over at step length 1/8 (not only at the shortest one) and is solved again with them
  // frozen, up to refreeze_rounds() times while that freezes more vertices, before the next
  // shift: one step can freeze hundreds of vertices at once, after which the steps converge
  // mostly unshifted (see the manual).
  explicit Tangent_newton(const LinearSolverTraits& solver, bool mobius_steps = false, bool refreeze = false)
    : m_solver(solver), m_mobius_steps(mobius_steps), m_refreeze(refreeze)
  {}

  static int refreeze_rounds() { return 3; }

  // The number of steps taken after refreezing.
  std::size_t refrozen_steps() const { return m_refrozen_steps; }

  // The factorizations and trial steps done so far: their counts measure work independently
  // of timing (see internal::Hierarchy_race).
  std::size_t factorizations() const { return m_factorizations; }
  std::size_t back_solves() const { return m_back_solves; }
  std::size_t trials() const { return m_trials; }

  enum Outcome { STEP_TAKEN, NO_DESCENT, SOLVER_FAILED };

  // One Newton step with backtracking: accepted only if the sum of squared residuals decreases
  // and, when `keep_positive`, no face becomes non-positive (exact test). `must_stop()` (the
  // time limit and the progress callback) is asked before each shift but the first: on large
  // meshes one shift costs seconds.
  template <typename MustStop>
  Outcome step(const Spherical_system& s, Positions& x, double& res, bool keep_positive, MustStop must_stop)
  {
    // Levenberg-Marquardt: if the plain Newton step (shift 0) fails to factor or to descend
    // within a few halvings, the same system is solved again with a growing shift * d_i I_2
    // on the diagonal, which shortens the step and turns it toward the gradient.
    // Active set: a face nearly flat at the start can turn over for every step length and so
    // block every step. When positivity is kept, the vertices of the faces that turned over
    // even for the shortest step of one shift are frozen (their unknowns and equations
    // dropped) for the next shifts, so that the rest of the mesh still moves; with refreezing,
    // those that turned over at step length 1/8, and the shift is solved again first.
    Step_workspace w(s.n);
    w.a = 0;
    w.b = tangent_bases(x, w.a, w.t1, w.t2);
    const double merit = residual_norms(s, x).second;
    // Where the equations left out by the gauge hold most of the merit, the pinned step
    // cannot lower it (see correct_gauge()): the step of the whole system is taken instead.
    const Eigen::Vector3d rb = tangent_residual(s, x, w.b);
    const double gauge_part =
      tangent_residual(s, x, w.a).squaredNorm() + CGAL::square(rb.dot(x[w.a].cross(x[w.b]).normalized()));
    const bool whole_system = gauge_part > 0.5 * merit;
    const double collapse = collapse_ratio(s, x);
    bool factored = false;
    std::vector<double> shifts = {0., 1e-4, 1e-1, 10.};
    if(m_shift > 0)
    {
      shifts.clear();
      for(double shift = m_shift; shift < 11; shift *= 10) shifts.push_back(shift);
    }
    for(std::size_t i_shift = 0; i_shift < shifts.size(); ++i_shift)
    {
      const double shift = shifts[i_shift];
      for(int round = 0; round <= (m_refreeze ? refreeze_rounds() : 0); ++round)
      {
        if((i_shift > 0 || round > 0) && must_stop()) return factored ? NO_DESCENT : SOLVER_FAILED;
        if(number_unknowns(w.a, w.b, w.frozen, w.id1, w.id2) == 0) return factored ? NO_DESCENT : SOLVER_FAILED;  // every vertex frozen
        if(!solve_shifted(s, x, shift, whole_system, w)) break;
        factored = true;
        const double t_min = shift == 0 ? 1e-4 : 0.1;
        Eigen::Vector3d full_boost = Eigen::Vector3d::Zero();
        if(m_mobius_steps) full_boost = split_boost(x, tangent_vectors(w.D, w.t1, w.t2, w.id1, w.id2), w.rest);
        if(line_search(s, x, res, w, t_min, full_boost, merit, keep_positive, collapse))
        {
          m_shift = w.taken_length < 1 ? shift : (shift >= 1e-3 ? shift / 10 : 0.);
          m_refrozen_steps += round > 0;
          return STEP_TAKEN;
        }
        if(!keep_positive) break;
        const double t_freeze = m_refreeze ? (std::max)(t_min, 0.125) : t_min;
        if(!freeze_turned_faces(s, x, t_freeze, full_boost, w)) break;
      }
    }
    return factored ? NO_DESCENT : SOLVER_FAILED;
  }

  // The plain Newton step at x (shift 0, no vertex frozen) as tangent vectors `d`: the
  // pinned step, or with `whole_system` the step of all the equations. For tests.
  bool direction(const Spherical_system& s, const Positions& x, bool whole_system, Positions& d)
  {
    std::vector<Eigen::Vector3d> t1, t2;
    const std::size_t a = 0;
    const std::size_t b = tangent_bases(x, a, t1, t2);
    std::vector<long> id1(s.n), id2(s.n);
    number_unknowns(a, b, std::vector<char>(s.n, 0), id1, id2);
    const long m = long(2 * s.n);
    Vector B(m), D(m);
    Matrix A(static_cast<int>(m));
    assemble(s, x, t1, t2, id1, id2, 0., A, B);
    double det = 1;
    if(!m_solver.factor(A, det) || !m_solver.linear_solver(B, D) || det != 1) return false;
    if(whole_system && !correct_gauge(s, x, t1, t2, id1, id2, a, b, 0., D)) return false;
    d = tangent_vectors(D, t1, t2, id1, id2);
    return true;
  }

  // The length (rapidity) at which one of the boosts tried is capped.
  static double boost_cap() { return 0.3; }

  // Splits the step d (tangent vectors) into a Mobius boost, the field c - (c . x_i) x_i,
  // and the rest, by least squares together with a rotation w x x_i, which is a pure gauge and
  // dropped. Returns c. Why: away from a solution, the Newton step is often almost entirely
  // such a boost and rotation, radians long; the linearized boost
  // x_i + c - (c . x_i) x_i folds the sphere once |c| > 1, where the boost itself keeps every
  // small face positive.
  static Eigen::Vector3d split_boost(const Positions& x, const Positions& d, Positions& rest)
  {
    typedef Eigen::Matrix<double, 6, 1> Vector6;
    Eigen::Matrix<double, 6, 6> G = Eigen::Matrix<double, 6, 6>::Zero();
    Vector6 h = Vector6::Zero();
    // The six fields at x_i, computed twice rather than stored (144 bytes per vertex).
    auto fields = [&x](std::size_t i) {
      Eigen::Matrix<double, 3, 6> f;
      for(int k = 0; k < 3; ++k)
      {
        const Eigen::Vector3d e = Eigen::Vector3d::Unit(k);
        f.col(k) = e - e.dot(x[i]) * x[i];
        f.col(k + 3) = e.cross(x[i]);
      }
      return f;
    };
    rest = d;
    for(std::size_t i = 0; i < x.size(); ++i)
    {
      const Eigen::Matrix<double, 3, 6> f = fields(i);
      G += f.transpose() * f;
      h += f.transpose() * d[i];
    }
    const Vector6 c = G.ldlt().solve(h);
    if(!c.allFinite()) return Eigen::Vector3d::Zero();
    for(std::size_t i = 0; i < x.size(); ++i) rest[i] -= fields(i) * c;
    return c.head<3>();
  }

  // A Mobius step: the flow of the boost field c - (c . x) x for time 1 (each point slides
  // toward c/|c| along its great circle, tan(theta/2) shrinking by exp(-|c|)), plus t times
  // the rest, carried along by the differential of that conformal map (which scales the
  // tangent plane by sin(theta) / sin(theta0)). Without trigonometric functions: with
  // P = 1 + cos(theta0), M = 1 - cos(theta0) and q = exp(-2|c|), tan^2(theta0/2) = M / P gives
  // cos(theta) = (P - q M) / (P + q M) and sin(theta) = 2 exp(-|c|) sin(theta0) / (P + q M),
  // whose denominator is at least 2 min(1, q). The smaller of P and M is taken as
  // sin^2(theta0) over the other, from the direction of x_i alone: near -c/|c|, where the map
  // expands by up to exp(|c|), 1 + cos(theta0) itself would lose its leading digits. No trig
  // functions: they were a visible share of the solve's time (see the manual).
  static void boost_trial(const Positions& x, const Eigen::Vector3d& c, const Positions& rest, double t,
                          Positions& trial)
  {
    const double length = c.norm();
    const double decay = std::exp(-length), q = decay * decay;
    const Eigen::Vector3d u = length > 0 ? Eigen::Vector3d(c / length) : c;  // the direction of the boost
    for(std::size_t i = 0; i < x.size(); ++i)
    {
      Eigen::Vector3d y = x[i], r = rest[i];
      if(length > 0)
      {
        double cos0 = u.dot(y);
        Eigen::Vector3d e = y - cos0 * u;
        double sin0 = e.norm();
        if(sin0 > 0)
        {
          e /= sin0;
          const double radius = std::sqrt(cos0 * cos0 + sin0 * sin0);
          cos0 /= radius;
          sin0 /= radius;
          const double P = cos0 >= 0 ? 1 + cos0 : sin0 * sin0 / (1 - cos0);
          const double M = cos0 >= 0 ? sin0 * sin0 / (1 + cos0) : 1 - cos0;
          const double denominator = P + q * M;
          const double cos1 = (P - q * M) / denominator, scale = 2 * decay / denominator, sin1 = scale * sin0;
          const Eigen::Vector3d along0 = cos0 * e - sin0 * u;
          const Eigen::Vector3d along = cos1 * e - sin1 * u;
          const Eigen::Vector3d across = u.cross(e);
          r = scale * (r.dot(along0) * along + r.dot(across) * across);
          y = cos1 * u + sin1 * e;
        }
      }
      trial[i] = (y + t * r).normalized();
    }
  }

private:
  typedef typename LinearSolverTraits::Matrix Matrix;
  typedef typename LinearSolverTraits::Vector Vector;

  // What one step keeps between its shifts and rounds: the tangent bases, the numbering of
  // the unknowns (frozen vertices have none), the solution, and the trial positions.
  struct Step_workspace
  {
    explicit Step_workspace(std::size_t n)
      : id1(n), id2(n), frozen(n, 0), B(long(2 * n)), D(long(2 * n)), trial(n), best_trial(n)
    {}
    std::vector<Eigen::Vector3d> t1, t2;
    std::size_t a = 0, b = 0;  // the vertices of the gauge
    std::vector<long> id1, id2;
    std::vector<char> frozen;
    Vector B, D;
    Positions trial, best_trial, rest;
    double taken_length = 1;  // of the step taken by line_search()
  };

  // Solves the Newton system with `shift` into w.D; false if it does not factor, is not
  // finite, or the gauge cannot be corrected.
  bool solve_shifted(const Spherical_system& s, const Positions& x, double shift, bool whole_system, Step_workspace& w)
  {
    const long m = long(2 * s.n);  // every component keeps its row (see assemble())
    Matrix A(static_cast<int>(m));  // the (rows, columns) constructor of CGAL 5.5.1 reads an uninitialized flag
    assemble(s, x, w.t1, w.t2, w.id1, w.id2, shift, A, w.B);
    double det = 1;
    ++m_factorizations;
    if(!m_solver.factor(A, det)) return false;
    ++m_back_solves;
    if(!m_solver.linear_solver(w.B, w.D) || det != 1) return false;
    for(long k = 0; k < m; ++k)
      if(!std::isfinite(w.D[k])) return false;
    return !whole_system || correct_gauge(s, x, w.t1, w.t2, w.id1, w.id2, w.a, w.b, shift, w.D);
  }

  // The positions after the step w.D of length t (with the Mobius boost `boost` when
  // m_mobius_steps), into w.trial.
  void make_trial(const Positions& x, double t, const Eigen::Vector3d& boost, Step_workspace& w) const
  {
    if(m_mobius_steps)
    {
      boost_trial(x, boost, w.rest, t, w.trial);
      return;
    }
    for(std::size_t i = 0; i < x.size(); ++i)
    {
      Eigen::Vector3d y = x[i];
      if(w.id1[i] >= 0) y += t * w.D[w.id1[i]] * w.t1[i];
      if(w.id2[i] >= 0) y += t * w.D[w.id2[i]] * w.t2[i];
      w.trial[i] = y.normalized();
    }
  }

  // Step lengths 1, 1/2, ... down to t_min: the first whose best trial lowers the merit is
  // taken (x, res and w.taken_length updated). Each step length t is tried with boosts of
  // the lengths below: the Newton step's (the whole boost, t |c|), that one capped at
  // boost_cap(), a quarter and a sixteenth of it, and none; the one with the lowest merit is
  // kept. The boost is searched apart from the rest because the residual depends on it only
  // weakly: near a solution, the Newton boost is often radians long while the rest of the step
  // is short, and taken together both are cut short.
  bool line_search(const Spherical_system& s, Positions& x, double& res, Step_workspace& w, double t_min,
                   const Eigen::Vector3d& full_boost, double merit, bool keep_positive, double collapse)
  {
    auto trial_at = [&](double t, const Eigen::Vector3d& boost) { make_trial(x, t, boost, w); };
    const double boost_length = full_boost.norm();
    for(double t = 1; t > t_min; t *= 0.5)
    {
      std::pair<double, double> best(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
      const double full = t * boost_length;
      const double lengths[5] = {full, (std::min)(full, boost_cap()), full / 4, full / 16, 0.};
      for(int k = 0; k < (m_mobius_steps && full > 0 ? 5 : 1); ++k)
      {
        if(k == 1 && full <= boost_cap()) continue;  // the same boost as k = 0
        const Eigen::Vector3d boost = full > 0 ? Eigen::Vector3d(full_boost * (lengths[k] / boost_length)) : full_boost;
        const std::pair<double, double> r = trial_merit(s, boost, t, trial_at, w.trial, merit, keep_positive, collapse);
        ++m_trials;
        if(r.second < best.second)
        {
          best = r;
          w.best_trial.swap(w.trial);  // make_trial() overwrites every entry of trial
        }
      }
      if(best.second < merit)
      {
        x.swap(w.best_trial);
        res = best.first;
        w.taken_length = t;
        return true;
      }
    }
    return false;
  }

  // Freezes the vertices of the faces that the step of length t_freeze turns over; false if
  // there are no new ones.
  bool freeze_turned_faces(const Spherical_system& s, const Positions& x, double t_freeze,
                           const Eigen::Vector3d& full_boost, Step_workspace& w) const
  {
    make_trial(x, t_freeze, t_freeze * full_boost, w);
    bool more = false;
    for(const auto& f : s.faces)
      if(!is_positive(w.trial[f[0]], w.trial[f[1]], w.trial[f[2]]) && is_positive(x[f[0]], x[f[1]], x[f[2]]))
        for(std::size_t v : f)
        {
          more = more || !w.frozen[v];
          w.frozen[v] = 1;
        }
    return more;
  }

  // The trial step of length t (with Mobius steps, with boost c) and its residual norms; the
  // merit is infinite if the step is refused: when `keep_positive` and some face is not
  // positive, or when it moves toward the collapsed state (the trivial zero of the residual).
  template <typename MakeTrial>
  static std::pair<double, double> trial_merit(const Spherical_system& s, const Eigen::Vector3d& c, double t,
                                               MakeTrial& make_trial, const Positions& trial, double merit,
                                               bool keep_positive, double collapse)
  {
    make_trial(t, c);
    const std::pair<double, double> r = residual_norms(s, trial);
    const double refused = std::numeric_limits<double>::infinity();
    if(!(r.second < merit) || (keep_positive && !all_faces_positive(s, trial))
       || collapse_ratio(s, trial) > (std::max)(0.5, collapse))
      return std::make_pair(refused, refused);
    return r;
  }

  // Orthonormal tangent bases at every vertex; returns the gauge vertex b, the one farthest
  // from the axis through x_a, whose t1 is along x_a x x_b (the rotation about x_a moves b
  // along it).
  static std::size_t tangent_bases(const Positions& x, std::size_t a, std::vector<Eigen::Vector3d>& t1,
                                   std::vector<Eigen::Vector3d>& t2)
  {
    const std::size_t n = x.size();
    std::size_t b = a == 0 ? 1 : 0;
    double best = -1;
    for(std::size_t i = 0; i < n; ++i)
    {
      const double c = x[a].cross(x[i]).squaredNorm();
      if(i != a && c > best) { best = c; b = i; }
    }
    t1.resize(n);
    t2.resize(n);
    for(std::size_t i = 0; i < n; ++i)
    {
      Eigen::Vector3d axis = Eigen::Vector3d::Zero();
      int k;
      x[i].cwiseAbs().minCoeff(&k);
      axis[k] = 1;
      t1[i] = (i == b ? x[a].cross(x[i]) : x[i].cross(axis)).normalized();
      t2[i] = x[i].cross(t1[i]).normalized();
    }
    return b;
  }

  // Unknowns: vertex a and frozen vertices have none, vertex b only its t2 component; id1[i]
  // and id2[i] are -1 where there is none. Returns the number of unknowns. The matrix keeps
  // the layout of every unknown (row 2i + p for component p of vertex i, see assemble()).
  static long number_unknowns(std::size_t a, std::size_t b, const std::vector<char>& frozen, std::vector<long>& id1,
                              std::vector<long>& id2)
  {
    long m = 0;
    for(std::size_t i = 0; i < frozen.size(); ++i)
    {
      const bool moves = i != a && !frozen[i];
      id1[i] = moves && i != b ? long(2 * i) : -1;
      id2[i] = moves ? long(2 * i + 1) : -1;
      m += (id1[i] >= 0) + (id2[i] >= 0);
    }
    return m;
  }

  // Hessian blocks and right-hand side -g in the tangent bases; `shift` scales a d_i I_2 term.
  // The matrix has a row and a column for each of the 2n components, also those without an
  // unknown: there the diagonal is 1, the right-hand side 0 and the couplings explicit zeros,
  // so that the solution is 0 there and the same elsewhere. The pattern is then that of the
  // mesh whatever the gauge vertex b and the frozen vertices, and the linear solver analyzes
  // it once per level instead of after every freezing, unfreezing or new b.
  static void assemble(const Spherical_system& s, const Positions& x, const std::vector<Eigen::Vector3d>& t1,
                       const std::vector<Eigen::Vector3d>& t2, const std::vector<long>& id1,
                       const std::vector<long>& id2, double shift, Matrix& A, Vector& B)
  {
    // Entries per column, which are those per row (the matrix is symmetric): the diagonal and
    // the two components of each neighbour.
    std::vector<int> count(2 * s.n);
    for(std::size_t i = 0; i < s.n; ++i)
      count[2 * i] = count[2 * i + 1] = 1 + 2 * int(s.offset[i + 1] - s.offset[i]);
    set_entries(A, count, [&](auto&& entry) {
      for(std::size_t i = 0; i < s.n; ++i)
      {
        const Eigen::Vector3d sum = neighbor_sum(s, x, i);
        const double diag = x[i].dot(sum);  // d_i - alpha_i
        const bool moves[2] = {id1[i] >= 0, id2[i] >= 0};
        const Eigen::Vector3d* ti[2] = {&t1[i], &t2[i]};
        for(int p = 0; p < 2; ++p)
        {
          const long r = long(2 * i) + p;
          B[r] = moves[p] ? ti[p]->dot(sum) : 0.;
          entry(r, r, moves[p] ? diag + shift * s.degree[i] : 1.);
          for(std::size_t k = s.offset[i]; k < s.offset[i + 1]; ++k)
          {
            const std::size_t j = s.neighbor[k];
            const bool moves_j[2] = {id1[j] >= 0, id2[j] >= 0};
            const Eigen::Vector3d* tj[2] = {&t1[j], &t2[j]};
            for(int q = 0; q < 2; ++q)
              entry(r, long(2 * j) + q, moves[p] && moves_j[q] ? -s.weight[k] * ti[p]->dot(*tj[q]) : 0.);
          }
        }
      }
    });
  }

  // Writes the entries that `for_each_entry(entry)` passes to `entry(row, column, value)`, each
  // (row, column) once and rows in increasing order, with set_coef(); `count` holds the number
  // of entries of each column.
  template <typename AnyMatrix, typename ForEachEntry>
  static void set_entries(AnyMatrix& A, const std::vector<int>&, ForEachEntry for_each_entry)
  {
    for_each_entry([&](long r, long c, double v) { A.set_coef(r, c, v, true); });
  }

  // The same for CGAL::Eigen_sparse_matrix, written directly into its compressed arrays: its
  // set_coef() collects triplets in a vector reserved for one entry per row, which grows by
  // copies to the millions of entries of a large Newton matrix, and is then sorted into the
  // matrix through a transposed copy (and Eigen's insert() into reserved columns, then
  // makeCompressed(), copy each entry twice). Rows come in increasing order, so each entry goes
  // at the end of its column. Same matrix.
  template <typename ForEachEntry>
  static void set_entries(CGAL::Eigen_sparse_matrix<double>& A, const std::vector<int>& count,
                          ForEachEntry for_each_entry)
  {
    typename CGAL::Eigen_sparse_matrix<double>::EigenType& M = A.eigen_object();  // compressed, empty
    int* outer = M.outerIndexPtr();
    for(std::size_t c = 0; c < count.size(); ++c) outer[c + 1] = outer[c] + count[c];
    M.resizeNonZeros(outer[count.size()]);
    std::vector<int> next(outer, outer + count.size());
    int* inner = M.innerIndexPtr();
    double* value = M.valuePtr();
    for_each_entry([&](long r, long c, double v) {
      const int k = next[c]++;
      CGAL_assertion(k < outer[c + 1]);  // `count` is exact: the neighbours of a system are symmetric
      inner[k] = static_cast<int>(r);
      value[k] = v;
    });
  }

  typedef std::vector<Eigen::Vector2d> Tangents;

  // The residual of vertex i, (L x)_i projected on the tangent plane (up to sign).
  static Eigen::Vector3d tangent_residual(const Spherical_system& s, const Positions& x, std::size_t i)
  {
    const Eigen::Vector3d u = neighbor_sum(s, x, i);
    return u - x[i].dot(u) * x[i];
  }

  // The unknowns K in the tangent bases of all vertices (0 where a vertex has no unknown).
  static Tangents unpack(const Vector& K, const std::vector<long>& id1, const std::vector<long>& id2)
  {
    Tangents V(id1.size(), Eigen::Vector2d::Zero());
    for(std::size_t i = 0; i < id1.size(); ++i)
    {
      if(id1[i] >= 0) V[i][0] = K[id1[i]];
      if(id2[i] >= 0) V[i][1] = K[id2[i]];
    }
    return V;
  }

  // The unknowns K as tangent vectors (zero where a vertex has no unknown).
  static Positions tangent_vectors(const Vector& K, const std::vector<Eigen::Vector3d>& t1,
                                   const std::vector<Eigen::Vector3d>& t2, const std::vector<long>& id1,
                                   const std::vector<long>& id2)
  {
    const Tangents V = unpack(K, id1, id2);
    Positions d(V.size());
    for(std::size_t i = 0; i < V.size(); ++i) d[i] = V[i][0] * t1[i] + V[i][1] * t2[i];
    return d;
  }

  // The system matrix (diagonal `diag`) times V (V in the tangent bases of all vertices), on
  // every row, also the rows the gauge and the frozen vertices leave out.
  static Tangents apply(const Spherical_system& s, const std::vector<Eigen::Vector3d>& t1,
                        const std::vector<Eigen::Vector3d>& t2, const std::vector<double>& diag, const Tangents& V)
  {
    Tangents W(s.n);
    for(std::size_t i = 0; i < s.n; ++i)
    {
      Eigen::Vector3d v = Eigen::Vector3d::Zero();
      for(std::size_t k = s.offset[i]; k < s.offset[i + 1]; ++k)
      {
        const std::size_t j = s.neighbor[k];
        v += s.weight[k] * (V[j][0] * t1[j] + V[j][1] * t2[j]);
      }
      W[i] = diag[i] * V[i] - Eigen::Vector2d(t1[i].dot(v), t2[i].dot(v));
    }
    return W;
  }

  // The gauge leaves out the equations of a and the t1 equation of b. By the identity
  // sum_i x_i x (L x)_i = 0 they follow from the others at a solution, but elsewhere they
  // take up the torque of all the other residuals, and the pinned step does not lower them
  // to first order, so that they can hold almost all of the merit and every step is refused.
  // The step of the whole system (all 2n equations, the three rotations
  // as extra unknowns) is found from the pinned factorization with three more solves (a
  // bordered system), and its rotation part, which moves no face, is dropped.
  bool correct_gauge(const Spherical_system& s, const Positions& x, const std::vector<Eigen::Vector3d>& t1,
                     const std::vector<Eigen::Vector3d>& t2, const std::vector<long>& id1,
                     const std::vector<long>& id2, std::size_t a, std::size_t b, double shift, Vector& D)
  {
    const std::size_t n = s.n;
    const long m = static_cast<long>(D.size());
    std::vector<double> diag(n);
    for(std::size_t i = 0; i < n; ++i) diag[i] = x[i].dot(neighbor_sum(s, x, i)) + shift * s.degree[i];
    const std::pair<std::size_t, int> left_out[3] = {{a, 0}, {a, 1}, {b, 0}};
    // Step D - sum_k c_k Z_k on the unknowns, plus the rotations c_k R_k everywhere, where
    // A Z_k = (A R_k) on the rows kept; c solves the three rows left out.
    const Tangents AD = apply(s, t1, t2, diag, unpack(D, id1, id2));
    Eigen::Matrix3d S;
    Eigen::Vector3d r;
    std::vector<Vector> Z(3, Vector(m));
    for(int k = 0; k < 3; ++k)
    {
      Tangents R(n);
      for(std::size_t i = 0; i < n; ++i)
      {
        const Eigen::Vector3d v = Eigen::Vector3d::Unit(k).cross(x[i]);
        R[i] = Eigen::Vector2d(t1[i].dot(v), t2[i].dot(v));
      }
      const Tangents AR = apply(s, t1, t2, diag, R);
      Vector Y(m);
      for(std::size_t i = 0; i < n; ++i)
      {
        Y[2 * i] = id1[i] >= 0 ? AR[i][0] : 0.;  // 0 on the rows without an unknown (see assemble())
        Y[2 * i + 1] = id2[i] >= 0 ? AR[i][1] : 0.;
      }
      if(!m_solver.linear_solver(Y, Z[k])) return false;
      const Tangents AZ = apply(s, t1, t2, diag, unpack(Z[k], id1, id2));
      for(int q = 0; q < 3; ++q)
      {
        const std::size_t i = left_out[q].first;
        const int p = left_out[q].second;
        S(q, k) = AR[i][p] - AZ[i][p];
      }
    }
    for(int q = 0; q < 3; ++q)
    {
      const std::size_t i = left_out[q].first;
      const int p = left_out[q].second;
      r[q] = (p == 0 ? t1[i] : t2[i]).dot(neighbor_sum(s, x, i)) - AD[i][p];
    }
    const Eigen::Vector3d c = S.fullPivLu().solve(r);
    if(!c.allFinite()) return true;  // keep the pinned step
    for(long k = 0; k < m; ++k) D[k] -= c[0] * Z[0][k] + c[1] * Z[1][k] + c[2] * Z[2][k];
    return true;
  }

  LinearSolverTraits m_solver;
  // A step starts from the Levenberg-Marquardt shift of the last step taken (divided by ten if
  // that step was whole), not from 0: where plain Newton steps keep failing, this saves their
  // factorizations.
  double m_shift = 0;
  bool m_mobius_steps;
  bool m_refreeze;
  std::size_t m_refrozen_steps = 0;
  std::size_t m_factorizations = 0, m_back_solves = 0, m_trials = 0;
};

} // namespace internal
} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_INTERNAL_TANGENT_NEWTON_H
