// Texture coordinates from a certified spherical map, with the seams cut: writes the mesh as OBJ
// with `vt` (through Assimp), then reads it back to check what was written.
//
//   sphere_uv [--layout cube|equirectangular] [--optimize none|area|conformal|isometric] IN OUT.obj
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_spherical_parameterization/sphere_uv.h>
#include "mapped_mesh.h"
#include "program_support.h"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace SMSP = CGAL::Surface_mesh_spherical_parameterization;

namespace {

// Writes `mesh` with the corner coordinates `uv` as OBJ: one Assimp vertex per distinct
// (vertex, uv) pair, which its exporter writes as shared `v` lines and separate `vt` lines.
bool write_textured_obj(const Mesh& mesh, Mesh::Property_map<Mesh::Halfedge_index, K::Point_2> uv, const std::string& file)
{
  aiScene scene;
  scene.mRootNode = new aiNode();
  scene.mRootNode->mMeshes = new unsigned[1]{0};
  scene.mRootNode->mNumMeshes = 1;
  scene.mMaterials = new aiMaterial*[1]{new aiMaterial()};
  scene.mNumMaterials = 1;
  aiMesh* out = new aiMesh();
  scene.mMeshes = new aiMesh*[1]{out};
  scene.mNumMeshes = 1;
  std::map<std::pair<Mesh::Vertex_index, std::pair<double, double>>, unsigned> index;
  for(Mesh::Halfedge_index h : halfedges(mesh))
    if(!is_border(h, mesh)) index.emplace(std::make_pair(target(h, mesh), std::make_pair(uv[h].x(), uv[h].y())), 0);
  out->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  out->mNumVertices = unsigned(index.size());
  out->mVertices = new aiVector3D[index.size()];
  out->mTextureCoords[0] = new aiVector3D[index.size()];
  out->mNumUVComponents[0] = 2;
  unsigned next = 0;
  for(auto& entry : index)
  {
    const K::Point_3& p = mesh.point(entry.first.first);
    out->mVertices[next] = aiVector3D(ai_real(p.x()), ai_real(p.y()), ai_real(p.z()));
    out->mTextureCoords[0][next] = aiVector3D(ai_real(entry.first.second.first), ai_real(entry.first.second.second), 0);
    entry.second = next++;
  }
  out->mNumFaces = unsigned(mesh.number_of_faces());
  out->mFaces = new aiFace[out->mNumFaces];
  unsigned f = 0;
  for(Mesh::Face_index face : faces(mesh))
  {
    aiFace& a = out->mFaces[f++];
    a.mNumIndices = 3;
    a.mIndices = new unsigned[3];
    unsigned k = 0;
    for(Mesh::Halfedge_index h : halfedges_around_face(halfedge(face, mesh), mesh))
      a.mIndices[k++] = index[std::make_pair(target(h, mesh), std::make_pair(uv[h].x(), uv[h].y()))];
  }
  Assimp::Exporter exporter;
  return exporter.Export(&scene, "objnomtl", file) == aiReturn_SUCCESS;
}

} // namespace

int main(int argc, char** argv)
{
  namespace po = boost::program_options;
  std::string layout_name = "cube", optimize = "area";
  po::options_description options("sphere_uv [options] IN OUT.obj");
  options.add_options()("help,h", "this help")
    ("layout", po::value<std::string>(&layout_name)->default_value(layout_name), "cube (no uv triangle inverted) or equirectangular")
    ("optimize", po::value<std::string>(&optimize)->default_value(optimize), "distortion optimizer: none, area, conformal or isometric");
  std::vector<std::string> files;
  po::variables_map vm;
  std::string error;
  if(!parse_command_line(argc, argv, options, files, vm, error) || vm.count("help") || files.size() != 2
     || !optimizer_name_is_known(optimize) || (layout_name != "equirectangular" && layout_name != "cube"))
  {
    std::cerr << (error.empty() ? "" : error + "\n") << options;
    return vm.count("help") ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  Mapped_mesh mapped;
  if(!check_writable(files[1], error) || !read_and_map(files[0], optimize, mapped, error))
  {
    std::cerr << error << std::endl;
    return EXIT_FAILURE;
  }
  Mesh& mesh = mapped.mesh;
  const Sphere_map sphere = mapped.sphere;

  auto uv = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  const SMSP::Uv_report layout = SMSP::sphere_uv(
    mesh, sphere, layout_name == "cube" ? SMSP::Uv_layout::CUBE : SMSP::Uv_layout::EQUIRECTANGULAR, uv);
  std::cout << layout.message << std::endl;
  if(layout.status != SMSP::OK) return EXIT_FAILURE;
  if(layout.inverted_faces > 0)
    std::cout << "warning: " << layout.inverted_faces << " uv triangles are inverted (slivers on the sphere, whose "
              << "arcs the equirectangular layout bends); the cube layout has none" << std::endl;
  if(!write_replacing(files[1], [&](const std::string& file) { return write_textured_obj(mesh, uv, file); }))
  {
    std::cerr << files[1] << ": cannot write the file" << std::endl;
    return EXIT_FAILURE;
  }
  Assimp::Importer importer;
  const aiScene* back = importer.ReadFile(files[1], aiProcess_JoinIdenticalVertices);
  if(!back || back->mNumMeshes != 1 || !back->mMeshes[0]->HasTextureCoords(0))
  {
    std::cerr << files[1] << ": cannot read back the texture coordinates" << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "wrote " << files[1] << ": read back " << back->mMeshes[0]->mNumFaces << " faces, "
            << back->mMeshes[0]->mNumVertices << " textured vertices" << std::endl;
  return EXIT_SUCCESS;
}
