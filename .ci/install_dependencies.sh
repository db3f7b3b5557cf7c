#!/usr/bin/env bash
# Installs what the package needs on Debian 12 (run as root): compiler, CMake, CGAL 5.5,
# Eigen 3.4, Boost (headers + program_options), nlohmann-json, libpng (render_spheres), Assimp
# (sphere_uv writes OBJ with texture coordinates), METIS
# (optional, the ordering of Block_LDLT's large matrices), doxygen and MathJax (the manual's
# formulas, offline), GNU parallel (the manual's cohort recipe), OpenMesh (a test of
# CGAL's adapter), ccache, and clang with its
# runtime libraries for the fuzz targets.
set -euo pipefail
packages="g++ make cmake ccache libcgal-dev libeigen3-dev libboost-dev libboost-program-options-dev
          nlohmann-json3-dev libpng-dev libassimp-dev libmetis-dev doxygen libjs-mathjax parallel libopenmesh-dev clang libclang-rt-14-dev"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends $missing
fi
