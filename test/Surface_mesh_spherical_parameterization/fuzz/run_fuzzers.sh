#!/usr/bin/env bash
# Builds the seed corpora (bundled meshes and broken inputs, plus ../shared/meshes/bad and the
# small shared meshes when present) and runs each fuzzer for SECONDS (default 60) per target.
# Usage: run_fuzzers.sh BUILD_DIR [SECONDS]
set -euo pipefail
build=$1
seconds=${2:-60}
here=$(cd "$(dirname "$0")" && pwd)
data=$here/../data
shared=$here/../../../../shared/meshes
work=$build/fuzz_work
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
head -c 400 /dev/zero > "$work/certify/zeros"
for target in read certify; do
  echo "== fuzz_$target: $seconds s"
  "$build/test/Surface_mesh_spherical_parameterization/fuzz_$target" "$work/$target" \
    -max_total_time="$seconds" -rss_limit_mb=4096 -timeout=30 -print_final_stats=1 \
    -artifact_prefix="$work/artifacts/" 2>&1 | grep -E "^#[0-9]+.*(DONE|pulse)|stat::number_of_executed_units|ERROR|SUMMARY|crash|Test unit" | tail -n 4
  [ "${PIPESTATUS[0]}" -eq 0 ] || { echo "fuzz_$target found a failure: see $work/artifacts"; exit 1; }
done
