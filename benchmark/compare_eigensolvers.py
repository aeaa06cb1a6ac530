#!/usr/bin/python3
"""Compare CGAL_bof's eigensolver with scipy's eigsh and with the SparseLU setup of libigl, on the
same matrices, in one run.

For each problem (a jittered torus grid of about 10k and 50k vertices by default), runs
build/release/benchmark/export_laplacian (which writes S and M in Matrix Market format and times
our Spectra_traits solver and Spectra's stock SparseLU shift-invert operator), then
scipy.sparse.linalg.eigsh(S, k, M, sigma=-0.01) on the same matrices, and prints a table of wall
times, the ratios, and the largest relative eigenvalue difference (lambda_2..lambda_k).

Usage: benchmark/compare_eigensolvers.py [--sizes 100,224] [--ks 100,200] [--repeat 1]
       (sizes are torus grid sides: N x N vertices). Needs python3-scipy (scripts/bootstrap.sh --with-python).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402
import scipy.io  # noqa: E402
import scipy.sparse.linalg  # noqa: E402


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(here)
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", default="100,224", help="torus grid sides (N x N vertices)")
    ap.add_argument("--ks", default="100,200", help="numbers of eigenpairs")
    ap.add_argument("--exe", default=os.path.join(root, "build", "release", "benchmark", "export_laplacian"))
    ap.add_argument("--no-sparselu", action="store_true", help="skip the SparseLU setup (slow at k=200)")
    args = ap.parse_args()
    if not os.path.exists(args.exe):
        sys.exit(f"{args.exe} not found: build the release preset first (cmake --preset release && "
                 f"cmake --build --preset release --target export_laplacian)")
    rows = []
    for n in [int(s) for s in args.sizes.split(",")]:
        for k in [int(s) for s in args.ks.split(",")]:
            with tempfile.TemporaryDirectory() as d:
                cmd = [args.exe, d, "--torus", str(n), "--k", str(k)]
                if args.no_sparselu:
                    cmd.append("--no-sparselu")
                subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
                ours = json.load(open(os.path.join(d, "ours.json")))
                S = scipy.io.mmread(os.path.join(d, "S.mtx")).tocsc()
                M = scipy.io.mmread(os.path.join(d, "M.mtx")).tocsc()
                t0 = time.perf_counter()
                vals = scipy.sparse.linalg.eigsh(S, k, M, sigma=-0.01, which="LM", return_eigenvectors=True)[0]
                t_scipy = time.perf_counter() - t0
            vals = np.sort(vals)
            mine = np.array(ours["ours"])
            rel = np.max(np.abs(mine[1:] - vals[1:]) / np.abs(vals[1:]))
            lu = ours["sparselu_seconds"]
            rel_lu = float("nan")
            if ours["sparselu"]:
                luv = np.sort(np.array(ours["sparselu"]))
                rel_lu = np.max(np.abs(mine[1:] - luv[1:]) / np.abs(luv[1:]))
            rows.append((ours["n"], k, ours["ours_seconds"], t_scipy, lu, rel, rel_lu))
    print("| n | k | ours (s) | scipy eigsh (s) | SparseLU setup (s) | scipy / ours | SparseLU / ours | max rel. diff vs scipy | vs SparseLU |")
    print("|---|---|---|---|---|---|---|---|---|")
    for n, k, to, ts, tl, rel, rel_lu in rows:
        lu_txt = f"{tl:.2f}" if tl > 0 else "—"
        ratio_lu = f"{tl / to:.2f}x" if tl > 0 else "—"
        print(f"| {n} | {k} | {to:.2f} | {ts:.2f} | {lu_txt} | {ts / to:.2f}x | {ratio_lu} | {rel:.1e} | {rel_lu:.1e} |")


if __name__ == "__main__":
    main()
