#!/usr/bin/env bash
# `mpirun -n 3 bof index` writes the index file `bof index` writes on one process, byte for byte
# (shrec10_subset25, a training sample of 8 of its 25 models, two methods); then a query of the
# 3-rank index answers as that of the 1-process one. Usage: mpi_index_test.sh BOF MPIRUN DATA_DIR WORK_DIR
set -euo pipefail
bof=$1 mpirun=$2 data=$3/shrec10_subset25 work=$4
if [[ ! -d $data/meshes ]]; then echo "data not found: $data (skipped)"; exit 0; fi
rm -rf "$work" && mkdir -p "$work"
# Open MPI refuses root without these, and 3 ranks on fewer cores without --oversubscribe
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 OMPI_MCA_hwloc_base_binding_policy=none
args=(--methods bof:dp=0,shapedna --train-sample 8 --seed 4 --labels "$data/shrec10_subset25.cla" --quiet)
"$bof" index "$data/meshes" -o "$work/one.bofidx" --threads 2 "${args[@]}"
"$mpirun" -n 3 "$bof" index "$data/meshes" -o "$work/three.bofidx" --threads 1 "${args[@]}"
cmp "$work/one.bofidx" "$work/three.bofidx"
"$bof" info "$work/three.bofidx" | grep -q '25 models'
q=$(ls "$data"/meshes/*.off | head -n 1)
diff <("$bof" query "$work/one.bofidx" "$q" -k 5) <("$bof" query "$work/three.bofidx" "$q" -k 5)
echo "1 process and 3 ranks: byte-identical index ($(stat -c %s "$work/one.bofidx") bytes)"
