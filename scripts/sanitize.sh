#!/usr/bin/env bash
# Builds a subset of the test executables with AddressSanitizer + UndefinedBehaviorSanitizer
# (the 'sanitize' preset) and runs them. The subset covers the readers, the elastic curve distance
# and the evaluation (the code that indexes buffers most); the heavier stage tests run in the normal
# build only, to keep CI short. Extra arguments are test executables to add (e.g. test_spectral).
set -euo pipefail
cd "$(dirname "$0")/.."
# ccache (installed by bootstrap.sh) reuses objects across clones: paths under the clone are
# rewritten relative to it, and the compile commands hold no absolute path of the clone.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
scripts/bootstrap.sh
targets=(test_preparation test_curve_distance test_retrieval "$@")
[[ -f test/test_fuzz_regressions.cpp ]] && targets+=(test_fuzz_regressions)
cmake --preset sanitize >/dev/null
cmake --build --preset sanitize -j "$(nproc)" --target "${targets[@]}"
# Tests of executables outside the subset show up as *_NOT_BUILT: skip them, the examples and the
# bof command (not built here: the MPI test runs it) and the package test.
ctest --preset sanitize -j "$(nproc)" -E "_NOT_BUILT|InstalledPackageBuildsConsumer|^example_|^BofIndexOnThreeMpiRanks"
