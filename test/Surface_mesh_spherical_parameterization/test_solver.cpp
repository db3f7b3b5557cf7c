// The whole path on the bundled meshes: Tutte, inverse-length and authalic weights reach a
// residual <= 1e-10 and an embedding the exact certificate accepts. Also: Polyhedron_3,
// inward-oriented input, and (with ../shared) that no uncertified result is called a success.
// The linear solvers: Block_LDLT against dense LU and SimplicialLDLT, the pattern-reusing traits.
#include "test_support.h"

#include <CGAL/surface_mesh_spherical_parameterization.h>
#include <CGAL/subdivision_method_3.h>
#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/boost/graph/copy_face_graph.h>

#include <Eigen/LU>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <thread>

namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;

static const SMSP::Weight_type required[] = {SMSP::Weight_type::TUTTE, SMSP::Weight_type::INVERSE_LENGTH,
                                             SMSP::Weight_type::AUTHALIC};

template <typename Solver = SMSP::Relaxation_Newton_solver<> >
static SMSP::Parameterization_result run(const std::string& file, SMSP::Weight_type w, Solver solver = Solver())
{
  Mesh m;
  SMSP::Validation_report v = SMSP::IO::read_triangle_mesh(file, m);
  SMSP_CHECK(v.is_valid(), file << ": " << v.message);
  auto spm = m.add_property_map<Mesh::Vertex_index, Point_3>("v:smsp_sphere").first;
  const SMSP::Parameterization_result r = SMSP::parameterize(m, spm, SMSP::weight_type(w, SMSP::nonlinear_solver(solver)));
  std::cout << file << " " << SMSP::weight_type_name(w) << (r.solver.levels.empty() ? "" : " multilevel") << ": "
            << r.solver.sweeps << " sweeps, "
              << r.solver.newton_iterations << " Newton, residual " << r.solver.residual << ", "
              << r.timings.solve << " s, " << r.certificate.verdict() << std::endl;
  // Never a success without the certificate, and the certificate is reproducible from the map.
  SMSP_CHECK(!r.is_valid() || (r.certificate.is_bijective && r.solver.residual <= 1e-10),
             file << ": success only when certified");
  SMSP_CHECK(r.certificate.is_bijective == SMSP::certify_spherical_embedding(m, spm).is_bijective,
             file << ": certificate reproducible");
  return r;
}

typedef SMSP::internal::Collapse_hierarchy Hierarchy;

// A ring up to rotation: rotated to start at its smallest neighbour.
static std::vector<std::pair<Hierarchy::Index, double> > canonical(const Hierarchy::Ring& ring)
{
  std::vector<std::pair<Hierarchy::Index, double> > r;
  for(const auto& e : ring) r.emplace_back(e.vertex, e.weight);
  std::rotate(r.begin(), std::min_element(r.begin(), r.end()), r.end());
  return r;
}

// Simplification reaches the tetrahedron through sphere triangulations (F = 2V - 4 on every
// level, every face counted once), and undoing every collapse gives back the input rings.
static void test_hierarchy(const std::string& file)
{
  Mesh m;
  SMSP::IO::read_triangle_mesh(file, m);
  auto wm = m.add_property_map<Mesh::Edge_index, double>("e:w").first;
  SMSP::compute_edge_weights(m, m.points(), wm, SMSP::Weight_type::INVERSE_LENGTH);
  const std::vector<Hierarchy::Ring> input = SMSP::internal::counterclockwise_rings(m, get(CGAL::vertex_index, m), wm);
  Hierarchy h(input);
  SMSP_CHECK(h.simplify(), file << ": simplified");
  SMSP_CHECK(h.number_of_vertices() == 4, file << ": down to the tetrahedron, not " << h.number_of_vertices());
  std::vector<Hierarchy::Index> vertices, index;
  for(std::size_t k = h.number_of_rounds(); k-- > 0;)
  {
    const auto records = h.round_records(k);
    SMSP_CHECK(records.second > records.first, "round " << k << " collapses something");
    for(std::size_t rec = records.second; rec-- > records.first;) h.undo(rec);
    const SMSP::internal::Spherical_system s = h.system(vertices, index);
    SMSP_CHECK(s.faces.size() == 2 * s.n - 4, "level of " << s.n << " vertices has " << s.faces.size() << " faces");
  }
  bool same = h.number_of_vertices() == input.size();
  for(Hierarchy::Index v = 0; same && v < input.size(); ++v)
    same = canonical(h.ring(v)) == canonical(input[v]);
  SMSP_CHECK(same, file << ": undoing every collapse restores the rings and weights");
  std::cout << file << ": " << h.number_of_rounds() << " rounds down to the tetrahedron, restored" << std::endl;
}

// The input positions, centred and projected on the unit sphere.
static SMSP::internal::Positions projected_positions(const Mesh& m)
{
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for(auto v : vertices(m))
    centroid += Eigen::Vector3d(m.point(v).x(), m.point(v).y(), m.point(v).z()) / double(num_vertices(m));
  SMSP::internal::Positions x;
  for(auto v : vertices(m))
    x.push_back((Eigen::Vector3d(m.point(v).x(), m.point(v).y(), m.point(v).z()) - centroid).normalized());
  return x;
}

// The Newton step of the whole system lowers every equation to first order, also the three
// the gauge leaves out: the merit (sum of squared residuals) falls with slope -2 merit.
// Checked by central differences at a configuration far from a solution.
static void test_whole_system_step(const std::string& file)
{
  Mesh m;
  SMSP_CHECK(SMSP::IO::read_triangle_mesh(file, m).is_valid(), file << ": read");
  auto wm = m.add_property_map<Mesh::Edge_index, double>("e:w", 1.).first;
  const SMSP::internal::Spherical_system s = SMSP::internal::make_spherical_system(m, get(CGAL::vertex_index, m), wm);
  const SMSP::internal::Positions x = projected_positions(m);
  SMSP::internal::Tangent_newton<SMSP::Multilevel_solver<>::Linear_solver> newton{
    SMSP::Multilevel_solver<>::Linear_solver()};
  const double merit = SMSP::internal::residual_norms(s, x).second;
  for(bool whole : {false, true})
  {
    SMSP::internal::Positions d, plus(x), minus(x);
    SMSP_CHECK(newton.direction(s, x, whole, d), file << ": Newton direction solved");
    const double h = 1e-6;
    for(std::size_t i = 0; i < s.n && d.size() == s.n; ++i)
    {
      plus[i] = (x[i] + h * d[i]).normalized();
      minus[i] = (x[i] - h * d[i]).normalized();
    }
    const double slope = (SMSP::internal::residual_norms(s, plus).second - SMSP::internal::residual_norms(s, minus).second) / (2 * h);
    std::cout << file << (whole ? " whole-system" : " pinned") << " step: merit " << merit << ", slope " << slope
              << " (-2 merit = " << -2 * merit << ")" << std::endl;
    if(whole) SMSP_CHECK(std::abs(slope + 2 * merit) <= 1e-4 * merit, file << ": whole-system step, slope -2 merit");
  }
}

// Mobius steps: the boost part of a step is taken as the exact conformal map, which keeps the
// faces of a certified embedding positive where the linearized boost folds the sphere; and
// the Mobius path has the merit slope of the plain Newton step (the rotation it drops does
// not change the merit).
static void test_mobius_step(const std::string& file)
{
  typedef SMSP::internal::Tangent_newton<SMSP::Multilevel_solver<>::Linear_solver> Newton;
  Mesh m;
  SMSP_CHECK(SMSP::IO::read_triangle_mesh(file, m).is_valid(), file << ": read");
  auto wm = m.add_property_map<Mesh::Edge_index, double>("e:w", 1.).first;
  const SMSP::internal::Spherical_system s = SMSP::internal::make_spherical_system(m, get(CGAL::vertex_index, m), wm);
  SMSP::internal::Positions x;
  SMSP::Multilevel_solver<> solver;
  const SMSP::Solver_report report = SMSP::internal::Solver_access::solve_rings(solver, SMSP::internal::counterclockwise_rings(m, get(CGAL::vertex_index, m), wm), x);
  SMSP_CHECK(report.status == SMSP::OK && SMSP::internal::non_positive_faces(s, x) == 0, file << ": solved, untangled");
  // Length 2: the linearized boost folds the cap c . x > 1/2; a stronger exact boost can turn
  // over dragknob's largest faces too. The boost is toward vertex 0, so that the test does not
  // depend on the rotation of the solution (toward (1, 2, 3) in one solver version, the exact
  // boost turned 1 face of dragknob over).
  const Eigen::Vector3d c = 2 * x[0];
  const SMSP::internal::Positions none(s.n, Eigen::Vector3d::Zero());
  SMSP::internal::Positions exact(s.n), linear(s.n);
  Newton::boost_trial(x, c, none, 1., exact);
  for(std::size_t i = 0; i < s.n; ++i) linear[i] = (x[i] + c - c.dot(x[i]) * x[i]).normalized();
  const std::size_t exact_bad = SMSP::internal::non_positive_faces(s, exact);
  const std::size_t linear_bad = SMSP::internal::non_positive_faces(s, linear);
  std::cout << file << ": boost of length 2, exact: " << exact_bad << " non-positive faces, linearized: " << linear_bad
            << std::endl;
  SMSP_CHECK(exact_bad == 0 && linear_bad > 0, file << ": the exact boost keeps the faces positive, the linearized one not");

  x = projected_positions(m);  // far from a solution
  Newton newton{SMSP::Multilevel_solver<>::Linear_solver()};
  SMSP::internal::Positions d, rest, plus(s.n), minus(s.n);
  SMSP_CHECK(newton.direction(s, x, false, d), file << ": Newton direction solved");
  const Eigen::Vector3d boost = Newton::split_boost(x, d, rest);
  const double h = 1e-6;
  auto merit = [&](const SMSP::internal::Positions& y) { return SMSP::internal::residual_norms(s, y).second; };
  Newton::boost_trial(x, h * boost, rest, h, plus);
  Newton::boost_trial(x, -h * boost, rest, -h, minus);
  const double mobius_slope = (merit(plus) - merit(minus)) / (2 * h);
  for(std::size_t i = 0; i < s.n; ++i)
  {
    plus[i] = (x[i] + h * d[i]).normalized();
    minus[i] = (x[i] - h * d[i]).normalized();
  }
  const double plain_slope = (merit(plus) - merit(minus)) / (2 * h);
  std::cout << file << ": boost " << boost.norm() << ", merit slope along the Mobius step " << mobius_slope
            << ", along the plain step " << plain_slope << std::endl;
  SMSP_CHECK(std::abs(mobius_slope - plain_slope) <= 1e-4 * std::abs(plain_slope), file << ": same slope");
}

// The boost of a Mobius step against an independent form of the same conformal map, evaluated
// in long double on the direction of the point: the stereographic projection from -u
// (u = c / |c|), scaled by exp(-|c|), projected back; and its differential on the rest of the
// step against central differences of that map (for boosts of at most 5: longer ones expand
// the sphere near -u by more than exp(5)). Points near both poles, boosts from 1e-6 to 40.
static void test_boost_closed_form()
{
  typedef SMSP::internal::Tangent_newton<SMSP::Multilevel_solver<>::Linear_solver> Newton;
  typedef Eigen::Matrix<long double, 3, 1> Long;
  auto boosted = [](const Long& y, const Eigen::Vector3d& c) {
    const Long u = c.cast<long double>().normalized();
    const Long p = std::exp(-(long double)c.norm()) * (y - y.dot(u) * u) / (1 + y.dot(u));
    return Long((2 * p + (1 - p.squaredNorm()) * u) / (1 + p.squaredNorm()));
  };
  auto trial = [](const Eigen::Vector3d& y, const Eigen::Vector3d& c, const Eigen::Vector3d& r, double t) {
    SMSP::internal::Positions out(1);
    Newton::boost_trial(SMSP::internal::Positions(1, y), c, SMSP::internal::Positions(1, r), t, out);
    return out[0];
  };
  std::mt19937 random(7);
  std::normal_distribution<double> normal;
  auto unit = [&] { return Eigen::Vector3d(normal(random), normal(random), normal(random)).normalized(); };
  const double lengths[8] = {1e-6, 1e-3, 0.1, 0.5, 1, 2, 5, 40};
  double point_error = 0, differential_error = 0;
  for(int k = 0; k < 2000; ++k)
  {
    const Eigen::Vector3d c = lengths[k % 8] * unit();
    Eigen::Vector3d y = unit();
    if(k % 5 == 1) y = (c.normalized() + 1e-3 * unit()).normalized();   // near u
    if(k % 5 == 2) y = (-c.normalized() + 1e-3 * unit()).normalized();  // near -u
    Eigen::Vector3d r = unit();
    r -= r.dot(y) * y;
    const Long yl = y.cast<long double>(), rl = r.cast<long double>();
    const Long moved = trial(y, c, r, 0.).cast<long double>();
    point_error = (std::max)(point_error, double((moved - boosted(yl.normalized(), c)).norm()));
    if(lengths[k % 8] > 5) continue;
    // d/dt of the trial at t = 0 is the rest carried along by the map.
    const double h = 1e-6;
    const Eigen::Vector3d carried = (trial(y, c, r, h) - trial(y, c, r, -h)) / (2 * h);
    const long double hl = 1e-8L;
    const Long expected = (boosted((yl + hl * rl).normalized(), c) - boosted((yl - hl * rl).normalized(), c)) / (2 * hl);
    differential_error = (std::max)(differential_error, double((carried.cast<long double>() - expected).norm()
                                                               / (std::max)(1.L, expected.norm())));
  }
  std::cout << "boost in closed form: largest difference " << point_error << " from the stereographic form, "
            << differential_error << " (relative) in the differential" << std::endl;
  SMSP_CHECK(point_error <= 1e-12, "the closed-form boost is the conformal map");
  SMSP_CHECK(differential_error <= 1e-6, "the rest of the step is carried by the differential of the boost");
}

// Refreezing: guarded steps with and without it, from a valid start far from a solution; every
// step taken lowers the merit and keeps every face positive, and with refreezing some steps are
// taken only after it.
static void test_refreezing(const std::string& file, SMSP::Weight_type w)
{
  typedef SMSP::internal::Tangent_newton<SMSP::Multilevel_solver<>::Linear_solver> Newton;
  Mesh m;
  SMSP_CHECK(SMSP::IO::read_triangle_mesh(file, m).is_valid(), file << ": read");
  auto wm = m.add_property_map<Mesh::Edge_index, double>("e:w").first;
  SMSP::compute_edge_weights(m, m.points(), wm, w);
  const SMSP::internal::Spherical_system s = SMSP::internal::make_spherical_system(m, get(CGAL::vertex_index, m), wm);
  const SMSP::internal::Positions start = projected_positions(m);
  SMSP_CHECK(SMSP::internal::non_positive_faces(s, start) == 0, file << ": the radial projection is valid");
  for(bool refreeze : {false, true})
  {
    Newton newton(SMSP::Multilevel_solver<>::Linear_solver(), true, refreeze);
    SMSP::internal::Positions x = start;
    double res = SMSP::internal::residual(s, x);
    std::size_t steps = 0;
    bool valid = true;
    for(; steps < 60 && res > 1e-10; ++steps)
    {
      const double before = SMSP::internal::residual_norms(s, x).second;
      if(newton.step(s, x, res, true, [] { return false; }) != Newton::STEP_TAKEN) break;
      valid = valid && SMSP::internal::residual_norms(s, x).second < before && SMSP::internal::non_positive_faces(s, x) == 0;
    }
    std::cout << file << " (" << SMSP::weight_type_name(w) << "), " << (refreeze ? "refreezing" : "no refreezing") << ": "
              << steps << " steps, " << newton.refrozen_steps() << " after refreezing, residual " << res << std::endl;
    SMSP_CHECK(valid, file << ": every step lowers the merit and keeps the faces positive");
    SMSP_CHECK(refreeze ? newton.refrozen_steps() > 0 : newton.refrozen_steps() == 0, file << ": steps after refreezing");
  }
}

// Triceratops with authalic weights (in "e:w") and the bundled state where the multilevel
// solver's guarded Newton steps stalled on it (as the positions of `start`).
// Maps m with Multilevel_solver on two threads and on one; returns the parallel result and sets
// `different` to the number of vertices whose two positions differ (0 when the map is the same to
// the bit), `rs` to the sequential result.
static SMSP::Parameterization_result parallel_and_sequential(Mesh& m, SMSP::Parameterization_result& rs,
                                                            std::size_t& different)
{
  auto parallel = m.add_property_map<Mesh::Vertex_index, Point_3>("v:parallel").first;
  auto sequential = m.add_property_map<Mesh::Vertex_index, Point_3>("v:sequential").first;
  const SMSP::Parameterization_result rp =
    SMSP::parameterize(m, parallel, SMSP::nonlinear_solver(SMSP::Multilevel_solver<CGAL::Default, CGAL::Parallel_tag>()));
  rs = SMSP::parameterize(m, sequential, SMSP::nonlinear_solver(SMSP::Multilevel_solver<CGAL::Default, CGAL::Sequential_tag>()));
  different = 0;
  for(auto v : vertices(m)) different += parallel[v] != sequential[v];
  return rp;
}

static void read_stalled_triceratops(Mesh& m, Mesh& start)
{
  SMSP_CHECK(SMSP::IO::read_triangle_mesh("data/triceratops.off", m).is_valid(), "triceratops: read");
  SMSP_CHECK(CGAL::IO::read_polygon_mesh("data/triceratops_authalic_stalled.off", start)
               && num_vertices(start) == num_vertices(m), "triceratops start: read");
  auto wm = m.add_property_map<Mesh::Edge_index, double>("e:w").first;
  SMSP::compute_edge_weights(m, m.points(), wm, SMSP::Weight_type::AUTHALIC);
}

// Relaxation from the state where the multilevel solver's guarded Newton steps stalled on
// triceratops with authalic weights (bundled): its sweeps tangle faces too small for the
// residual to fix their orientation. With Newton steps from such a tangled state, kept only
// when they end valid, the solve takes 880 sweeps; without them it took 197,880.
static void test_tangled_relaxation()
{
  Mesh m, start;
  read_stalled_triceratops(m, start);
  const auto wm = m.add_property_map<Mesh::Edge_index, double>("e:w").first;
  const SMSP::internal::Spherical_system s = SMSP::internal::make_spherical_system(m, get(CGAL::vertex_index, m), wm);
  SMSP::internal::Positions x;
  for(auto v : vertices(start))
    x.push_back(Eigen::Vector3d(start.point(v).x(), start.point(v).y(), start.point(v).z()));
  const double before = SMSP::internal::residual(s, x);
  SMSP::Relaxation_Newton_solver<> relaxation;
  const SMSP::Solver_report r = SMSP::internal::Solver_access::solve_system(relaxation, s, x);
  std::cout << "triceratops (authalic) from a stalled state, residual " << before << ": " << r.sweeps
            << " sweeps, " << r.newton_iterations << " Newton steps, residual " << r.residual << std::endl;
  SMSP_CHECK(r.status == SMSP::OK && SMSP::internal::non_positive_faces(s, x) == 0, "triceratops: converged, valid");
  SMSP_CHECK(r.sweeps < 10000, "triceratops: Newton from the tangled states");
}

// The diagnosis of a map that did not converge (triceratops' stalled state, authalic weights)
// agrees with the residual and the map, recomputed here vertex by vertex and edge by edge.
static void test_residual_diagnosis()
{
  Mesh m, start;
  read_stalled_triceratops(m, start);
  const auto wm = m.add_property_map<Mesh::Edge_index, double>("e:w").first;
  auto spm = m.add_property_map<Mesh::Vertex_index, Point_3>("v:smsp_sphere").first;
  for(auto v : vertices(m)) spm[v] = start.point(v);
  const SMSP::Residual_diagnosis d = SMSP::diagnose_residual(m, spm, wm);
  std::cout << "diagnosis of triceratops' stalled state: " << d.summary() << std::endl;

  const SMSP::internal::Spherical_system s = SMSP::internal::make_spherical_system(m, get(CGAL::vertex_index, m), wm);
  SMSP::internal::Positions x;
  for(auto v : vertices(start)) x.push_back(Eigen::Vector3d(start.point(v).x(), start.point(v).y(), start.point(v).z()));
  const double largest = SMSP::internal::residual(s, x);
  SMSP_CHECK(largest > 1e-6 && d.max_residual == largest, "diagnosis: the largest residual " << d.max_residual);
  SMSP_CHECK(SMSP::internal::vertex_residual_norms(s, x, d.worst_vertex).first == largest, "diagnosis: the worst vertex");
  std::size_t region = 0;
  double shortest = std::numeric_limits<double>::infinity(), region_shortest = shortest;
  CGAL::Bbox_3 box;
  for(auto v : vertices(m))
  {
    const bool in = SMSP::internal::vertex_residual_norms(s, x, v).first >= 0.1 * largest;
    region += in;
    if(in) box += m.point(v).bbox();
    for(auto h : halfedges_around_target(halfedge(v, m), m))
    {
      const double chord = (x[v] - x[source(h, m)]).norm();
      shortest = (std::min)(shortest, chord);
      if(in) region_shortest = (std::min)(region_shortest, chord);
    }
  }
  SMSP_CHECK(d.region_vertices == region && region >= 1 && region < num_vertices(m), "diagnosis: " << region << " vertices in the region");
  SMSP_CHECK(d.region_box == box && d.region_relative_size > 0 && d.region_relative_size <= 1, "diagnosis: the region's box");
  SMSP_CHECK(d.shortest_edge == shortest && d.region_shortest_edge == region_shortest && shortest <= region_shortest
               && shortest > 0, "diagnosis: shortest edges " << shortest << ", " << region_shortest);
}

// Block_LDLT solves symmetric indefinite systems laid out like the Newton systems (pairs of
// columns of one pattern, single columns between them) as a dense LU does, takes 2x2 pivots
// where a scalar LDLT meets a zero one, and reports a singular matrix.
// Two hierarchies at once (Multilevel_solver::second_growth()): a solve stops once it has done
// more work than the other converged with, so the result is that of one hierarchy alone,
// bitwise, whatever the timing.
static void test_hierarchy_race()
{
  SMSP::internal::Hierarchy_race race{SMSP::Solver_options()};
  race.add_work(0, 10);
  race.add_work(1, 5);
  SMSP_CHECK(!race.lost(0) && !race.lost(1), "race: no solve has converged, none has lost");
  race.converged(1);
  SMSP_CHECK(race.lost(0) && !race.lost(1), "race: solve 0 has done more work than solve 1 converged with");
  SMSP::internal::Hierarchy_race tie{SMSP::Solver_options()};
  tie.add_work(0, 5);
  tie.add_work(1, 5);
  tie.converged(0);
  SMSP_CHECK(!tie.lost(1), "race: the same work as the converged solve has not lost yet");
  tie.cancel();
  SMSP_CHECK(tie.lost(0) && tie.lost(1), "race: cancelled, both stop");

  Mesh m;
  SMSP_CHECK(SMSP::IO::read_triangle_mesh("data/spot.off", m).is_valid(), "spot: read");
  auto wm = m.add_property_map<Mesh::Edge_index, double>("e:w", 1.).first;
  const auto rings = SMSP::internal::counterclockwise_rings(m, get(CGAL::vertex_index, m), wm);
  auto solve = [&](double growth, double second_growth, SMSP::internal::Positions& x) {
    SMSP::Multilevel_solver<> solver;
    solver.growth() = growth;
    solver.second_growth() = second_growth;
    return SMSP::internal::Solver_access::solve_rings(solver, rings, x);
  };
  SMSP::internal::Positions x2, x3, raced, again;
  const SMSP::Solver_report r2 = solve(2, 0, x2), r3 = solve(3, 0, x3);
  SMSP_CHECK(r2.status == SMSP::OK && r3.status == SMSP::OK && x2 != x3, "spot: growth 2 and 3 alone converge, to different maps");
  const SMSP::Solver_report r = solve(2, 3, raced);
  SMSP_CHECK(r.status == SMSP::OK && (raced == x2 || raced == x3), "race: the map of one hierarchy alone");
  const SMSP::Solver_report& kept = raced == x2 ? r2 : r3;
  SMSP_CHECK(r.newton_iterations == kept.newton_iterations && r.levels.size() == kept.levels.size(),
             "race: the report of the hierarchy kept");
  solve(2, 3, again);
  SMSP_CHECK(again == raced, "race: the same map twice");
  std::cout << "race on spot: growth 2 " << r2.newton_iterations << " Newton steps, growth 3 " << r3.newton_iterations
            << ", kept growth " << (raced == x2 ? 2 : 3) << std::endl;
}

static void test_block_ldlt()
{
  typedef Eigen::SparseMatrix<double> Sparse;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1, 1);
  double worst = 0;
  for(int n : {1, 2, 3, 8, 41, 120})  // vertices of a random graph, the vertex k % 7 == 3 with one unknown
  {
    std::vector<int> first(n), size(n);
    int m = 0;
    for(int v = 0; v < n; ++v)
    {
      first[v] = m;
      size[v] = v % 7 == 3 ? 1 : 2;
      m += size[v];
    }
    std::vector<Eigen::Triplet<double> > entries;
    auto couple = [&](int u, int v, double scale) {
      for(int p = 0; p < size[u]; ++p)
        for(int q = 0; q < size[v]; ++q)
        {
          const double value = scale * uniform(random);
          entries.emplace_back(first[u] + p, first[v] + q, value);
          if(u != v) entries.emplace_back(first[v] + q, first[u] + p, value);
        }
    };
    for(int v = 0; v < n; ++v)
    {
      couple(v, v, 1);
      for(int e = 0; e < 3 && n > 1; ++e)
      {
        const int u = int(random() % n);
        if(u != v) couple(u, v, 0.5);
      }
    }
    Sparse A(m, m);
    A.setFromTriplets(entries.begin(), entries.end());
    const Sparse At = A.transpose();
    A = Sparse(A + At);  // symmetric, indefinite
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(m, -1, 2);
    SMSP::Block_LDLT ldlt;
    ldlt.analyzePattern(A);
    ldlt.factorize(A);
    SMSP_CHECK(ldlt.info() == Eigen::Success, "Block_LDLT: " << m << " unknowns factored");
    const Eigen::VectorXd x = ldlt.solve(b);
    const Eigen::VectorXd y = Eigen::MatrixXd(A).partialPivLu().solve(b);
    worst = (std::max)(worst, (x - y).norm() / y.norm());
    SMSP_CHECK((x - y).norm() <= 1e-9 * y.norm(), "Block_LDLT: " << m << " unknowns, relative difference to LU "
                                                                   << (x - y).norm() / y.norm());
    // Only the lower triangle stored, as CGAL::Eigen_sparse_matrix does for symmetric matrices.
    const Sparse lower = A.triangularView<Eigen::Lower>();
    SMSP::Block_LDLT from_lower;
    from_lower.analyzePattern(lower);
    from_lower.factorize(lower);
    SMSP_CHECK(from_lower.info() == Eigen::Success && (from_lower.solve(b) - y).norm() <= 1e-9 * y.norm(),
               "Block_LDLT: " << m << " unknowns, lower triangle only");
#ifdef CGAL_METIS_ENABLED
    // METIS's nested dissection in place of AMD, also on graphs of one to three vertices.
    SMSP::Block_LDLT nested;
    nested.nested_dissection_blocks() = 0;
    nested.analyzePattern(A);
    nested.factorize(A);
    SMSP_CHECK(nested.nested_dissection() && nested.info() == Eigen::Success
               && (nested.solve(b) - y).norm() <= 1e-9 * y.norm(),
               "Block_LDLT: " << m << " unknowns, nested dissection");
#endif
    SMSP_CHECK(!ldlt.nested_dissection(), "Block_LDLT: " << m << " unknowns, ordered by AMD");
    // Refactoring other values of the same pattern.
    Sparse B = A;
    B.coeffs() *= 2;
    ldlt.factorize(B);
    SMSP_CHECK(ldlt.info() == Eigen::Success && (ldlt.solve(b) - 0.5 * y).norm() <= 1e-9 * y.norm(),
               "Block_LDLT: " << m << " unknowns, refactored");
  }
  std::cout << "Block_LDLT: largest relative difference to dense LU " << worst << std::endl;

  // A grid of 120 x 120 vertices, 2 unknowns each, minus the Laplacian shifted to be
  // indefinite: large enough to be factored in tasks on several threads; the solution
  // is SimplicialLDLT's.
  {
    const int side = 120, n = side * side;
    std::vector<Eigen::Triplet<double> > entries;
    for(int v = 0; v < n; ++v)
      for(int p = 0; p < 2; ++p)
      {
        entries.emplace_back(2 * v + p, 2 * v + p, 4.2 - 0.9 * p + 0.01 * (v % 13));
        for(int u : {v + 1, v + side})
          if(u < n && (u != v + 1 || (v + 1) % side != 0))
            for(int q = 0; q < 2; ++q)
            {
              const double value = p == q ? -1. : 0.1 * (p - q);
              entries.emplace_back(2 * v + p, 2 * u + q, value);
              entries.emplace_back(2 * u + q, 2 * v + p, value);
            }
      }
    Sparse A(2 * n, 2 * n);
    A.setFromTriplets(entries.begin(), entries.end());
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(2 * n, -1, 2);
    SMSP::Block_LDLT ldlt;
    ldlt.nested_dissection_blocks() = n + 1;  // AMD here, nested dissection below
    ldlt.analyzePattern(A);
    ldlt.factorize(A);
    Eigen::SimplicialLDLT<Sparse> scalar(A);
    const Eigen::VectorXd y = scalar.solve(b);
    const double difference = ldlt.info() == Eigen::Success ? (ldlt.solve(b) - y).norm() / y.norm() : 1.;
    std::cout << "Block_LDLT: grid of " << n << " vertices, " << ldlt.number_of_tasks()
              << " tasks for the threads, relative difference to SimplicialLDLT " << difference << std::endl;
    SMSP_CHECK(scalar.info() == Eigen::Success && difference <= 1e-9, "Block_LDLT: grid, relative difference " << difference);
    SMSP_CHECK(ldlt.number_of_tasks() > 1, "Block_LDLT: the grid is cut into tasks for the threads");
    // The supernodes and the order of the sums do not depend on the threads: the same bits on
    // 1, 2 or 5 threads, and with the Sequential_tag.
    Eigen::VectorXd on_one_thread;
    for(int threads : {1, 2, 5})
    {
      SMSP::Thread_limit limit(threads);
      ldlt.factorize(A);
      const Eigen::VectorXd solution = ldlt.solve(b);
      if(threads == 1) on_one_thread = solution;
      SMSP_CHECK(ldlt.info() == Eigen::Success && solution == on_one_thread,
                 "Block_LDLT: grid, the same solution on " << threads << " threads as on one");
    }
    SMSP::Block_LDLT one_thread{CGAL::Sequential_tag()};
    one_thread.nested_dissection_blocks() = n + 1;
    one_thread.analyzePattern(A);
    one_thread.factorize(A);
    SMSP_CHECK(one_thread.number_of_tasks() == 0 && one_thread.info() == Eigen::Success
               && one_thread.solve(b) == on_one_thread, "Block_LDLT: grid, the same solution with the Sequential_tag");
#ifdef CGAL_METIS_ENABLED
    SMSP::Block_LDLT nested;
    nested.nested_dissection_blocks() = n;
    nested.analyzePattern(A);
    nested.factorize(A);
    const double nested_difference = nested.info() == Eigen::Success ? (nested.solve(b) - y).norm() / y.norm() : 1.;
    std::cout << "Block_LDLT: grid ordered by nested dissection, " << nested.number_of_tasks()
              << " tasks for the threads, relative difference to SimplicialLDLT " << nested_difference
              << std::endl;
    SMSP_CHECK(nested.nested_dissection() && nested_difference <= 1e-9,
               "Block_LDLT: grid, nested dissection, relative difference " << nested_difference);
#else
    std::cout << "Block_LDLT: compiled without METIS, nested dissection not tested" << std::endl;
#endif
  }

  // [[0 1] [1 0]]: the 2x2 pivot, where a scalar LDLT divides by 0.
  Sparse swap(2, 2);
  swap.insert(0, 1) = 1;
  swap.insert(1, 0) = 1;
  SMSP::Block_LDLT ldlt;
  ldlt.analyzePattern(swap);
  ldlt.factorize(swap);
  const Eigen::VectorXd x = ldlt.info() == Eigen::Success ? ldlt.solve(Eigen::Vector2d(3, 5)) : Eigen::VectorXd();
  SMSP_CHECK(x.size() == 2 && x[0] == 5 && x[1] == 3, "Block_LDLT: a zero diagonal with a 2x2 pivot");
  Eigen::SimplicialLDLT<Sparse> scalar(swap);
  SMSP_CHECK(scalar.info() != Eigen::Success, "Block_LDLT: SimplicialLDLT fails on it");

  // A singular matrix: two equal rows.
  Sparse singular(4, 4);
  for(int i = 0; i < 4; ++i)
    for(int j = 0; j < 4; ++j)
      if(i / 2 == j / 2 || (i >= 2 && j >= 2)) singular.insert(i, j) = (i >= 2 && j >= 2) ? 1. : (i == j ? 2. : 0.);
  ldlt.analyzePattern(singular);
  ldlt.factorize(singular);
  SMSP_CHECK(ldlt.info() == Eigen::NumericalIssue, "Block_LDLT: a singular matrix is reported");
}

// Eigen_pattern_reusing_solver_traits: it analyzes only when the pattern changes, copies share
// its analysis, and it gives the solutions of CGAL::Eigen_solver_traits.
static void test_pattern_reuse()
{
  typedef SMSP::Eigen_pattern_reusing_solver_traits<> Traits;
  typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Traits::Matrix::EigenType> > Plain;
  // A cycle of n vertices with a chord 0 - n/2: a Laplacian plus a diagonal `shift`; with
  // `chord` false the pattern differs.
  auto matrix = [](int n, double shift, bool chord) {
    Traits::Matrix A(n);
    for(int i = 0; i < n; ++i)
    {
      const int j = (i + 1) % n;
      A.add_coef(i, i, 2 + shift + 0.1 * i);
      A.add_coef(i, j, -1);
      A.add_coef(j, i, -1);
    }
    if(chord)
    {
      A.add_coef(0, n / 2, -0.5);
      A.add_coef(n / 2, 0, -0.5);
      A.add_coef(0, 0, 0.5);
      A.add_coef(n / 2, n / 2, 0.5);
    }
    return A;
  };
  const int n = 40;
  Traits::Vector B(n);
  for(int i = 0; i < n; ++i) B[i] = std::sin(double(i));
  Traits traits;
  Traits copy = traits;
  auto agrees = [&](Traits& t, const Traits::Matrix& A) {
    Plain plain;
    Traits::Vector X(n), Y(n);
    double d1 = 0, d2 = 0;
    if(!t.factor(A, d1) || !t.linear_solver(B, X) || !plain.factor(A, d2) || !plain.linear_solver(B, Y)) return false;
    return d1 == 1 && (X.eigen_object() - Y.eigen_object()).norm() <= 1e-12 * Y.eigen_object().norm();
  };
  SMSP_CHECK(agrees(traits, matrix(n, 0.5, true)) && agrees(traits, matrix(n, 3., true)) && agrees(copy, matrix(n, 1., true)),
             "pattern reuse: same solutions as Eigen_solver_traits");
  SMSP_CHECK(traits.number_of_analyses() == 1 && traits.number_of_factorizations() == 3,
             "pattern reuse: 3 factorizations of one pattern, by the traits and a copy, analyze it once: "
               << traits.number_of_analyses() << " analyses");
  SMSP_CHECK(agrees(traits, matrix(n, 0.5, false)) && traits.number_of_analyses() == 2,
             "pattern reuse: another pattern is analyzed");
  SMSP_CHECK(agrees(traits, matrix(n, 0.5, true)) && traits.number_of_analyses() == 3,
             "pattern reuse: the first pattern again is analyzed again");

  // In the multilevel solve, consecutive Newton matrices often share a pattern (the gauge
  // vertex b and the frozen vertices change it).
  SMSP::Multilevel_solver<>::Linear_solver newton;
  const SMSP::Parameterization_result r =
    run("data/spot.off", SMSP::Weight_type::TUTTE, SMSP::Multilevel_solver<>(SMSP::Solver_options(), newton));
  std::cout << "pattern reuse on spot: " << newton.number_of_analyses() << " analyses, "
            << newton.number_of_factorizations() << " factorizations" << std::endl;
  SMSP_CHECK(r.is_valid() && newton.number_of_analyses() < newton.number_of_factorizations(),
             "pattern reuse on spot: " << newton.number_of_analyses() << " analyses, "
                                       << newton.number_of_factorizations() << " factorizations, "
                                       << r.solver.levels.size() << " levels");
}

int main()
{
  test_block_ldlt();
  test_pattern_reuse();

  test_boost_closed_form();
  test_mobius_step("data/dragknob.off");
  test_mobius_step("data/spot.off");
  for(SMSP::Weight_type w : {SMSP::Weight_type::TUTTE, SMSP::Weight_type::INVERSE_LENGTH})
    test_refreezing("data/dragknob.off", w);

  test_whole_system_step("data/dragknob.off");
  test_whole_system_step("data/spot.off");

  test_tangled_relaxation();
  test_residual_diagnosis();
  test_hierarchy_race();

  test_hierarchy("data/dragknob.off");
  test_hierarchy("data/spot.off");

  for(const char* name : {"dragknob", "spot", "triceratops", "fandisk"})
    for(SMSP::Weight_type w : required)
    {
      const SMSP::Parameterization_result r = run(std::string("data/") + name + ".off", w);
      SMSP_CHECK(r.is_valid(), name << " " << SMSP::weight_type_name(w) << ": " << r.message);
      SMSP_CHECK(r.solver.min_alpha > 0, name << ": all alpha_i > 0");
    }

  // Polyhedron_3 works through the same BGL interface.
  {
    Mesh sm;
    SMSP::IO::read_triangle_mesh("data/dragknob.off", sm);
    typedef CGAL::Polyhedron_3<K> Polyhedron;
    Polyhedron poly;
    CGAL::copy_face_graph(sm, poly);
    std::map<Polyhedron::Vertex_handle, Point_3> sphere;
    auto spm = boost::make_assoc_property_map(sphere);
    const SMSP::Parameterization_result r = SMSP::parameterize(poly, spm);
    SMSP_CHECK(r.is_valid(), "Polyhedron_3: " << r.message);
  }

  // Inward-oriented faces (all reversed) are valid input: the embedding follows the faces.
  {
    Mesh m;
    SMSP::IO::read_triangle_mesh("data/spot.off", m);
    CGAL::Polygon_mesh_processing::reverse_face_orientations(m);
    SMSP_CHECK(!CGAL::Polygon_mesh_processing::is_outward_oriented(m), "reversed spot points inward");
    auto spm = m.add_property_map<Mesh::Vertex_index, Point_3>("v:smsp_sphere").first;
    const SMSP::Parameterization_result r = SMSP::parameterize(m, spm);
    SMSP_CHECK(r.is_valid(), "inward spot: " << r.message);
  }

  // The callback stops either solver, and the result says so; the map holds unit vectors.
  auto cancel = [](auto solver, const char* name) {
    Mesh m;
    SMSP::IO::read_triangle_mesh("data/fandisk.off", m);
    auto spm = m.add_property_map<Mesh::Vertex_index, Point_3>("v:smsp_sphere").first;
    std::size_t calls = 0;
    SMSP::Progress_callback stop = [&calls](const SMSP::Solver_progress&) { ++calls; return false; };
    solver.options().progress_interval = 0;
    const SMSP::Parameterization_result r =
      SMSP::parameterize(m, spm, SMSP::nonlinear_solver(solver, SMSP::progress_callback(stop)));
    SMSP_CHECK(r.status == SMSP::ERROR_NOT_CONVERGED && r.solver.cancelled && calls == 1,
               name << " cancelled by the callback: " << r.message);
    bool unit = true;
    for(auto v : vertices(m))
      unit = unit && std::abs(CGAL::to_double(get(spm, v).x() * get(spm, v).x() + get(spm, v).y() * get(spm, v).y()
                                              + get(spm, v).z() * get(spm, v).z()) - 1) < 1e-12;
    SMSP_CHECK(unit, name << ": the last iterate is a unit vector per vertex");
  };
  cancel(SMSP::Relaxation_Newton_solver<>(), "Relaxation_Newton_solver");
  cancel(SMSP::Multilevel_solver<>(), "Multilevel_solver");

  // The multilevel solver: coarse to fine from the tetrahedron, certified.
  for(SMSP::Weight_type w : required)
  {
    const SMSP::Parameterization_result r = run("data/spot.off", w, SMSP::Multilevel_solver<>());
    SMSP_CHECK(r.is_valid(), "multilevel spot " << SMSP::weight_type_name(w) << ": " << r.message);
    SMSP_CHECK(r.solver.levels.size() >= 5 && r.solver.levels.front().vertices == 4
                 && r.solver.levels.back().vertices == 2930,
               "multilevel spot: levels from the tetrahedron to the mesh");
    // The input level is reported solved, whichever steps (guarded or not) finished it.
    SMSP_CHECK(r.solver.levels.back().residual <= 1e-10,
               "multilevel spot " << SMSP::weight_type_name(w) << ": input level residual "
                                  << r.solver.levels.back().residual);
  }

  // Laplacian inverse iterations before Newton: used, counted per level, and still certified.
  {
    SMSP::Multilevel_solver<> solver;
    solver.inverse_iterations() = 50;
    const SMSP::Parameterization_result r = run("data/spot.off", SMSP::Weight_type::TUTTE, solver);
    std::size_t per_level = 0;
    for(const SMSP::Level_report& l : r.solver.levels) per_level += l.inverse_iterations;
    SMSP_CHECK(r.is_valid(), "multilevel spot with inverse iterations: " << r.message);
    SMSP_CHECK(r.solver.inverse_iterations > 0 && per_level == r.solver.inverse_iterations,
               "inverse iterations reported: " << r.solver.inverse_iterations << " total, " << per_level
                                               << " over the levels");
  }

  // The concurrency tag: on one thread the map is the same to the bit; the profile of the
  // levels adds up to the report's totals.
  {
    Mesh m;
    SMSP::IO::read_triangle_mesh("data/spot.off", m);
    SMSP::Parameterization_result rs;
    std::size_t different = 0;
    const SMSP::Parameterization_result rp = parallel_and_sequential(m, rs, different);
    SMSP_CHECK(rp.is_valid() && rs.is_valid() && different == 0, "spot: the same certified map with Parallel_tag and Sequential_tag");
    std::size_t factorizations = 0, back_solves = 0, newton = 0, steps = 0;
    for(const SMSP::Level_report& l : rp.solver.levels)
    {
      factorizations += l.factorizations;
      back_solves += l.back_solves;
      newton += l.newton_iterations;
      steps += l.step_residuals.size();
    }
    SMSP_CHECK(factorizations == rp.solver.factorizations && back_solves == rp.solver.back_solves
                 && newton == rp.solver.newton_iterations && steps <= newton && factorizations >= newton
                 && back_solves >= newton && steps > 0,
               "spot profile: " << factorizations << " factorizations, " << back_solves << " back-solves, " << newton
                                << " Newton steps, " << steps << " step residuals");
    auto sequential = m.add_property_map<Mesh::Vertex_index, Point_3>("v:sequential").first;
    const SMSP::Parameterization_result rr =
      SMSP::parameterize(m, sequential, SMSP::nonlinear_solver(SMSP::Relaxation_Newton_solver<CGAL::Default, CGAL::Sequential_tag>()));
    SMSP_CHECK(rr.is_valid() && rr.solver.factorizations >= rr.solver.newton_iterations,
               "spot, Relaxation_Newton_solver on one thread: " << rr.message);
  }
  // The same with spot subdivided once (11,714 vertices): its input level has enough blocks for
  // Block_LDLT to factor on two threads once one of the racing hierarchies has returned.
  {
    Mesh m;
    SMSP::IO::read_triangle_mesh("data/spot.off", m);
    CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(1));
    SMSP::Parameterization_result rs;
    std::size_t different = 0;
    const SMSP::Parameterization_result rp = parallel_and_sequential(m, rs, different);
    SMSP_CHECK(num_vertices(m) >= 10000 && rp.is_valid() && rs.is_valid() && different == 0,
               "spot subdivided (" << num_vertices(m) << " vertices): the same certified map with Parallel_tag and Sequential_tag ("
                                   << different << " vertices differ)");
  }

  const std::string shared = shared_meshes();
  if(shared.empty())
    std::cout << "SKIPPED: ../shared/meshes not found; knight and hand not run" << std::endl;
  else
    for(const char* name : {"knight", "hand"})
      for(SMSP::Weight_type w : required)
      {
        run(shared + "/" + name + ".off", w);  // checks inside: a success must be certified
        // Fingers and legs: the multilevel path on protrusions must certify.
        const SMSP::Parameterization_result r = run(shared + "/" + name + ".off", w, SMSP::Multilevel_solver<>());
        SMSP_CHECK(r.is_valid(), "multilevel " << name << " " << SMSP::weight_type_name(w) << ": " << r.message);
        // Below the input mesh a level runs at most two relaxation fallbacks of 20,000 sweeps
        // (and a batch of 20) after 5 guarded sweeps each (hand with inverse-length weights took
        // 100,010 sweeps on its level of 43 vertices without the bound).
        std::size_t most = 0;
        for(std::size_t l = 0; l + 1 < r.solver.levels.size(); ++l) most = (std::max)(most, r.solver.levels[l].sweeps);
        SMSP_CHECK(most <= 2 * (5 + 20000 + 20), "multilevel " << name << ": " << most << " sweeps on a level");
      }
  return smsp_finish();
}
