# Uses the source tree: cmake -DSMSP_SOURCE_DIR=path/to/the/package
cmake_minimum_required(VERSION 3.14...3.25)
project(SMSP_downstream_add_subdirectory LANGUAGES CXX)
add_subdirectory(${SMSP_SOURCE_DIR} smsp)
add_executable(downstream ../downstream.cpp)
target_compile_features(downstream PRIVATE cxx_std_17)
target_link_libraries(downstream PRIVATE CGAL::Surface_mesh_spherical_parameterization)
