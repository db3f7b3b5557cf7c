cmake_minimum_required(VERSION 3.12...3.25)
# The version is defined once, in version.h.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/include/CGAL/Surface_mesh_spherical_parameterization/version.h
     SMSP_VERSION REGEX "define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_VERSION \"")
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" SMSP_VERSION "${SMSP_VERSION}")
project(Surface_mesh_spherical_parameterization VERSION ${SMSP_VERSION} LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# In the source tree everything is built; a project that adds this one with add_subdirectory(),
# or an install of the headers alone, needs only CGAL, Eigen and Boost.
string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" SMSP_TOP_LEVEL)
option(SMSP_BUILD_EXAMPLES "Build the examples and the tool (needs Boost.Program_options, nlohmann-json)" ${SMSP_TOP_LEVEL})
option(SMSP_BUILD_BENCHMARKS "Build the benchmark programs" ${SMSP_TOP_LEVEL})
option(SMSP_BUILD_TESTS "Build the tests" ${SMSP_TOP_LEVEL})
option(SMSP_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SMSP_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
if(SMSP_SANITIZE)
  # -O1 without -g: CGAL translation units compile several times faster than at -O2 -g.
  add_compile_options(-O1 -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(SMSP_BUILD_TESTS)
  include(CTest)
endif()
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
  target_link_libraries(Surface_mesh_spherical_parameterization INTERFACE CGAL::METIS_support)
  set(SMSP_WITH_METIS ON)
else()
  message(STATUS "METIS not found: Block_LDLT orders every matrix by AMD")
endif()

# Directory of the shared development meshes, used by the tests when present.
set(SMSP_SHARED_MESHES "${CMAKE_CURRENT_SOURCE_DIR}/../shared/meshes" CACHE PATH
    "Folder of the development meshes (optional)")

if(SMSP_BUILD_EXAMPLES)
  add_subdirectory(examples/Surface_mesh_spherical_parameterization)
endif()
if(SMSP_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Surface_mesh_spherical_parameterization)
endif()
if((SMSP_BUILD_TESTS AND BUILD_TESTING) OR SMSP_BUILD_FUZZERS)
  add_subdirectory(test/Surface_mesh_spherical_parameterization)
endif()

find_package(Doxygen QUIET)
# MathJax from Debian's libjs-mathjax renders the formulas without a network.
find_path(SMSP_MATHJAX_DIR MathJax.js PATHS /usr/share/javascript/mathjax NO_DEFAULT_PATH)
if(DOXYGEN_FOUND AND SMSP_TOP_LEVEL)
  if(NOT SMSP_MATHJAX_DIR)
    message("NOTICE: MathJax not found (Debian: libjs-mathjax); the manual's formulas will show as TeX.")
  endif()
  add_custom_target(doc COMMAND ${DOXYGEN_EXECUTABLE} Doxyfile
                    COMMAND ${CMAKE_COMMAND} -E create_symlink ${SMSP_MATHJAX_DIR} html/mathjax
                    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/doc/Surface_mesh_spherical_parameterization
                    VERBATIM)
endif()

# Install: the headers, the exported target CGAL::Surface_mesh_spherical_parameterization, and a
# package configuration that finds the same dependencies for find_package() downstream.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(SMSP_CONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Surface_mesh_spherical_parameterization)
install(DIRECTORY include/CGAL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Surface_mesh_spherical_parameterization EXPORT SMSPTargets)
install(EXPORT SMSPTargets NAMESPACE CGAL:: DESTINATION ${SMSP_CONFIG_DIR})
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/SMSPConfig.cmake.in [=[
@PACKAGE_INIT@
include(CMakeFindDependencyMacro)
find_dependency(CGAL)
find_dependency(Eigen3 3.3 NO_MODULE)
find_dependency(Threads)
include(CGAL_Eigen3_support)
if(@SMSP_WITH_METIS@)
  find_dependency(METIS)
  include(CGAL_METIS_support)
endif()
include("${CMAKE_CURRENT_LIST_DIR}/SMSPTargets.cmake")
check_required_components(Surface_mesh_spherical_parameterization)
]=])
if(NOT SMSP_WITH_METIS)
  set(SMSP_WITH_METIS OFF)
endif()
configure_package_config_file(${CMAKE_CURRENT_BINARY_DIR}/SMSPConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Surface_mesh_spherical_parameterizationConfig.cmake INSTALL_DESTINATION ${SMSP_CONFIG_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/Surface_mesh_spherical_parameterizationConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Surface_mesh_spherical_parameterizationConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/Surface_mesh_spherical_parameterizationConfigVersion.cmake
        DESTINATION ${SMSP_CONFIG_DIR})
