#!/usr/bin/env bash
# Builds and runs the tests: bootstrap (missing Debian packages, those of the Python module,
# MPI and FAISS included), configure the 'test' preset, build, ctest (the pytest suite of python/ included).
# Extra arguments are passed to ctest (e.g. -R Spectral).
set -euo pipefail
cd "$(dirname "$0")/.."
# ccache (installed by bootstrap.sh) reuses objects across clones: paths under the clone are
# rewritten relative to it, and the compile commands hold no absolute path of the clone.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
scripts/bootstrap.sh --with-python --with-mpi --with-faiss # the Python module, the MPI build of `bof index` and the HNSW search are tested too
cmake --preset test >/dev/null
cmake --build --preset test -j "$(nproc)"
ctest --preset test -j "$(nproc)" "$@"
