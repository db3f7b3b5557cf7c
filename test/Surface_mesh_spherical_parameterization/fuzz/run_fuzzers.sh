#!/usr/bin/env bash
# Builds the seed corpora (bundled meshes and broken inputs, plus ../shared/meshes/bad and the
# small shared meshes when present) and runs each fuzzer with a fixed seed for a fixed number
# of executions (about a minute each on a 2-core machine), so that a run is reproducible. Each
# input must be answered within 10 s, 2 GB of resident memory (ASan's included) and no single
# allocation of 200 MB.
# Usage: run_fuzzers.sh BUILD_DIR [SCALE]   (SCALE multiplies the numbers of executions)
set -euo pipefail
build=$1
scale=${2:-1}
here=$(cd "$(dirname "$0")" && pwd)
data=$here/../data
shared=$here/../../../../shared/meshes
work=$build/fuzz_work
# A failed allocation must reach the code as std::bad_alloc, as it does outside ASan.
export ASAN_OPTIONS=allocator_may_return_null=1
rm -rf "$work" && mkdir -p "$work/read" "$work/certify" "$work/artifacts"
add() {  # add FILE to the read corpus with its format byte
  local f=$1 b
  case "${f##*.}" in off) b='\x00';; obj) b='\x01';; ply) b='\x02';; stl) b='\x03';; *) return;; esac
  { printf "$b"; head -c 200000 "$f"; } > "$work/read/$(basename "$f").seed"
}
for f in "$data"/*; do add "$f"; done
if [ -d "$shared/bad" ]; then
  for f in "$shared"/bad/*; do add "$f"; done
  for m in dragknob knight hand; do add "$shared/$m.off"; done
else
  echo "NOTICE: ../shared/meshes not found; seeds from the bundled data only"
fi
# Header mutations (file_mutations.h): magic words, counts off by one and by 10^9, negative or
# missing counts, ASCII/binary confusion, in every format.
"$build/test/Surface_mesh_spherical_parameterization/make_read_seeds" "$data/dragknob.off" "$work/read"
head -c 400 /dev/zero > "$work/certify/zeros"
limits="-rss_limit_mb=2048 -malloc_limit_mb=200 -timeout=10"
runs_read=$((3000 * scale)); runs_certify=$((200000 * scale))
for target in read certify; do
  runs_var=runs_$target; runs=${!runs_var}
  fuzzer=$build/test/Surface_mesh_spherical_parameterization/fuzz_$target
  # Inputs that once failed (regressions/<target>-*) must pass first.
  for r in "$here"/regressions/"$target"-*; do
    [ -e "$r" ] || continue
    "$fuzzer" $limits "$r" > "$work/regression.log" 2>&1 || { cat "$work/regression.log"; echo "regression $r fails"; exit 1; }
    echo "regression $(basename "$r"): passes"
  done
  echo "== fuzz_$target: $runs executions, seed 1"
  if ! "$fuzzer" "$work/$target" -seed=1 -runs="$runs" $limits -print_final_stats=1 \
       -artifact_prefix="$work/artifacts/" > "$work/$target.log" 2>&1; then
    grep -E "ERROR|SUMMARY|runtime error|Test unit" "$work/$target.log" | head -n 20
    echo "fuzz_$target found a failure: see $work/artifacts"
    exit 1
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$work/$target.log"
done
