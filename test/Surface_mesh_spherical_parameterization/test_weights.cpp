// Weights on a small mesh against values computed by hand, and the policy for non-positive ones.
#include "test_support.h"

#include <CGAL/surface_mesh_spherical_parameterization.h>

#include <cmath>

namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;

static bool near(double a, double b) { return std::abs(a - b) <= 1e-12 * (1 + std::abs(b)); }

int main()
{
  // The corner tetrahedron O=(0,0,0), A=(1,0,0), B=(0,1,0), C=(0,0,1), outward faces.
  Mesh m;
  const auto O = m.add_vertex(Point_3(0, 0, 0)), A = m.add_vertex(Point_3(1, 0, 0)),
             B = m.add_vertex(Point_3(0, 1, 0)), C = m.add_vertex(Point_3(0, 0, 1));
  m.add_face(O, B, A);
  m.add_face(O, A, C);
  m.add_face(O, C, B);
  m.add_face(A, B, C);
  SMSP_CHECK(SMSP::validate_triangle_mesh(m).is_valid(), "corner tetrahedron is valid");
  auto edge_of = [&](Mesh::Vertex_index u, Mesh::Vertex_index v) { return m.edge(m.halfedge(u, v)); };
  const auto OA = edge_of(O, A), AB = edge_of(A, B);
  auto wm = m.add_property_map<Mesh::Edge_index, double>("e:w", 0.).first;
  const double s3 = std::sqrt(3.);

  // Cotangent, by hand: OA is opposite 45 degrees at B and at C: (1 + 1)/2 = 1.
  // AB is opposite 90 degrees at O and 60 degrees at C: (0 + 1/sqrt 3)/2. Nothing is negative.
  SMSP::Weights_report r = SMSP::compute_edge_weights(m, m.points(), wm, SMSP::Weight_type::COTANGENT, 0.);
  SMSP_CHECK(near(wm[OA], 1.), "cotangent OA = " << wm[OA]);
  SMSP_CHECK(near(wm[AB], 0.5 / s3), "cotangent AB = " << wm[AB]);
  SMSP_CHECK(r.replaced == 0 && r.status == SMSP::OK, "no cotangent weight replaced");

  // Inverse length: |OA| = 1, |AB| = sqrt 2.
  SMSP::compute_edge_weights(m, m.points(), wm, SMSP::Weight_type::INVERSE_LENGTH);
  SMSP_CHECK(near(wm[OA], 1.) && near(wm[AB], 1. / std::sqrt(2.)), "inverse length " << wm[OA] << " " << wm[AB]);

  // Authalic: chi_OA uses the angles at A (45, 45): 2 / 1; chi_AO the angles at O (90, 90): 0;
  // symmetrized 1. AB: the angles at B are 45 and 60 degrees, so chi_AB = (1 + 1/sqrt 3) / 2
  // (|AB|^2 = 2), and chi_BA is the same by symmetry.
  SMSP::compute_edge_weights(m, m.points(), wm, SMSP::Weight_type::AUTHALIC);
  SMSP_CHECK(near(wm[OA], 1.), "authalic OA = " << wm[OA]);
  SMSP_CHECK(near(wm[AB], (1 + 1 / s3) / 2), "authalic AB = " << wm[AB]);

  SMSP::compute_edge_weights(m, m.points(), wm, SMSP::Weight_type::TUTTE);
  SMSP_CHECK(wm[OA] == 1. && wm[AB] == 1., "tutte");

  // An obtuse pair: the flat bipyramid over a long thin triangle gives a negative cotangent
  // weight, replaced by the floor (1e-2 times the mean positive weight).
  Mesh flat;
  const auto p = flat.add_vertex(Point_3(-1, 0, 0)), q = flat.add_vertex(Point_3(1, 0, 0)),
             t = flat.add_vertex(Point_3(0, 0.1, 0)), n = flat.add_vertex(Point_3(0, 0, 0.1)),
             s = flat.add_vertex(Point_3(0, 0, -0.1));
  flat.add_face(p, q, n);
  flat.add_face(q, t, n);
  flat.add_face(t, p, n);
  flat.add_face(q, p, s);
  flat.add_face(t, q, s);
  flat.add_face(p, t, s);
  auto fw = flat.add_property_map<Mesh::Edge_index, double>("e:w", 0.).first;
  SMSP::Weights_report raw = SMSP::compute_edge_weights(flat, flat.points(), fw, SMSP::Cotangent_weights(), -1e300);
  const double pq = fw[flat.edge(flat.halfedge(p, q))];
  SMSP_CHECK(pq < 0 && raw.replaced == 0, "edge pq has a negative cotangent weight " << pq);
  r = SMSP::compute_edge_weights(flat, flat.points(), fw, SMSP::Weight_type::COTANGENT);
  SMSP_CHECK(r.replaced >= 1 && r.floor > 0 && fw[flat.edge(flat.halfedge(p, q))] == r.floor,
             "negative weight replaced by the floor: " << r.replaced << " edges, floor " << r.floor);
  SMSP_CHECK(r.min_weight > 0, "all weights positive after the policy");

  // User weights must be finite and positive.
  fw[flat.edge(flat.halfedge(p, q))] = -1;
  SMSP_CHECK(SMSP::check_edge_weights(flat, fw).status == SMSP::ERROR_INVALID_WEIGHTS, "negative user weight");
  fw[flat.edge(flat.halfedge(p, q))] = std::numeric_limits<double>::quiet_NaN();
  SMSP_CHECK(SMSP::check_edge_weights(flat, fw).status == SMSP::ERROR_INVALID_WEIGHTS, "NaN user weight");
  auto spm = flat.add_property_map<Mesh::Vertex_index, Point_3>("v:s").first;
  SMSP_CHECK(SMSP::parameterize(flat, spm, SMSP::user_edge_weights(fw)).status == SMSP::ERROR_INVALID_WEIGHTS,
             "parameterize refuses invalid user weights");
  for(auto e : edges(flat)) fw[e] = 2.;
  const SMSP::Parameterization_result ok = SMSP::parameterize(flat, spm, SMSP::user_edge_weights(fw));
  SMSP_CHECK(ok.is_valid(), "user weights: " << ok.message);
  return smsp_finish();
}
