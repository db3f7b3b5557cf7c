cmake_minimum_required(VERSION 3.12...3.25)
project(Surface_mesh_spherical_parameterization_Benchmarks)

find_package(Boost REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3 REQUIRED)
create_single_source_cgal_program("benchmark_sphere.cpp" NO_TESTING)
target_link_libraries(benchmark_sphere PRIVATE Surface_mesh_spherical_parameterization Boost::program_options
                      nlohmann_json::nlohmann_json)
create_single_source_cgal_program("benchmark_distortion.cpp" NO_TESTING)
target_link_libraries(benchmark_distortion PRIVATE Surface_mesh_spherical_parameterization Boost::program_options)

# Optional: CHOLMOD and UMFPACK (Debian's libsuitesparse-dev) as Newton backends to compare.
find_path(SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
find_library(UMFPACK_LIBRARY umfpack)
if(SUITESPARSE_INCLUDE_DIR AND CHOLMOD_LIBRARY AND UMFPACK_LIBRARY)
  message(STATUS "SuiteSparse found: the benchmark compares CHOLMOD and UMFPACK too")
  target_include_directories(benchmark_sphere PRIVATE ${SUITESPARSE_INCLUDE_DIR})
  target_link_libraries(benchmark_sphere PRIVATE ${CHOLMOD_LIBRARY} ${UMFPACK_LIBRARY})
  target_compile_definitions(benchmark_sphere PRIVATE SMSP_HAS_SUITESPARSE)
else()
  message(STATUS "SuiteSparse not found: the benchmark compares Eigen's solvers only")
endif()
