// The distortion optimizers: lower energy, certified maps, the start refused when it is not
// certified, the limits, invariance under scaling and mirroring, the icosphere, and a tube and
// a body with four limbs too long for the nullspace map.
#include "test_support.h"

#include <CGAL/Surface_mesh_spherical_parameterization/IO/read_triangle_mesh.h>
#include <CGAL/surface_mesh_spherical_parameterization.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/subdivision_method_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;
typedef Mesh::Vertex_index V;

// A closed tube of `around` vertices per ring and `rings` rings of radius 1, one edge length
// apart, capped by a vertex at each end: `rings` / `around` is its length in circumferences.
static Mesh capped_tube(int around, int rings)
{
  Mesh m;
  const double pi = 3.14159265358979323846, step = 2 * pi / around;
  std::vector<V> v;
  for(int r = 0; r < rings; ++r)
    for(int k = 0; k < around; ++k)
    {
      const double a = step * (k + 0.5 * (r % 2));
      v.push_back(m.add_vertex(Point_3(std::cos(a), std::sin(a), r * step)));
    }
  const V bottom = m.add_vertex(Point_3(0, 0, -step)), top = m.add_vertex(Point_3(0, 0, rings * step));
  auto at = [&](int r, int k) { return v[r * around + (k % around + around) % around]; };
  for(int r = 0; r + 1 < rings; ++r)
    for(int k = 0; k < around; ++k)
    {
      const int shift = r % 2;  // odd rings are turned by half a step
      m.add_face(at(r, k), at(r, k + 1), at(r + 1, k + shift));
      m.add_face(at(r, k + 1), at(r + 1, k + 1 + shift), at(r + 1, k + shift));
    }
  for(int k = 0; k < around; ++k)
  {
    m.add_face(bottom, at(0, k + 1), at(0, k));
    m.add_face(top, at(rings - 1, k), at(rings - 1, k + 1));
  }
  return m;
}

// A round body with four limbs: the icosahedron subdivided once, and at four of its vertices far
// apart, the star of the vertex replaced by a tube of `length` perimeters of its ring, one ring
// edge between rings, capped by the vertex itself.
static Mesh four_limbs(int length)
{
  Mesh body;
  CGAL::make_icosahedron(body, Point_3(0, 0, 0), 1.);
  CGAL::Subdivision_method_3::Loop_subdivision(body, CGAL::parameters::number_of_iterations(1));
  std::vector<V> tips(1, *vertices(body).begin());
  while(tips.size() < 4)  // farthest from those chosen
  {
    V best = tips[0];
    double best_distance = 0;
    for(V v : vertices(body))
    {
      double d = HUGE_VAL;
      for(V t : tips) d = (std::min)(d, CGAL::squared_distance(body.point(v), body.point(t)));
      if(d > best_distance) { best_distance = d; best = v; }
    }
    tips.push_back(best);
  }
  std::vector<Point_3> points(body.points().begin(), body.points().end());
  std::vector<std::array<std::size_t, 3>> faces;
  for(Mesh::Face_index f : body.faces())
  {
    std::array<std::size_t, 3> c;
    int k = 0;
    bool star = false;
    for(V v : vertices_around_face(halfedge(f, body), body))
    {
      c[k++] = v.idx();
      star = star || std::find(tips.begin(), tips.end(), v) != tips.end();
    }
    if(!star) faces.push_back(c);
  }
  for(V tip : tips)
  {
    std::vector<std::size_t> below;  // the ring, counterclockwise seen from outside
    for(V v : vertices_around_target(halfedge(tip, body), body)) below.push_back(v.idx());
    std::reverse(below.begin(), below.end());
    const std::size_t m = below.size();
    double edge = 0;
    for(std::size_t j = 0; j < m; ++j) edge += std::sqrt(CGAL::squared_distance(points[below[j]], points[below[(j + 1) % m]]));
    edge /= double(m);
    const K::Vector_3 n = (body.point(tip) - CGAL::ORIGIN) / std::sqrt(CGAL::squared_distance(body.point(tip), Point_3(CGAL::ORIGIN)));
    const std::vector<std::size_t> base = below;
    for(std::size_t r = 1; r <= m * std::size_t(length); ++r)
    {
      std::vector<std::size_t> ring(m);
      for(std::size_t j = 0; j < m; ++j)
      {
        ring[j] = points.size();
        points.push_back(points[base[j]] + double(r) * edge * n);
      }
      for(std::size_t j = 0; j < m; ++j)
      {
        faces.push_back({below[j], below[(j + 1) % m], ring[(j + 1) % m]});
        faces.push_back({below[j], ring[(j + 1) % m], ring[j]});
      }
      below = ring;
    }
    points[tip.idx()] = points[below[0]] + (points[below[m / 2]] - points[below[0]]) / 2 + edge * n;
    for(std::size_t j = 0; j < m; ++j) faces.push_back({tip.idx(), below[j], below[(j + 1) % m]});
  }
  Mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, m);
  return m;
}

static Mesh read(const char* file)
{
  Mesh m;
  SMSP::IO::read_triangle_mesh(file, m);
  return m;
}

// The nullspace map of `m` (Tutte weights, the default solver) in `spm`.
template <typename Map>
static bool nullspace_map(Mesh& m, Map spm)
{
  return SMSP::parameterize(m, spm).is_valid();
}

// The points of `map` in vertex order, to tell whether a map was left untouched.
template <typename Map>
static std::vector<Point_3> map_points(const Mesh& m, Map map)
{
  std::vector<Point_3> points;
  for(V v : vertices(m)) points.push_back(get(map, v));
  return points;
}

template <typename Optimizer>
static void check_lowers(const char* file, Optimizer optimizer, const char* name)
{
  Mesh m = read(file);
  auto spm = m.add_property_map<V, Point_3>("v:s").first;
  SMSP_CHECK(nullspace_map(m, spm), file << ": nullspace map");
  const SMSP::Optimization_report r = optimizer.optimize(m, get(CGAL::vertex_index, m), m.points(), spm);
  std::cout << file << " " << name << ": energy " << r.start_energy << " -> " << r.energy << ", ln-area mean "
            << r.start_distortion.log_area.mean << " -> " << r.distortion.log_area.mean << ", quasi-conformal mean "
            << r.start_distortion.quasi_conformal.mean << " -> " << r.distortion.quasi_conformal.mean << std::endl;
  SMSP_CHECK(r.is_valid() && r.energy <= r.start_energy, file << " " << name << ": energy lowered");
  SMSP_CHECK(SMSP::certify_spherical_embedding(m, spm).is_bijective, file << " " << name << ": certified");
  SMSP_CHECK(r.distortion.log_area.mean < r.start_distortion.log_area.mean,
             file << " " << name << ": less area distortion");
}

// The closed-form projected Hessian of both face energies against the eigendecomposition of
// the Hessian by central differences of the gradient, on random maps (thin and nearly conformal
// ones included).
static void check_projected_hessian()
{
  namespace I = SMSP::internal;
  std::mt19937 generator(7);
  std::normal_distribution<double> normal(0, 1);
  auto gradient = [](const auto& energy, const Eigen::Matrix2d& F) {
    const I::Energy_terms e = energy(F.squaredNorm(), F.determinant() * F.determinant());
    Eigen::Matrix2d cofactor;
    cofactor << F(1, 1), -F(1, 0), -F(0, 1), F(0, 0);
    const Eigen::Matrix2d g = 2 * e.ft * F + 2 * e.fd * F.determinant() * cofactor;
    return Eigen::Vector4d(g(0, 0), g(1, 0), g(0, 1), g(1, 1));
  };
  double worst = 0;
  for(int k = 0; k < 3000; ++k)
  {
    Eigen::Matrix2d F;
    F << normal(generator), normal(generator), normal(generator), normal(generator);
    if(k % 3 == 1) F.col(1) = Eigen::Vector2d(-F(1, 0), F(0, 0)) * (1 + 1e-6 * normal(generator));  // nearly conformal
    if(k % 3 == 2) F.col(1) = F.col(0) * normal(generator) + 1e-3 * Eigen::Vector2d(-F(1, 0), F(0, 0));  // thin
    if(F.determinant() < 0) F.col(0).swap(F.col(1));
    const auto check = [&](const auto& energy) {
      Eigen::Matrix4d H;
      for(int j = 0; j < 4; ++j)
      {
        const double h = 1e-5 * F.determinant() / F.norm();  // the scale of the smaller singular value
        Eigen::Matrix2d Fp = F, Fm = F;
        Fp(j % 2, j / 2) += h;
        Fm(j % 2, j / 2) -= h;
        H.col(j) = (gradient(energy, Fp) - gradient(energy, Fm)) / (2 * h);
      }
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(0.5 * (H + H.transpose()));
      const Eigen::Matrix4d expected =
        eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(0.).asDiagonal() * eigen.eigenvectors().transpose();
      const Eigen::Matrix4d got =
        I::projected_isotropic_hessian(F, energy(F.squaredNorm(), F.determinant() * F.determinant()));
      worst = (std::max)(worst, (got - expected).norm() / expected.norm());
    };
    check(I::Area_terms());
    check(I::Symmetric_dirichlet_terms());
  }
  std::cout << "projected Hessian: largest relative difference " << worst << std::endl;
  SMSP_CHECK(worst < 1e-6, "projected Hessian in closed form: relative difference " << worst);
}

// The conformal optimizer: an icosphere stays conformal, and so does its map to an ellipsoid
// (where the radial projection is not); spot as conformal as Choi, Lam and Lui's fast spherical
// conformal map (mean 1.13 by the same measure); a tube too long for a linear conformal map in
// double precision is built coarse to fine; the limits; bad limits refused, the map untouched.
static void check_conformal()
{
  const auto vim_of = [](const Mesh& m) { return get(CGAL::vertex_index, m); };
  for(double stretch : {1., 2.})
  {
    Mesh m;
    SMSP::make_icosphere(3, m);
    auto radial = m.add_property_map<V, Point_3>("v:radial").first;
    for(V v : vertices(m))
    {
      radial[v] = m.point(v);
      m.point(v) = Point_3(stretch * m.point(v).x(), m.point(v).y(), m.point(v).z());
    }
    const SMSP::Distortion_measures projected = SMSP::measure_distortion(m, radial);
    auto spm = m.add_property_map<V, Point_3>("v:s").first;
    const SMSP::Optimization_report r = SMSP::Conformal_optimizer<>().build(m, vim_of(m), m.points(), spm);
    const SMSP::Distortion_measures& d = r.distortion;
    std::cout << "icosphere stretched " << stretch << ": quasi-conformal mean " << d.quasi_conformal.mean << " max "
              << d.quasi_conformal.max << " (radial projection: " << projected.quasi_conformal.mean << ", "
              << projected.quasi_conformal.max << "), ln-area mean " << d.log_area.mean << std::endl;
    SMSP_CHECK(r.is_valid() && r.from_linear_conformal_map && SMSP::certify_spherical_embedding(m, spm).is_bijective,
               "icosphere stretched " << stretch << ": certified, " << SMSP::get_error_message(r.status));
    // The stretched faces' chord triangles on the sphere cannot all be similar to them: near 1.
    SMSP_CHECK(d.quasi_conformal.mean < (stretch == 1 ? 1.01 : 1.08) && d.quasi_conformal.max < 1.15,
               "icosphere stretched " << stretch << ": conformal");
    if(stretch == 1)
    {
      const SMSP::Optimization_report kept = SMSP::Conformal_optimizer<>().optimize(m, vim_of(m), m.points(), radial);
      SMSP_CHECK(kept.is_valid() && kept.distortion.quasi_conformal.max < 1.02 && kept.distortion.log_area.max < 1e-2,
                 "icosphere: its own map stays put, quasi-conformal max " << kept.distortion.quasi_conformal.max);
    }
    else
      SMSP_CHECK(projected.quasi_conformal.max > 1.5, "ellipsoid: the radial projection is not conformal");
  }

  Mesh m = read("data/spot.off");
  auto spm = m.add_property_map<V, Point_3>("v:s", Point_3(0, 0, 0)).first;
  const SMSP::Parameterization_result p = SMSP::parameterize(m, spm, SMSP::distortion_optimizer(SMSP::Conformal_optimizer<>()));
  const SMSP::Distortion_measures& d = p.optimization.distortion;
  std::cout << "spot, conformal: " << p.message << "; quasi-conformal mean " << d.quasi_conformal.mean << " max "
            << d.quasi_conformal.max << ", ln-area mean " << d.log_area.mean << std::endl;
  SMSP_CHECK(p.is_valid() && p.returned_map == SMSP::Returned_map::OPTIMIZER_BUILD && !p.solved
               && p.optimization.from_linear_conformal_map && SMSP::certify_spherical_embedding(m, spm).is_bijective,
             "spot, conformal: the optimizer's build, certified: " << p.message);
  SMSP_CHECK(d.quasi_conformal.mean <= 1.05 * 1.13, "spot, conformal: mean quasi-conformal ratio within 5 % of Choi's");

  // Bad limits are refused by every optimizer, the map untouched; no time: no build, the
  // start kept.
  const std::vector<Point_3> start = map_points(m, spm);
  for(int k = 0; k < 3; ++k)
  {
    SMSP::Optimizer_options bad;
    (k == 0 ? bad.growth : k == 1 ? bad.level_tolerance : bad.max_seconds) = k == 0 ? 0.5 : k == 1 ? std::nan("") : -1;
    const SMSP::Error_code status[3] = {
      SMSP::Conformal_optimizer<>(bad).build(m, vim_of(m), m.points(), spm).status,
      SMSP::Area_preserving_optimizer<>(bad).optimize(m, vim_of(m), m.points(), spm).status,
      SMSP::Isometric_optimizer<>(bad).build(m, vim_of(m), m.points(), spm).status};
    SMSP_CHECK(std::count(status, status + 3, SMSP::ERROR_INVALID_PARAMETER) == 3 && map_points(m, spm) == start,
               "bad limit " << k << " refused, the map untouched");
  }
  SMSP::Optimizer_options no_time;
  no_time.max_seconds = 0;
  const SMSP::Optimization_report stopped = SMSP::Conformal_optimizer<>(no_time).build(m, vim_of(m), m.points(), spm);
  const SMSP::Optimization_report kept = SMSP::Conformal_optimizer<>(no_time).optimize(m, vim_of(m), m.points(), spm);
  SMSP_CHECK(stopped.status == SMSP::ERROR_NOT_CONVERGED && kept.is_valid() && kept.cancelled && map_points(m, spm) == start,
             "conformal, no time: no build, the start kept");

  // The stereographic map of this tube would need areas of exp(-2 pi 10): built coarse to fine.
  Mesh tube = capped_tube(12, 120);
  auto tube_map = tube.add_property_map<V, Point_3>("v:s").first;
  const SMSP::Optimization_report t = SMSP::Conformal_optimizer<>().build(tube, vim_of(tube), tube.points(), tube_map);
  std::cout << "tube, conformal: " << SMSP::get_error_message(t.status) << ", from the linear conformal map "
            << t.from_linear_conformal_map << ", quasi-conformal mean " << t.distortion.quasi_conformal.mean
            << ", ln-area max " << t.distortion.log_area.max << std::endl;
  SMSP_CHECK(t.is_valid() && SMSP::certify_spherical_embedding(tube, tube_map).is_bijective, "tube, conformal: certified");
}

int main()
{
  check_projected_hessian();
  check_conformal();
  const char* meshes[] = {"data/dragknob.off", "data/spot.off"};
  for(const char* file : meshes)
  {
    check_lowers(file, SMSP::Area_preserving_optimizer<>(), "area");
    check_lowers(file, SMSP::Isometric_optimizer<>(), "isometric");
  }

  // The tetrahedron: a single level, optimized.
  {
    Mesh m;
    CGAL::make_tetrahedron(Point_3(0, 0, 0), Point_3(3, 0, 0), Point_3(0, 3, 0), Point_3(0.5, 0.5, 1), m);
    auto spm = m.add_property_map<V, Point_3>("v:s").first;
    SMSP_CHECK(nullspace_map(m, spm), "tetrahedron: nullspace map");
    const SMSP::Optimization_report r =
      SMSP::Area_preserving_optimizer<>().optimize(m, get(CGAL::vertex_index, m), m.points(), spm);
    SMSP_CHECK(r.is_valid() && r.energy <= r.start_energy && SMSP::certify_spherical_embedding(m, spm).is_bijective,
               "tetrahedron: lowered and certified, energy " << r.start_energy << " -> " << r.energy);
  }

  // An icosphere mapped to itself has no distortion; the optimizer keeps it so (up to a rotation).
  {
    Mesh m;
    CGAL::make_icosahedron(m, Point_3(0, 0, 0), 1.);
    CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(2));
    auto spm = m.add_property_map<V, Point_3>("v:s").first;
    for(V v : vertices(m))
    {
      const double l = std::sqrt(CGAL::squared_distance(m.point(v), Point_3(CGAL::ORIGIN)));
      m.point(v) = Point_3(m.point(v).x() / l, m.point(v).y() / l, m.point(v).z() / l);
      spm[v] = m.point(v);
    }
    const SMSP::Optimization_report r =
      SMSP::Area_preserving_optimizer<>().optimize(m, get(CGAL::vertex_index, m), m.points(), spm);
    SMSP_CHECK(r.is_valid() && r.distortion.log_area.max < 1e-2 && r.distortion.quasi_conformal.max < 1.02,
               "icosphere: ln-area max " << r.distortion.log_area.max << ", quasi-conformal max "
                                         << r.distortion.quasi_conformal.max);
  }

  // Scaled and mirrored copies of spot get the same distortion.
  {
    SMSP::Distortion_measures d[3];
    for(int k = 0; k < 3; ++k)
    {
      Mesh m = read("data/spot.off");
      for(V v : vertices(m))
      {
        const Point_3& p = m.point(v);
        m.point(v) = k == 1 ? Point_3(1000 * p.x(), 1000 * p.y(), 1000 * p.z()) : k == 2 ? Point_3(-p.x(), p.y(), p.z()) : p;
      }
      auto spm = m.add_property_map<V, Point_3>("v:s").first;
      const SMSP::Parameterization_result r =
        SMSP::parameterize(m, spm, SMSP::distortion_optimizer(SMSP::Area_preserving_optimizer<>()));
      SMSP_CHECK(r.is_valid() && r.optimization.is_valid(), "spot copy " << k << ": " << r.message);
      d[k] = r.optimization.distortion;
    }
    for(int k = 1; k < 3; ++k)
      SMSP_CHECK(std::abs(d[k].log_area.mean - d[0].log_area.mean) < 1e-6 * d[0].log_area.mean
                   && std::abs(d[k].quasi_conformal.mean - d[0].quasi_conformal.mean) < 1e-6 * d[0].quasi_conformal.mean,
                 (k == 1 ? "scaled" : "mirrored") << " spot: ln-area mean " << d[k].log_area.mean << " against "
                                                  << d[0].log_area.mean);
  }

  // A start that is not certified is refused, the map untouched; the time limit keeps the start.
  {
    Mesh m = read("data/spot.off");
    auto spm = m.add_property_map<V, Point_3>("v:s").first;
    for(V v : vertices(m)) spm[v] = m.point(v);  // the mesh itself: not a sphere map
    SMSP::Optimization_report r = SMSP::Area_preserving_optimizer<>().optimize(m, get(CGAL::vertex_index, m), m.points(), spm);
    SMSP_CHECK(r.status == SMSP::ERROR_NOT_BIJECTIVE && map_points(m, spm) == map_points(m, m.points()),
               "folded start refused, map untouched");

    SMSP_CHECK(nullspace_map(m, spm), "spot: nullspace map");
    const std::vector<Point_3> start = map_points(m, spm);
    SMSP::Optimizer_options limits;
    limits.max_seconds = 0;
    r = SMSP::Area_preserving_optimizer<>(limits).optimize(m, get(CGAL::vertex_index, m), m.points(), spm);
    SMSP_CHECK(r.is_valid() && r.cancelled && r.kept_start && map_points(m, spm) == start
                 && SMSP::certify_spherical_embedding(m, spm).is_bijective,
               "time limit: the certified start kept, " << SMSP::get_error_message(r.status));
    r = SMSP::Area_preserving_optimizer<>(limits).build(m, get(CGAL::vertex_index, m), m.points(), spm);
    SMSP_CHECK(r.status == SMSP::ERROR_NOT_CONVERGED && r.cancelled, "time limit: no build");
  }

  // A larger conformal weight keeps angles better and areas less well; a negative one is
  // refused, the map untouched.
  {
    Mesh m = read("data/spot.off");
    auto spm = m.add_property_map<V, Point_3>("v:s").first;
    SMSP_CHECK(nullspace_map(m, spm), "spot: nullspace map");
    const double weights[2] = {SMSP::Area_preserving_optimizer<>().conformal_weight(), 3.};
    SMSP::Distortion_measures d[2];
    for(int k = 0; k < 2; ++k)
    {
      auto y = m.add_property_map<V, Point_3>(k == 0 ? "v:default" : "v:conformal").first;
      for(V v : vertices(m)) y[v] = spm[v];
      SMSP::Area_preserving_optimizer<> area;
      area.conformal_weight() = weights[k];
      const SMSP::Optimization_report r = area.optimize(m, get(CGAL::vertex_index, m), m.points(), y);
      SMSP_CHECK(r.is_valid() && SMSP::certify_spherical_embedding(m, y).is_bijective,
                 "conformal weight " << weights[k] << ": " << SMSP::get_error_message(r.status));
      d[k] = r.distortion;
      std::cout << "spot, conformal weight " << weights[k] << ": ln-area mean " << d[k].log_area.mean
                << ", quasi-conformal mean " << d[k].quasi_conformal.mean << std::endl;
    }
    SMSP_CHECK(d[1].quasi_conformal.mean < d[0].quasi_conformal.mean && d[1].log_area.mean > d[0].log_area.mean,
               "conformal weight 3: angles kept better, areas less well");
    for(double weight : {-1., std::numeric_limits<double>::infinity()})
    {
      SMSP::Area_preserving_optimizer<> wrong;
      wrong.conformal_weight() = weight;
      const std::vector<Point_3> start = map_points(m, spm);
      const SMSP::Optimization_report r = wrong.optimize(m, get(CGAL::vertex_index, m), m.points(), spm);
      const SMSP::Optimization_report b = wrong.build(m, get(CGAL::vertex_index, m), m.points(), spm);
      SMSP_CHECK(r.status == SMSP::ERROR_INVALID_PARAMETER && b.status == SMSP::ERROR_INVALID_PARAMETER
                   && map_points(m, spm) == start,
                 "conformal weight " << weight << " refused, map untouched");
    }
    // In the pipeline: the solver's certified map, and the message says why it is not optimized.
    SMSP::Area_preserving_optimizer<> wrong;
    wrong.conformal_weight() = -1;
    const SMSP::Parameterization_result p = SMSP::parameterize(m, spm, SMSP::distortion_optimizer(wrong));
    SMSP_CHECK(p.is_valid() && p.optimization.status == SMSP::ERROR_INVALID_PARAMETER && p.solved
                 && p.returned_map == SMSP::Returned_map::NULLSPACE && p.message.find("; not optimized: ") != std::string::npos,
               "parameterize with a negative conformal weight: " << p.message);
  }

  // The pipeline with an optimizer: its build is the map, without a nullspace solve; a build
  // that fails falls back to the solve; the time limit bounds the whole run.
  {
    Mesh m = read("data/spot.off");
    auto spm = m.add_property_map<V, Point_3>("v:s", Point_3(0, 0, 0)).first;
    const SMSP::Parameterization_result built =
      SMSP::parameterize(m, spm, SMSP::distortion_optimizer(SMSP::Area_preserving_optimizer<>()));
    SMSP_CHECK(built.is_valid() && built.returned_map == SMSP::Returned_map::OPTIMIZER_BUILD && !built.solved
                 && built.timings.solve == 0 && SMSP::certify_spherical_embedding(m, spm).is_bijective,
               "spot: the optimizer's build, no solve: " << built.message);

    for(V v : vertices(m)) spm[v] = Point_3(0, 0, 0);
    const SMSP::Parameterization_result none = SMSP::parameterize(
      m, spm, SMSP::distortion_optimizer(SMSP::Area_preserving_optimizer<>(), CGAL::parameters::maximum_running_time(0.)));
    SMSP_CHECK(none.status == SMSP::ERROR_NOT_CONVERGED && none.returned_map == SMSP::Returned_map::NONE && !none.solved
                 && map_points(m, spm) == std::vector<Point_3>(num_vertices(m), Point_3(0, 0, 0)),
               "spot, no time: no map, the sphere map untouched: " << none.message);

    // The optimizer's own time limit stops its build at once: the nullspace map, certified.
    SMSP::Optimizer_options no_time;
    no_time.max_seconds = 0;
    const SMSP::Parameterization_result solved =
      SMSP::parameterize(m, spm, SMSP::distortion_optimizer(SMSP::Area_preserving_optimizer<>(no_time)));
    SMSP_CHECK(solved.is_valid() && solved.returned_map == SMSP::Returned_map::NULLSPACE && solved.solved
                 && solved.solver.residual <= 1e-10 && solved.message.find("build failed") != std::string::npos,
               "spot, the build stopped: the nullspace map: " << solved.message);
  }

  // On 1, 2 or 5 threads, the same map to the bit: spot's 5,856 faces are cut into chunks, and
  // the larger rounds of re-inserted vertices into batches, whatever the threads.
  {
    Mesh m = read("data/spot.off");
    auto reference = m.add_property_map<V, Point_3>("v:one").first;
    const SMSP::Optimization_report r1 = SMSP::Area_preserving_optimizer<CGAL::Default, CGAL::Sequential_tag>().build(
      m, get(CGAL::vertex_index, m), m.points(), reference);
    SMSP_CHECK(r1.is_valid(), "spot: the build on one thread: " << SMSP::get_error_message(r1.status));
    for(int threads : {1, 2, 5})
    {
      SMSP::Thread_limit limit(threads);
      SMSP_CHECK(SMSP::Thread_limit::available() == threads, "Thread_limit: " << threads << " threads available");
      auto spm = m.add_property_map<V, Point_3>("v:threads").first;
      const SMSP::Optimization_report r = SMSP::Area_preserving_optimizer<>().build(
        m, get(CGAL::vertex_index, m), m.points(), spm);
      std::size_t different = 0;
      for(V v : vertices(m)) different += spm[v] != reference[v];
      SMSP_CHECK(r.is_valid() && r.iterations == r1.iterations && r.level_iterations == r1.level_iterations && different == 0,
                 "spot: the same map on " << threads << " threads as on one (" << different << " vertices differ)");
      m.remove_property_map(spm);
    }
  }

  // A tube 10 circumferences long: its nullspace map would shrink the far end by about
  // exp(-2 pi 10), beyond double precision; the optimizer builds a certified map of it.
  {
    Mesh tube = capped_tube(12, 120);
    auto spm = tube.add_property_map<V, Point_3>("v:s").first;
    const SMSP::Parameterization_result r = SMSP::parameterize(
      tube, spm, SMSP::distortion_optimizer(SMSP::Area_preserving_optimizer<>(), CGAL::parameters::maximum_running_time(20.)));
    const SMSP::Distortion_measures& d = r.optimization.distortion;
    std::cout << "tube, " << num_vertices(tube) << " vertices: " << r.message << "; ln-area mean " << d.log_area.mean
              << " max " << d.log_area.max << std::endl;
    SMSP_CHECK(r.is_valid() && d.log_area.mean <= 0.25 && d.log_area.max <= 2.3, "tube: certified, low distortion");
  }
  // A body with four limbs, each 10 perimeters long.
  {
    Mesh body = four_limbs(10);
    SMSP_CHECK(SMSP::validate_triangle_mesh(body).is_valid(), "four limbs: a closed genus-0 mesh");
    auto spm = body.add_property_map<V, Point_3>("v:s").first;
    const SMSP::Parameterization_result r = SMSP::parameterize(
      body, spm, SMSP::distortion_optimizer(SMSP::Area_preserving_optimizer<>(), CGAL::parameters::maximum_running_time(20.)));
    const SMSP::Distortion_measures& d = r.optimization.distortion;
    std::cout << "four limbs, " << num_vertices(body) << " vertices: " << r.message << "; ln-area mean "
              << d.log_area.mean << " max " << d.log_area.max << std::endl;
    // Certified, and far below the nullspace map's energy; the bounds the tube meets are not met
    // here (see the manual, section Maps of Low Distortion).
    auto nullspace = body.add_property_map<V, Point_3>("v:nullspace").first;
    const SMSP::Parameterization_result solved = SMSP::parameterize(body, nullspace);
    SMSP_CHECK(solved.certificate.is_bijective, "four limbs: nullspace map: " << solved.message);
    SMSP::Optimizer_options measure_only;
    measure_only.max_iterations = 0;
    const double nullspace_energy = SMSP::Area_preserving_optimizer<>(measure_only)
                                      .optimize(body, get(CGAL::vertex_index, body), body.points(), nullspace).start_energy;
    SMSP_CHECK(r.is_valid() && r.optimization.energy < 1e-10 * nullspace_energy,
               "four limbs: certified, energy " << r.optimization.energy << " against the nullspace map's " << nullspace_energy);
  }
  return smsp_finish();
}
