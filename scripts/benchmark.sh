#!/usr/bin/env bash
# Builds the release preset and runs bof_benchmark.
#   scripts/benchmark.sh                   the synthetic default dataset (generated into OUT/synthetic)
#   scripts/benchmark.sh DATASET_DIR       a dataset folder (meshes/ + .cla or classes.csv)
#   scripts/benchmark.sh DATASET_DIR ARGS  extra arguments for bof_benchmark (e.g. --methods bof,icc)
# Output folder: $BOF_OUT (default: results/<dataset name>).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
cmake --preset release >/dev/null
cmake --build --preset release --target bof_benchmark -j "$(nproc)"
args=()
name=synthetic
if [[ $# -gt 0 && "$1" != --* ]]; then
  args+=(--dataset "$1")
  name=$(basename "$(cd "$1" && pwd)")
  shift
fi
out=${BOF_OUT:-results/$name}
exec build/release/benchmark/bof_benchmark "${args[@]}" --out "$out" "$@"
