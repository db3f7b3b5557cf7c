cmake_minimum_required(VERSION 3.12...3.25)
project(Surface_mesh_spherical_parameterization LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(SMSP_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SMSP_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
if(SMSP_SANITIZE)
  # -O1 without -g: CGAL translation units compile several times faster than at -O2 -g.
  add_compile_options(-O1 -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(CTest)
find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)  # Block_LDLT factors large matrices on two threads
include(CGAL_Eigen3_support)
if(NOT TARGET CGAL::Eigen3_support)
  message(FATAL_ERROR "Eigen3 >= 3.3 is required")
endif()

add_library(Surface_mesh_spherical_parameterization INTERFACE)
target_include_directories(Surface_mesh_spherical_parameterization INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(Surface_mesh_spherical_parameterization INTERFACE CGAL::CGAL CGAL::Eigen3_support
                      Threads::Threads)
add_library(CGAL::Surface_mesh_spherical_parameterization ALIAS Surface_mesh_spherical_parameterization)
# Optional: METIS (Debian's libmetis-dev) orders the large Newton matrices of Block_LDLT.
find_package(METIS QUIET)
include(CGAL_METIS_support)
if(TARGET CGAL::METIS_support)
  message(STATUS "METIS found: Block_LDLT orders large matrices by nested dissection")
  target_link_libraries(Surface_mesh_spherical_parameterization INTERFACE $<BUILD_INTERFACE:CGAL::METIS_support>)
else()
  message(STATUS "METIS not found: Block_LDLT orders every matrix by AMD")
endif()

# Directory of the shared development meshes, used by the tests when present.
set(SMSP_SHARED_MESHES "${CMAKE_CURRENT_SOURCE_DIR}/../shared/meshes" CACHE PATH
    "Folder of the development meshes (optional)")

add_subdirectory(examples/Surface_mesh_spherical_parameterization)
add_subdirectory(benchmark/Surface_mesh_spherical_parameterization)
if(BUILD_TESTING OR SMSP_BUILD_FUZZERS)
  add_subdirectory(test/Surface_mesh_spherical_parameterization)
endif()

find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  add_custom_target(doc COMMAND ${DOXYGEN_EXECUTABLE} Doxyfile
                    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/doc/Surface_mesh_spherical_parameterization
                    VERBATIM)
endif()

include(GNUInstallDirs)
install(DIRECTORY include/CGAL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Surface_mesh_spherical_parameterization EXPORT SMSPTargets)
install(EXPORT SMSPTargets NAMESPACE CGAL::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Surface_mesh_spherical_parameterization)
