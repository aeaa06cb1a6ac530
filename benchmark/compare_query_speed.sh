#!/bin/bash
# The query path of two builds side by side, alternating, in one script (the machine is noisy):
# `bof`'s encoding of one mesh and the whole library call (describe + encode + search), on one
# thread and on two, medians of Google Benchmark repetitions (milliseconds).
#   benchmark/compare_query_speed.sh OLD_BM_QUERY NEW_BM_QUERY INDEX MESH [ROUNDS]
set -euo pipefail
old=$1 new=$2 index=$3 mesh=$4 rounds=${5:-3}
run() { # binary cpus -> "encode_ms whole_ms"
  taskset -c "$2" "$1" "$index" "$mesh" --benchmark_filter='Encode/bof/|WholeQuery' --benchmark_repetitions=3 \
    --benchmark_report_aggregates_only=true --benchmark_format=csv 2>/dev/null |
    awk -F, '/_median/ { gsub(/"/, "", $1); v[$1 ~ /Encode/ ? "e" : "w"] = $3 } END { printf "%.1f %.1f\n", v["e"], v["w"] }'
}
for cpus in 0 0,1; do
  for r in $(seq "$rounds"); do
    read -r oe ow < <(run "$old" "$cpus")
    read -r ne nw < <(run "$new" "$cpus")
    echo "cpus $cpus round $r: encode old $oe ms new $ne ms ($(echo "scale=2; $oe / $ne" | bc)x); whole old $ow ms new $nw ms ($(echo "scale=2; $ow / $nw" | bc)x)"
  done
done
