#!/usr/bin/env bash
# Installs the Debian 12 packages CGAL_bof needs to build, test and benchmark.
# Idempotent: prints nothing and exits 0 when everything is already installed.
# Usage: scripts/bootstrap.sh [--with-doc] [--with-fuzz] [--with-python] [--with-mpi] [--with-faiss]
set -euo pipefail

packages=(cmake ninja-build g++ libcgal-dev libeigen3-dev libspectra-dev libboost-dev
          libgtest-dev libgmock-dev libbenchmark-dev libtbb-dev nlohmann-json3-dev libcli11-dev ccache)
for arg in "$@"; do
  case "$arg" in
    --with-doc) packages+=(doxygen graphviz) ;;
    # libFuzzer's runtime is in libclang-rt-14-dev, which clang only recommends; llvm provides
    # llvm-symbolizer for readable sanitizer stack traces.
    --with-fuzz) packages+=(clang libclang-rt-14-dev llvm) ;;
    # the Python module (pybind11), its tests and examples, and the scipy comparison of the eigensolver
    --with-python) packages+=(pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib python3-scipy) ;;
    # `mpirun -n N bof index` (Boost.MPI over Open MPI) and its test
    --with-mpi) packages+=(libboost-mpi-dev libopenmpi-dev openmpi-bin) ;;
    # the index's approximate search (HNSW); FAISS's CMake package needs OpenMP's and BLAS's headers
    --with-faiss) packages+=(libfaiss-dev) ;;
    *) echo "bootstrap.sh: unknown option '$arg'" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "bootstrap.sh: installing missing Debian packages: ${missing[*]}" >&2
if [[ $(id -u) -ne 0 ]]; then
  if command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
    SUDO=sudo
  else
    echo "bootstrap.sh: these packages are missing and I am not root: ${missing[*]}" >&2
    echo "  run as root:  apt-get update && apt-get install -y ${missing[*]}" >&2
    exit 1
  fi
else
  SUDO=
fi
export DEBIAN_FRONTEND=noninteractive
if ! $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/tmp/cgal_bof_apt.log 2>&1; then
  $SUDO apt-get update -qq >>/tmp/cgal_bof_apt.log 2>&1
  if ! $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >>/tmp/cgal_bof_apt.log 2>&1; then
    echo "bootstrap.sh: apt-get failed; see /tmp/cgal_bof_apt.log" >&2
    tail -n 20 /tmp/cgal_bof_apt.log >&2
    exit 1
  fi
fi
echo "bootstrap.sh: done" >&2
