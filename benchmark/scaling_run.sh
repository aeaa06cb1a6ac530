#!/usr/bin/env bash
# The scaling run of the index (README, "Scaling"): for each size N, a synthetic collection of N
# jittered copies of the SHREC'10 meshes (bof_jitter_collection: random rotation, scale,
# translation and vertex noise; generated under $WORK, never committed) is indexed with
# `bof index --methods bof --search hnsw` on 1 process and with `mpirun -n 2` (2 threads per rank:
# training runs on rank 0 alone), and measured: build wall time, peak memory (the largest of the ranks' maximum resident
# sets), index size, whether the two index files are byte-identical, the HNSW build time; then Q
# original SHREC'10 meshes (never indexed: the collection holds noisy copies) are asked for their
# 10 nearest models with exact and with HNSW search (one thread): median search time of each,
# recall@10 of HNSW against exact.
#
#   benchmark/scaling_run.sh [N ...]          (default: 100 1000 10000)
#   env: WORK (default /tmp/bof_scaling), OUT (default results/scaling), Q (default 50),
#        RANKS_UP_TO (sizes above it are built on 2 ranks only; default 1000), RANKS (the rank counts,
#        default "1 2"), BUILD (build/release)
# Writes $OUT/scaling.tsv (one row per size and rank count) and prints a Markdown table.
set -euo pipefail
cd "$(dirname "$0")/.."
sizes=("$@")
[[ ${#sizes[@]} -gt 0 ]] || sizes=(100 1000 10000)
WORK=${WORK:-/tmp/bof_scaling} OUT=${OUT:-results/scaling} Q=${Q:-50} RANKS_UP_TO=${RANKS_UP_TO:-1000} BUILD=${BUILD:-build/release}
data=../shared/data/shrec10_nonrigid
[[ -d $data/meshes ]] || { echo "scaling_run.sh: $data not found" >&2; exit 1; }
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
scripts/bootstrap.sh --with-python --with-mpi --with-faiss
dpkg-query -W -f='${Status}' time 2>/dev/null | grep -q 'install ok installed' || apt-get install -y -qq time >/dev/null
cmake --preset release >/dev/null
cmake --build "$BUILD" --target bof bof_jitter_collection >/dev/null
bof=$PWD/$BUILD/tools/bof
# (root, more ranks than cores; no binding of a rank to one core: its threads need the cores)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 OMPI_MCA_hwloc_base_binding_policy=none
mkdir -p "$OUT" "$WORK"
tsv=$OUT/scaling.tsv
echo -e "models\tranks\tthreads_per_rank\tbuild_s\thnsw_build_s\tpeak_mb\tindex_mb\tidentical_to_1_rank\texact_search_ms\thnsw_search_ms\trecall_at_10" > "$tsv"
mapfile -t queries < <(ls "$data"/meshes/*.off | sort | head -n "$Q")

for n in "${sizes[@]}"; do
  col=$WORK/c$n
  [[ -f $col/collection.cla ]] || "$BUILD/benchmark/bof_jitter_collection" "$data" "$n" "$col" >/dev/null
  read -r -a rank_counts <<< "${RANKS:-1 2}"
  (( n > RANKS_UP_TO )) && [[ -z ${RANKS:-} ]] && rank_counts=(2)
  for r in "${rank_counts[@]}"; do
    idx=$WORK/c$n.r$r.bofidx
    t=2 # per rank: training runs on rank 0 alone, on its threads
    rm -f "$WORK"/rss.* "$WORK/log.$n.$r"
    start=$(date +%s.%N)
    # each rank measures itself (GNU time, maximum resident set in kB)
    cmd=(sh -c "exec /usr/bin/time -f %M -o $WORK/rss.\${OMPI_COMM_WORLD_RANK:-0} $bof index $col/meshes -o $idx --labels $col/collection.cla --methods bof --search hnsw --threads $t")
    if (( r == 1 )); then "${cmd[@]}" 2>>"$WORK/log.$n.$r"; else mpirun -n "$r" "${cmd[@]}" 2>>"$WORK/log.$n.$r"; fi
    end=$(date +%s.%N)
    build=$(awk "BEGIN { print $end - $start }")
    peak=$(cat "$WORK"/rss.* | sort -n | tail -n 1)
    size=$(stat -c %s "$idx")
    ident=-
    other=$WORK/c$n.r1.bofidx
    (( r == 1 )) && other=$WORK/c$n.r2.bofidx
    if [[ -f $other ]]; then cmp -s "$other" "$idx" && ident=yes || ident=no; fi
    "$bof" query "$idx" "${queries[@]}" -k 10 --search exact --threads 1 --json --cache "$WORK/qcache" > "$WORK/exact.$n.json" 2>/dev/null || true
    "$bof" query "$idx" "${queries[@]}" -k 10 --search hnsw --threads 1 --json --cache "$WORK/qcache" > "$WORK/hnsw.$n.json" 2>/dev/null || true
    read -r hb ex hn rec < <(/usr/bin/python3 - "$WORK/exact.$n.json" "$WORK/hnsw.$n.json" "$WORK/log.$n.$r" <<'EOF'
import json, re, statistics, sys
e, h = (json.load(open(f)) for f in sys.argv[1:3])
log = open(sys.argv[3]).read()
m = re.search(r"HNSW graph of \S+: \d+ models \(([\d.]+) s\)", log)
hb = m.group(1) if m else "-"
es = [q["seconds"]["search"] * 1e3 for q in e["queries"]]
hs = [q["seconds"]["search"] * 1e3 for q in h["queries"]]
found = total = 0
for a, b in zip(e["queries"], h["queries"]):
    A = {x["name"] for x in a["matches"]}
    found += len(A & {x["name"] for x in b["matches"]})
    total += len(A)
print(hb, "%.3f" % statistics.median(es), "%.3f" % statistics.median(hs), "%.4f" % (found / total))
EOF
)
    row="$n\t$r\t$t\t$(printf %.1f "$build")\t$hb\t$(( peak / 1024 ))\t$(awk "BEGIN { printf \"%.1f\", $size / 1048576 }")\t$ident\t$ex\t$hn\t$rec"
    echo -e "$row" >> "$tsv"
    echo -e "$row" >&2
  done
done
echo
echo "| models | ranks × threads | build (s) | of which HNSW (s) | peak memory (MB) | index (MB) | = other rank count | exact search (ms) | HNSW search (ms) | recall@10 |"
echo "|---|---|---|---|---|---|---|---|---|---|"
tail -n +2 "$tsv" | while IFS=$'\t' read -r n r t b hb p s i ex hn rec; do
  echo "| $n | $r × $t | $b | $hb | $p | $s | $i | $ex | $hn | $rec |"
done
