#!/usr/bin/env bash
# Builds the Doxygen manual into build/doc/doc/html (any Doxygen warning fails the build).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh --with-doc
cmake -S . -B build/doc -G Ninja -DCGAL_BOF_BUILD_DOC=ON -DCGAL_BOF_BUILD_TESTS=OFF \
      -DCGAL_BOF_BUILD_EXAMPLES=OFF -DCGAL_BOF_BUILD_BENCHMARKS=OFF -DCGAL_BOF_BUILD_TOOLS=OFF >/dev/null
cmake --build build/doc --target doc
echo "manual: build/doc/doc/html/index.html"
