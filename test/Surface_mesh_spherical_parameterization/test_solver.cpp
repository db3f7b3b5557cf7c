// The whole path on the bundled meshes: Tutte, inverse-length and authalic weights reach a
// residual <= 1e-10 and an embedding the exact certificate accepts. Also: Polyhedron_3,
// inward-oriented input, and (with ../shared) that no uncertified result is called a success.
#include "test_support.h"

#include <CGAL/surface_mesh_spherical_parameterization.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/boost/graph/copy_face_graph.h>

#include <map>

namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;

static const SMSP::Weight_type required[] = {SMSP::Weight_type::TUTTE, SMSP::Weight_type::INVERSE_LENGTH,
                                             SMSP::Weight_type::AUTHALIC};

static SMSP::Parameterization_result run(const std::string& file, SMSP::Weight_type w, bool print = true)
{
  Mesh m;
  SMSP::Validation_report v = SMSP::IO::read_triangle_mesh(file, m);
  SMSP_CHECK(v.is_valid(), file << ": " << v.message);
  auto spm = m.add_property_map<Mesh::Vertex_index, Point_3>("v:smsp_sphere").first;
  const SMSP::Parameterization_result r = SMSP::parameterize(m, spm, SMSP::weight_type(w));
  if(print)
    std::cout << file << " " << SMSP::weight_type_name(w) << ": " << r.solver.sweeps << " sweeps, "
              << r.solver.newton_iterations << " Newton, residual " << r.solver.residual << ", "
              << r.timings.solve << " s, " << r.certificate.verdict() << std::endl;
  // Never a success without the certificate, and the certificate is reproducible from the map.
  SMSP_CHECK(!r.is_valid() || (r.certificate.is_bijective && r.solver.residual <= 1e-10),
             file << ": success only when certified");
  SMSP_CHECK(r.certificate.is_bijective == SMSP::certify_spherical_embedding(m, spm).is_bijective,
             file << ": certificate reproducible");
  return r;
}

int main()
{
  // Under the sanitizers (about ten times slower) the two smallest meshes stand for the four.
  const bool sanitizer_run = std::getenv("SMSP_SANITIZER_RUN") != nullptr;
  if(sanitizer_run) std::cout << "SMSP_SANITIZER_RUN: dragknob and spot only, no shared meshes" << std::endl;
  for(const char* name : {"dragknob", "spot", "triceratops", "fandisk"})
    for(SMSP::Weight_type w : required)
    {
      if(sanitizer_run && (std::string(name) == "triceratops" || std::string(name) == "fandisk")) continue;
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

  // A time limit stops the solver, and the result says so.
  {
    Mesh m;
    SMSP::IO::read_triangle_mesh("data/fandisk.off", m);
    auto spm = m.add_property_map<Mesh::Vertex_index, Point_3>("v:smsp_sphere").first;
    std::size_t calls = 0;
    SMSP::Progress_callback stop = [&calls](const SMSP::Solver_progress&) { ++calls; return false; };
    SMSP::Relaxation_Newton_solver<> solver;
    solver.options().progress_interval = 0;
    const SMSP::Parameterization_result r =
      SMSP::parameterize(m, spm, SMSP::nonlinear_solver(solver, SMSP::progress_callback(stop)));
    SMSP_CHECK(r.status == SMSP::ERROR_NOT_CONVERGED && r.solver.cancelled && calls == 1,
               "cancelled by the callback: " << r.message);
  }

  const std::string shared = sanitizer_run ? std::string() : shared_meshes();
  if(shared.empty())
    std::cout << "SKIPPED: ../shared/meshes not found; knight and hand not run" << std::endl;
  else
    for(const char* name : {"knight", "hand"})
      for(SMSP::Weight_type w : required)
        run(shared + "/" + name + ".off", w);  // checks inside: a success must be certified
  return smsp_finish();
}
