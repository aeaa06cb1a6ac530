#!/usr/bin/env bash
# What the paper leaves open, swept on shrec10_subset25 in the paper's convention (doc/reproducing.md,
# "What the paper leaves open"): vocabulary size 16-256, hard or soft votes, L1-normalised or raw
# histogram, and the mean shape of the k-means (tangent: k-means in the tangent space at the
# Karcher mean; literal: k-means of the flattened normalised curves), every other choice
# bof-paper's (one band, no size coordinate, no fusion); one bof_benchmark run per seed.
#   benchmark/paper_sweep.sh [SEEDS...]     (default: 0 1 2; env BIN, DATA, OUT)
# Prints one row per setting: NN / FT / ST per seed and their means, and whether the means reach
# the paper's BOF row (NN 0.88, FT 0.824, ST 0.968).
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/release/benchmark/bof_benchmark}
DATA=${DATA:-../shared/data/shrec10_subset25}
OUT=${OUT:-results/paper_sweep}
seeds=("$@")
[[ ${#seeds[@]} -gt 0 ]] || seeds=(0 1 2)
[[ -x $BIN ]] || { echo "error: $BIN not built (scripts/benchmark.sh builds it)" >&2; exit 1; }
methods=""
for c in tangent literal; do for k in 16 32 64 128 256; do for s in 0 1; do for n in l1 none; do
  methods="$methods,bof-paper:clustering=$c:k=$k:soft=$s:norm=$n"
done; done; done; done
methods=${methods#,}
for seed in "${seeds[@]}"; do
  "$BIN" --dataset "$DATA" --methods "$methods" --threads 2 --seed "$seed" --quiet --cache "$OUT/cache" --resume \
    --out "$OUT/seed$seed" > "$OUT.seed$seed.log" 2>&1 || { mkdir -p "$(dirname "$OUT")"; cat "$OUT.seed$seed.log" >&2; exit 1; }
done
python3 - "$OUT" "${seeds[@]}" <<'PY'
import json, sys
out, seeds = sys.argv[1], sys.argv[2:]
runs = [json.load(open('%s/seed%s/results.json' % (out, s)))['methods'] for s in seeds]
print('| mean shape | K | votes | histogram | ' + ' | '.join('seed %s NN / FT / ST' % s for s in seeds) + ' | mean NN / FT / ST | reaches 0.88 / 0.824 / 0.968 |')
print('|---|---|---|---|' + '---|' * len(seeds) + '---|---|')
for m in runs[0]:
    o = dict(kv.split('=') for kv in m.split(':')[1:])
    sc = [[r[m]['paper'][k] for k in ('nn', 'ft', 'st')] for r in runs]
    mean = [sum(x[i] for x in sc) / len(sc) for i in range(3)]
    ok = mean[0] >= 0.88 and mean[1] >= 0.824 and mean[2] >= 0.968
    print('| %s | %s | %s | %s | %s | %s | %s |' % (o['clustering'], o['k'], 'soft' if o['soft'] == '1' else 'hard',
          'L1-normalised' if o['norm'] == 'l1' else 'raw counts', ' | '.join('%.3f / %.3f / %.3f' % tuple(x) for x in sc),
          '%.3f / %.3f / %.3f' % tuple(mean), '**yes**' if ok else 'no'))
PY
