#!/usr/bin/env bash
# The effect of `bof index --train-sample N` on the scores (README, "Scaling"): the labelled
# meshes of a dataset are indexed with method bof trained on seeded samples of several sizes (the
# others encoded as models never seen), and the index's own distance matrix is scored (PSB
# NN / FT / ST / E / DCG over all its models).
#   benchmark/train_sample_effect.sh DATASET_DIR CLA N...        e.g.
#   benchmark/train_sample_effect.sh ../shared/data/shrec10_nonrigid ../shared/data/shrec10_nonrigid/shrec10_nonrigid.cla 25 50 100 0
# (0: the whole collection). env: BUILD (build/release: bof), PYBUILD (build/test/python: the module),
# WORK (/tmp/bof_train_sample), THREADS (2), SEED (0).
set -euo pipefail
cd "$(dirname "$0")/.."
data=$1 cla=$2
shift 2
BUILD=${BUILD:-build/release} PYBUILD=${PYBUILD:-build/test/python} WORK=${WORK:-/tmp/bof_train_sample} THREADS=${THREADS:-2} SEED=${SEED:-0}
rm -rf "$WORK" && mkdir -p "$WORK/meshes"
# only the models the .cla lists (by file stem, or its digits after a prefix, as `bof index --labels` matches them)
/usr/bin/python3 - "$data/meshes" "$cla" "$WORK/meshes" <<'PY'
import os, re, sys
src, cla, out = sys.argv[1:4]
ids = set()
lines = [l.split() for l in open(cla) if l.strip()]
for l in lines[2:]:
    if len(l) == 1: ids.add(l[0])
for f in sorted(os.listdir(src)):
    stem = os.path.splitext(f)[0]
    m = re.match(r"[^\d]*(\d+)$", stem)
    if stem in ids or (m and m.group(1) in ids):
        os.symlink(os.path.abspath(os.path.join(src, f)), os.path.join(out, f))
PY
echo "$(ls "$WORK/meshes" | wc -l) labelled meshes of $data" >&2
echo "| train sample | trained on | NN | FT | ST | E | DCG | index wall (s) |"
echo "|---|---|---|---|---|---|---|---|"
for n in "$@"; do
  start=$(date +%s.%N)
  "$BUILD/tools/bof" index "$WORK/meshes" -o "$WORK/i$n.bofidx" --methods bof --labels "$cla" --train-sample "$n" \
      --seed "$SEED" --threads "$THREADS" 2> "$WORK/log$n"
  wall=$(awk "BEGIN { printf \"%.1f\", $(date +%s.%N) - $start }")
  trained=$(grep -o 'trained on [0-9]*' "$WORK/log$n" | grep -o '[0-9]*')
  PYTHONPATH=$PYBUILD /usr/bin/python3 - "$WORK/i$n.bofidx" "$n" "$trained" "$wall" <<'PY'
import sys, cgal_bof
f, n, trained, wall = sys.argv[1:5]
i = cgal_bof.Index.load(f)
s = cgal_bof.evaluate(i.distance_matrix(), i.labels)
print("| %s | %s | %.3f | %.3f | %.3f | %.3f | %.3f | %s |" % ("all" if n == "0" else n, trained, s["nn"], s["ft"], s["st"], s["e"], s["dcg"], wall))
PY
done
