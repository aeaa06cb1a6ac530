#!/bin/bash
# Per-stage time of one query at real resolutions, on one core: a SHREC'10 mesh of 1,002 vertices
# refined by Loop and sqrt(3) subdivision (bof_refine_mesh: 4,002, 16,002, 48,002 vertices), each
# described (stage 0 read + prepare, stage 1 eigenbasis, stages 2-4 feature points + mapping
# function + curves) and encoded by the methods of INDEX (bm_query, medians of Google Benchmark
# repetitions), then the 48,002-vertex mesh again with --target-vertices 1000 (the simplification
# timed with stage 0). Prints a Markdown table (milliseconds).
#   benchmark/resolution_table.sh INDEX [MESH] [REPETITIONS]
# INDEX: e.g. build/release/tools/bof index ../shared/data/shrec10_nonrigid -o nonrigid.bofidx --methods bof
set -euo pipefail
cd "$(dirname "$0")/.."
index=${1:?usage: benchmark/resolution_table.sh INDEX [MESH] [REPETITIONS]}
mesh=${2:-../shared/data/shrec10_nonrigid/meshes/T0.off}
reps=${3:-3}
bin=build/release/benchmark
for t in bof_refine_mesh bm_query; do
  [[ -x $bin/$t ]] || { echo "error: $bin/$t missing: cmake --build build/release --target $t" >&2; exit 1; }
done
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
declare -A refine=([1k]="" [4k]="--loop 1" [16k]="--loop 2" [48k]="--loop 2 --sqrt3 1")
cat > "$tmp/row.py" <<'PY'
import json, sys
runs = json.load(sys.stdin)["benchmarks"]
med = [b for b in runs if b.get("aggregate_name") == "median"] or runs  # one repetition: no aggregates
v = {b["run_name"].split("/")[0] + ("/" + b["run_name"].split("/")[1] if b["run_name"].startswith("Encode") else ""): b["real_time"] for b in med}
enc = ", ".join("%s %.0f" % (k.split("/")[1], t) for k, t in v.items() if k.startswith("Encode/"))
print("| %.1f | %.0f | %.1f | %s | %.0f |" % (v["ReadAndPrepare"], v["Eigenbasis"], v["Curves"], enc, v["WholeQuery"]))
PY
row() { # mesh [--target-vertices N] -> the rest of a table row
  local f=$1; shift
  taskset -c 0 "$bin/bm_query" "$index" "$f" "$@" --benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true \
    --benchmark_format=json 2>/dev/null | python3 "$tmp/row.py"
}
echo "| mesh | stage 0: read + prepare | stage 1: eigenbasis (k = 100) | stages 2-4: curves | encoding | whole query |"
echo "|---|---|---|---|---|---|"
for r in 1k 4k 16k 48k; do
  f=$tmp/$r.off
  # shellcheck disable=SC2086
  n=$("$bin/bof_refine_mesh" "$mesh" "$f" ${refine[$r]} | sed 's/.*: \([0-9]*\) vertices.*/\1/')
  echo -n "| $n vertices "; row "$f"
done
echo -n "| 48002 vertices, --target-vertices 1000 "; row "$tmp/48k.off" --target-vertices 1000
