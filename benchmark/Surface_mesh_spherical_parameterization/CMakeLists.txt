cmake_minimum_required(VERSION 3.12...3.25)
project(Surface_mesh_spherical_parameterization_Benchmarks)

find_package(Boost REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3 REQUIRED)
create_single_source_cgal_program("benchmark_sphere.cpp" NO_TESTING)
target_link_libraries(benchmark_sphere PRIVATE Surface_mesh_spherical_parameterization Boost::program_options
                      nlohmann_json::nlohmann_json)
create_single_source_cgal_program("benchmark_distortion.cpp" NO_TESTING)
target_link_libraries(benchmark_distortion PRIVATE Surface_mesh_spherical_parameterization Boost::program_options)
