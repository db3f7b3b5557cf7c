# Uses an installed package: cmake -DCMAKE_PREFIX_PATH=PREFIX
cmake_minimum_required(VERSION 3.14...3.25)
project(SMSP_downstream_find_package LANGUAGES CXX)
find_package(Surface_mesh_spherical_parameterization 0.14 REQUIRED)
add_executable(downstream ../downstream.cpp)
target_compile_features(downstream PRIVATE cxx_std_17)
target_link_libraries(downstream PRIVATE CGAL::Surface_mesh_spherical_parameterization)
