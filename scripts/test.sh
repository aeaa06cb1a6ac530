#!/usr/bin/env bash
# Builds and runs the tests: bootstrap (missing Debian packages), configure the 'test' preset,
# build, ctest. Extra arguments are passed to ctest (e.g. -R Spectral).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
cmake --preset test >/dev/null
cmake --build --preset test -j "$(nproc)"
ctest --preset test -j "$(nproc)" "$@"
