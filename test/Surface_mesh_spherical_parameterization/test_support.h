// Shared helpers of the test programs: a check macro that ignores NDEBUG, and a closing line.
#ifndef SMSP_TEST_SUPPORT_H
#define SMSP_TEST_SUPPORT_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;

static int smsp_passed = 0, smsp_failed = 0;

#define SMSP_CHECK(cond, what)                                                            \
  do {                                                                                    \
    if(cond) { ++smsp_passed; }                                                           \
    else { ++smsp_failed; std::cout << "FAILED: " << what << "  [" #cond "] at line " << __LINE__ << std::endl; } \
  } while(0)

inline int smsp_finish()
{
  std::cout << smsp_passed << " passed, " << smsp_failed << " failed" << std::endl;
  return smsp_failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

// The development meshes beside the project, if present (a user's clone has none).
inline std::string shared_meshes()
{
  const char* env = std::getenv("SMSP_SHARED_MESHES");
  std::string dir = env ? env : SMSP_SHARED_MESHES_DEFAULT;
  std::ifstream probe(dir + "/README.md");
  return probe ? dir : std::string();
}

#endif
