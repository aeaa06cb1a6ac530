"""Tests of the Python module cgal_bof (run by ctest as python_tests, or: PYTHONPATH=build/test/python pytest python/tests)."""
import math
import os
import pathlib
import tempfile

import numpy as np
import pytest

import cgal_bof

DATA = pathlib.Path(os.environ.get("CGAL_BOF_DATA_DIR", pathlib.Path(__file__).parents[3] / "shared" / "data"))
SUBSET = DATA / "shrec10_subset25"


def icosphere(subdivisions=3):
    """A unit sphere: the icosahedron subdivided, vertices projected (642 vertices for 3)."""
    t = (1 + 5 ** 0.5) / 2
    V = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
         (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    F = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6),
         (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10),
         (8, 6, 7), (9, 8, 1)]
    V = [np.array(v, float) / np.linalg.norm(v) for v in V]
    for _ in range(subdivisions):
        mid = {}

        def middle(a, b):
            key = (min(a, b), max(a, b))
            if key not in mid:
                m = V[a] + V[b]
                V.append(m / np.linalg.norm(m))
                mid[key] = len(V) - 1
            return mid[key]

        G = []
        for a, b, c in F:
            ab, bc, ca = middle(a, b), middle(b, c), middle(c, a)
            G += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        F = G
    return np.array(V), np.array(F, dtype=np.int64)


def read_off(path):
    with open(path) as f:
        words = f.read().split()
    assert words[0] == "OFF"
    n, m = int(words[1]), int(words[2])
    V = np.array(words[4:4 + 3 * n], float).reshape(n, 3)
    F = []
    i = 4 + 3 * n
    for _ in range(m):
        k = int(words[i])
        F.append([int(w) for w in words[i + 1:i + 1 + k]])
        i += 1 + k
    return V, np.array(F, dtype=np.int64)


def test_sphere_eigenvalues_are_l_times_l_plus_one_with_multiplicity_2l_plus_1():
    V, F = icosphere(3)
    evals, evecs, mass = cgal_bof.eigenbasis(V, F, k=16, normalize_area=False)
    assert evals.shape == (16,) and evecs.shape == (len(V), 16) and mass.shape == (len(V),)
    assert abs(evals[0]) < 1e-8
    for l, first in ((1, 1), (2, 4), (3, 9)):
        block = evals[first:first + 2 * l + 1]
        assert np.all(np.abs(block / (l * (l + 1)) - 1) < 0.02), (l, block)
    # zero-copy: views of the library's result, which they keep alive on their own
    assert not evecs.flags["OWNDATA"] and not evals.flags["OWNDATA"] and evecs.flags["F_CONTIGUOUS"]
    del evals
    import gc
    gc.collect()
    evals = cgal_bof.eigenbasis(V, F, k=16, normalize_area=False)[0]
    # M-orthonormal eigenvectors
    gram = evecs.T @ (mass[:, None] * evecs)
    assert np.allclose(gram, np.eye(16), atol=1e-8)
    assert abs(mass.sum() - 4 * math.pi) < 0.05 * 4 * math.pi
    # the library's default: the unit-area problem, eigenvalues times the area
    unit, _, unit_mass = cgal_bof.eigenbasis(V, F, k=16)
    assert abs(unit_mass.sum() - 1) < 1e-12
    assert np.allclose(unit[1:], evals[1:] * mass.sum(), rtol=1e-8)


def test_bad_input_raises_value_error_naming_the_argument():
    V, F = icosphere(1)
    with pytest.raises(ValueError, match="V"):
        cgal_bof.eigenbasis(V[:, :2].copy(), F)
    with pytest.raises(ValueError, match="float64"):
        cgal_bof.eigenbasis(V.astype(np.float32), F)
    with pytest.raises(ValueError, match="integer"):
        cgal_bof.eigenbasis(V, F.astype(float))
    W = V.copy()
    W[3, 1] = np.nan
    with pytest.raises(ValueError, match="vertex 3"):
        cgal_bof.eigenbasis(W, F)
    G = F.copy()
    G[5, 2] = len(V) + 7
    with pytest.raises(ValueError, match="face 5"):
        cgal_bof.prepare(V, G)
    with pytest.raises(ValueError, match="prepare"):  # a face repeated: not a manifold as given
        cgal_bof.eigenbasis(V, np.vstack([F, F[:1]]))
    with pytest.raises(ValueError):
        cgal_bof.eigenbasis(V, F, k=len(V) + 5)
    with pytest.raises(ValueError, match="c1"):
        cgal_bof.elastic_distance(np.zeros((2, 3)), np.zeros((10, 3)))


def test_prepare_repairs_and_scales_to_unit_area():
    V, F = icosphere(2)
    # a duplicated copy of vertex 0 used by one face, and a reversed face
    V2 = np.vstack([V, V[:1]])
    F2 = F.copy()
    F2[0] = [len(V), F[0][1], F[0][2]]
    F2[1] = F2[1][::-1]
    P, Q, report = cgal_bof.prepare(V2, F2)
    assert report["duplicate_points_merged"] == 1
    assert report["polygons_reoriented"] == 1
    assert P.shape == (len(V), 3) and Q.shape == F.shape
    evals, _, mass = cgal_bof.eigenbasis(P, Q, k=4)
    assert abs(mass.sum() - 1) < 1e-6


def circle(T=80, start=0.0, warp=0.0):
    s = np.linspace(0, 1, T, endpoint=False)
    u = 2 * math.pi * (s + warp * np.sin(2 * math.pi * s) / (2 * math.pi) + start)
    return np.stack([np.cos(u), 2 * np.sin(u), 0.3 * np.sin(2 * u)], axis=1)


def test_elastic_distance_is_invariant_and_separates_shapes():
    c = circle()
    R = np.array([[0.36, 0.48, -0.8], [-0.8, 0.6, 0], [0.48, 0.64, 0.6]])
    moved = 3.0 * circle(start=0.3, warp=0.5) @ R.T + np.array([1.0, -2.0, 5.0])
    assert cgal_bof.elastic_distance(c, moved) < 0.02
    square = np.array([[x, y, 0.0] for x, y in [(0, 0), (1, 0), (1, 1), (0, 1)]])
    assert cgal_bof.elastic_distance(c, square) > 0.2


def test_evaluate_gives_one_for_a_perfect_matrix():
    labels = ["a"] * 4 + ["b"] * 4
    D = np.array([[0.0 if i == j else (1.0 if labels[i] == labels[j] else 2.0) for j in range(8)] for i in range(8)])
    s = cgal_bof.evaluate(D, labels)
    assert s["nn"] == 1 and s["ft"] == 1 and s["dcg"] == pytest.approx(1)
    with pytest.raises(ValueError, match="labels"):
        cgal_bof.evaluate(D, labels[:3])


@pytest.mark.skipif(not SUBSET.exists(), reason="shrec10_subset25 not found")
def test_index_round_trip_and_closed_curves_on_real_meshes():
    paths = sorted(str(p) for p in (SUBSET / "meshes").glob("*.off"))[:10]
    encoded = "bof:hks=0:enc=words+fisher:enck=4"  # a curve encoding other than the words
    index = cgal_bof.Index.build(paths, methods=["bof", "shapedna", encoded], threads=2)
    assert len(index) == 10 and index.methods == ["bof", "shapedna", encoded]
    V, F = read_off(paths[3])
    first = index.query(V, F, k=3)
    assert first[0][0] == pathlib.Path(paths[3]).stem and first[0][1] < 1e-6
    by_encoding = index.query(V, F, k=2, method=2)
    assert by_encoding[0][0] == pathlib.Path(paths[3]).stem and by_encoding[0][1] < 1e-4
    with pytest.raises(ValueError, match="enc"):
        cgal_bof.Index.build(paths[:4], methods=["bof:enc=fisher3"], threads=2)
    with tempfile.TemporaryDirectory() as d:
        f = os.path.join(d, "i.bofidx")
        index.save(f)
        back = cgal_bof.Index.load(f)
        assert back.query(V, F, k=3) == first
        assert back.query(V, F, k=3, method=1) == index.query(V, F, k=3, method=1)
        assert back.query(V, F, k=2, method=2) == by_encoding  # its trained quantiser came back
        assert back.target_vertices == 0
        D = back.distance_matrix(method=1)
        assert D.shape == (10, 10) and np.allclose(D, D.T) and np.all(np.diag(D) == 0)
        Db = back.distance_matrix()  # bof: the first answer of model 3 is its nearest other model
        others = [j for j in range(10) if j != 3]
        assert back.names[min(others, key=lambda j: Db[3, j])] == first[1][0]
        assert Db[3, back.names.index(first[1][0])] == pytest.approx(first[1][1], rel=1e-2)  # encoded again: within 1e-4 of the median
        with pytest.raises(ValueError, match="method"):
            back.distance_matrix(method=3)
        with open(f, "r+b") as h:  # a byte flipped in the middle: detected
            h.seek(os.path.getsize(f) // 2)
            b = h.read(1)
            h.seek(-1, 1)
            h.write(bytes([b[0] ^ 0x40]))
        with pytest.raises(ValueError, match="i.bofidx"):
            cgal_bof.Index.load(f)
    curves = cgal_bof.closed_curves(V, F)
    assert len(curves) > 10
    coarse = cgal_bof.closed_curves(V, F, levels=5)
    assert 0 < len(coarse) < len(curves) and max(level for level, _ in coarse) <= 5
    levels = sorted({level for level, _ in curves})
    assert levels[0] >= 1 and levels[-1] <= 25
    for _, c in curves:
        assert c.shape == (100, 3)
        assert abs(np.linalg.norm(np.diff(np.vstack([c, c[:1]]), axis=0), axis=1).sum() - 1) < 1e-6


def test_hks_and_commute_time_on_the_sphere():
    V, F = icosphere(2)
    evals, evecs, mass = cgal_bof.eigenbasis(V, F, k=20)
    hks, times = cgal_bof.heat_kernel_signature(evals, evecs, mass, m=5)
    assert hks.shape == (len(V), 5) and len(times) == 5 and all(a < b for a, b in zip(times, times[1:]))
    # every point of a round sphere is alike: the signature is nearly constant over the vertices
    assert np.all(hks.std(axis=0) < 0.05 * hks.mean(axis=0))
    D = cgal_bof.commute_time(evals, evecs, mass, [0, 5])
    assert D.shape == (len(V), 2) and D[0, 0] == pytest.approx(0, abs=1e-9) and D[5, 1] == pytest.approx(0, abs=1e-9)
    # symmetric, and largest near the antipode of the source
    assert D[5, 0] == pytest.approx(D[0, 1], rel=1e-9)
    far = np.argmax(D[:, 0])
    assert np.dot(V[far], V[0]) < -0.9
    with pytest.raises(ValueError, match="sources"):
        cgal_bof.commute_time(evals, evecs, mass, [len(V)])
    with pytest.raises(ValueError, match="ascending"):
        cgal_bof.heat_kernel_signature(evals[::-1].copy(), evecs, mass)


@pytest.mark.skipif(not SUBSET.exists(), reason="shrec10_subset25 not found")
def test_feature_points_and_mapping_function_of_a_real_mesh():
    V, F = read_off(str(SUBSET / "meshes" / "T16.off"))
    P, Q, _ = cgal_bof.prepare(V, F)
    fp = cgal_bof.feature_points(P, Q)
    assert len(fp) >= 2 and len(set(fp)) == len(fp) and all(0 <= v < len(P) for v in fp)
    f, source = cgal_bof.mapping_function(P, Q)
    assert f.shape == (len(P),) and f.min() >= 0 and f.max() == pytest.approx(1)
    assert f[source] == pytest.approx(1) and all(f[v] == pytest.approx(0, abs=1e-12) for v in fp)


@pytest.mark.skipif(not SUBSET.exists(), reason="shrec10_subset25 not found")
def test_eigenvalues_agree_with_scipy_eigsh_on_the_same_matrices():
    sparse_linalg = pytest.importorskip("scipy.sparse.linalg")
    V, F, _ = cgal_bof.read_mesh(str(SUBSET / "meshes" / "T16.off"))
    S, M = cgal_bof.laplacian(V, F)
    assert S.shape == (len(V), len(V)) and abs(M.diagonal().sum() - 1) < 1e-9  # read_mesh scales to unit area
    ours, _, mass = cgal_bof.eigenbasis(V, F, k=30, normalize_area=False)
    assert np.allclose(mass, M.diagonal(), rtol=1e-12)
    theirs = np.sort(sparse_linalg.eigsh(S.tocsc(), k=30, M=M.tocsc(), sigma=-1e-3, which="LM", tol=1e-12)[0])
    assert abs(ours[0]) < 1e-8 and abs(theirs[0]) < 1e-8
    assert np.allclose(ours[1:], theirs[1:], rtol=1e-8, atol=0), np.max(np.abs(ours[1:] / theirs[1:] - 1))
    # The solver on the matrices themselves, each method: the same eigenvalues, M-orthonormal vectors.
    for solver in ("auto", "block", "spectra"):
        vals, vecs, report = cgal_bof.solve_eigenproblem(S, M, 30, solver=solver)
        assert np.allclose(vals[1:], theirs[1:], rtol=1e-8, atol=0), solver
        assert np.abs(vecs.T @ (M @ vecs) - np.eye(30)).max() < 1e-10, solver
        assert report["total_seconds"] > 0 and report["operations"] > 0, report
        # auto: single-vector below 2,000 vertices and 80 pairs
        assert ("block" in report["method"]) == (solver == "block"), report["method"]
        # The block method certifies its pairs: as many eigenvalues below the threshold as scipy finds there.
        if solver == "block":
            assert report["inertia_count"] == np.sum(theirs < report["inertia_threshold"]) == 30, report
    _, _, _, report = cgal_bof.eigenbasis(V, F, k=30, return_report=True)
    assert "Spectra" in report["method"] and report["inertia_count"] == -1
    _, _, _, report = cgal_bof.eigenbasis(V, F, k=100, return_report=True)
    assert report["method"] == "block Lanczos" and report["inertia_count"] == 100, report
    with pytest.raises(ValueError, match="solver"):
        cgal_bof.solve_eigenproblem(S, M, 30, solver="lobpcg")


@pytest.mark.skipif(not SUBSET.exists(), reason="shrec10_subset25 not found")
def test_an_index_of_arrays_equals_an_index_of_the_same_files():
    paths = sorted((SUBSET / "meshes").glob("*.off"))[:6]
    from_files = cgal_bof.Index.build([str(p) for p in paths], methods=["hks-bof", "shapedna"], labels=None)
    arrays = [cgal_bof.read_mesh(str(p))[:2] for p in paths]
    from_arrays = cgal_bof.Index.build(arrays, methods=["hks-bof", "shapedna"], names=[p.stem for p in paths],
                                       labels=["c%d" % (i // 2) for i in range(6)])
    assert from_arrays.labels == ["c0", "c0", "c1", "c1", "c2", "c2"] and from_files.labels == [""] * 6
    V, F = arrays[2]
    for method in (0, 1):
        assert from_arrays.query(V, F, k=6, method=method) == from_files.query(V, F, k=6, method=method)
    # add: a model never trained on, then found first by itself; its name only once
    V5, F5 = cgal_bof.read_mesh(str(sorted((SUBSET / "meshes").glob("*.off"))[7]))[:2]
    from_arrays.add((V5, F5), name="added", label="x")
    assert len(from_arrays) == 7 and from_arrays.names[-1] == "added" and from_arrays.labels[-1] == "x"
    assert from_arrays.query(V5, F5, k=1)[0][0] == "added"
    with pytest.raises(ValueError, match="already"):
        from_arrays.add((V5, F5), name="added")
    unnamed = cgal_bof.Index.build(arrays[:3], methods=["shapedna"])
    assert [name for name, _ in unnamed.query(V, F, k=1)] == ["model 2"]
    with pytest.raises(ValueError, match="entry 1"):
        cgal_bof.Index.build([str(paths[0]), 42], methods=["shapedna"])
