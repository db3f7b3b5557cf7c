cmake_minimum_required(VERSION 3.12...3.25)
project(Surface_mesh_spherical_parameterization_Examples)

find_package(Boost REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3 REQUIRED)

create_single_source_cgal_program("spherical_parameterize.cpp" NO_TESTING)
target_link_libraries(spherical_parameterize PRIVATE Surface_mesh_spherical_parameterization
                      Boost::program_options nlohmann_json::nlohmann_json)

create_single_source_cgal_program("parameterize_sphere.cpp")
target_link_libraries(parameterize_sphere PRIVATE Surface_mesh_spherical_parameterization)
# The application examples, the renderer and the application benchmark share the mapping,
# compiled once: they instantiate only their application, not the solvers.
add_library(smsp_mapped_mesh STATIC mapped_mesh.cpp)
target_link_libraries(smsp_mapped_mesh PUBLIC Surface_mesh_spherical_parameterization CGAL::CGAL)
create_single_source_cgal_program("remesh_on_sphere.cpp" NO_TESTING)
target_link_libraries(remesh_on_sphere PRIVATE smsp_mapped_mesh Boost::program_options)
create_single_source_cgal_program("spherical_harmonics.cpp" NO_TESTING)
target_link_libraries(spherical_harmonics PRIVATE smsp_mapped_mesh Boost::program_options)
create_single_source_cgal_program("transfer_attributes.cpp" NO_TESTING)
target_link_libraries(transfer_attributes PRIVATE smsp_mapped_mesh Boost::program_options)
create_single_source_cgal_program("locate_on_sphere.cpp")
target_link_libraries(locate_on_sphere PRIVATE smsp_mapped_mesh)

# Texture coordinates written as OBJ with `vt` through Assimp (CGAL's OBJ writer has no `vt`).
find_package(assimp CONFIG QUIET)
if(TARGET assimp::assimp)
  create_single_source_cgal_program("sphere_uv.cpp" NO_TESTING)
  target_link_libraries(sphere_uv PRIVATE smsp_mapped_mesh Boost::program_options assimp::assimp)
else()
  message("NOTICE: Assimp not found (Debian: libassimp-dev); sphere_uv is not built.")
endif()

# The PNG renderer of the manual's figures (libpng only here, never in the headers).
find_package(PNG)
if(PNG_FOUND)
  create_single_source_cgal_program("render_spheres.cpp" NO_TESTING)
  create_single_source_cgal_program("morph_meshes.cpp" NO_TESTING)
  target_link_libraries(morph_meshes PRIVATE smsp_mapped_mesh Boost::program_options PNG::PNG)
  target_link_libraries(render_spheres PRIVATE smsp_mapped_mesh Boost::program_options PNG::PNG)
else()
  message("NOTICE: libpng not found (Debian: libpng-dev); render_spheres and morph_meshes are not built.")
endif()
