#!/usr/bin/python3
"""The eigensolver against scipy's eigsh, on the same matrices, in one process.

For each mesh (by default a SHREC'10 mesh of 1,002 vertices refined by Loop and sqrt(3)
subdivision to 4,002, 16,002 and 48,002 vertices with build/release/benchmark/bof_refine_mesh),
reads it with cgal_bof.read_mesh (stage 0: unit area), takes the cotangent stiffness S and lumped
mass M from cgal_bof.laplacian, and times, single-threaded, best of --repeat:
  - cgal_bof.solve_eigenproblem(S, M, k) with the library's default solver
    (Block_lanczos_traits), with its block method forced at any size ('block'), and with the
    previous default, Spectra_traits() ('spectra');
  - scipy.sparse.linalg.eigsh(S, k, M, sigma, which='LM') with the library's shift
    sigma = -1e-3 / trace(M) (ARPACK, shift-invert mode, SuperLU);
then prints a table: the times, scipy / ours, the largest relative eigenvalue difference to scipy
(lambda_2..lambda_k), and where the default solver's time went (factorisation, solves,
reorthogonalisation, Rayleigh-Ritz and restarts, the inertia check), from its report.

Usage: benchmark/compare_eigensolvers.py [--mesh FILE] [--refine 0,l1,l2,l2s1] [--k 100] [--repeat 2]
       [--module-dir DIR] [--meshes FILE ...]
Needs python3-scipy and the Python module (scripts/bootstrap.sh --with-python): by default the
release build's (build/release/python, -O3, what the speed tables measure), else the test preset's
(build/test/python, -O2).
"""
import argparse
import glob
import os
import subprocess
import sys
import tempfile
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402
import scipy.sparse.linalg  # noqa: E402

REFINEMENTS = {"0": [], "l1": ["--loop", "1"], "l2": ["--loop", "2"], "l2s1": ["--loop", "2", "--sqrt3", "1"]}


def best_of(repeat, f):
    best, out = float("inf"), None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = f()
        best = min(best, time.perf_counter() - t0)
    return best, out


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(here)
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mesh", default=os.path.join(root, "..", "shared", "data", "shrec10_nonrigid", "meshes", "T0.off"))
    ap.add_argument("--refine", default="0,l1,l2,l2s1", help="refinements of --mesh: " + ", ".join(REFINEMENTS))
    ap.add_argument("--meshes", nargs="*", default=None, help="mesh files to use instead of refining --mesh")
    ap.add_argument("--k", type=int, default=100)
    ap.add_argument("--repeat", type=int, default=2)
    release = os.path.join(root, "build", "release", "python")
    built = glob.glob(os.path.join(release, "cgal_bof*.so"))
    ap.add_argument("--module-dir", default=release if built else os.path.join(root, "build", "test", "python"))
    ap.add_argument("--refiner", default=os.path.join(root, "build", "release", "benchmark", "bof_refine_mesh"))
    args = ap.parse_args()
    sys.path.insert(0, args.module_dir)
    try:
        import cgal_bof
    except ImportError as e:
        sys.exit(f"cannot import cgal_bof from {args.module_dir} ({e}): build it (scripts/bootstrap.sh --with-python, "
                 f"cmake --build build/test --target cgal_bof_python)")
    with tempfile.TemporaryDirectory() as tmp:
        meshes = args.meshes
        if not meshes:
            if not os.path.exists(args.refiner):
                sys.exit(f"{args.refiner} not found: cmake --build build/release --target bof_refine_mesh")
            meshes = []
            for r in args.refine.split(","):
                out = os.path.join(tmp, f"mesh_{r}.off")
                subprocess.run([args.refiner, args.mesh, out] + REFINEMENTS[r], check=True, stdout=subprocess.DEVNULL)
                meshes.append(out)
        rows = []
        for path in meshes:
            V, F, _ = cgal_bof.read_mesh(path)
            S, M = cgal_bof.laplacian(V, F)
            S, M = S.tocsc(), M.tocsc()  # the same matrices for both
            sigma = -1e-3 / M.diagonal().sum()
            k = args.k
            t_auto, (vals, _, rep) = best_of(args.repeat, lambda: cgal_bof.solve_eigenproblem(S, M, k))
            t_block, _ = best_of(args.repeat, lambda: cgal_bof.solve_eigenproblem(S, M, k, solver="block"))
            t_spectra, _ = best_of(args.repeat, lambda: cgal_bof.solve_eigenproblem(S, M, k, solver="spectra"))
            t_scipy, ref = best_of(args.repeat, lambda: scipy.sparse.linalg.eigsh(S, k, M, sigma=sigma, which="LM")[0])
            ref = np.sort(ref)
            rel = float(np.max(np.abs(np.asarray(vals)[1:] - ref[1:]) / np.abs(ref[1:])))
            rows.append((len(V), t_auto, t_block, t_spectra, t_scipy, rel, rep))
            print(f"{len(V)} vertices done", file=sys.stderr)
    print(f"k = {args.k}, one thread, best of {args.repeat}; eigenvalues vs scipy: largest relative difference of lambda_2..lambda_k")
    print()
    print("| vertices | ours (default) | block forced | previous default (Spectra_traits) | scipy `eigsh` | **scipy / ours** | max rel. diff | default: method | factorisation / solves / reorth. / Rayleigh–Ritz / inertia (s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for n, ta, tb, tsp, tsc, rel, rep in rows:
        parts = (f"{rep['factorization_seconds']:.3f} / {rep['solve_seconds']:.3f} / {rep['orthogonalization_seconds']:.3f} / "
                 f"{rep['rayleigh_ritz_seconds']:.3f} / {rep['inertia_seconds']:.3f}")
        method = rep["method"].split(" (")[0]
        print(f"| {n} | {ta:.3f} s | {tb:.3f} s | {tsp:.3f} s | {tsc:.3f} s | **{tsc / ta:.2f}×** | {rel:.1e} | {method}, {rep['operations']} vectors | {parts} |")


if __name__ == "__main__":
    main()
