#!/usr/bin/env bash
# The manual's GNU parallel recipe on the given meshes, two jobs at a time: every mesh must get
# its sphere and a report that says OK.
#   run_gnu_parallel.sh TOOL OUTDIR MESH...
set -euo pipefail
tool=$1 out=$2
shift 2
rm -rf "$out" && mkdir -p "$out"
printf '%s\n' "$@" > "$out/cohort.txt"
parallel --will-cite -j 2 "$tool" -q --report "$out"/{/.}.json {} "$out"/{/.}_sphere.off :::: "$out/cohort.txt" > /dev/null
certified=0
for mesh in "$@"; do
  name=$(basename "${mesh%.*}")
  [ -s "$out/${name}_sphere.off" ] && grep -q '"status": "OK"' "$out/$name.json" && certified=$((certified + 1))
done
echo "certified $certified of $#"
