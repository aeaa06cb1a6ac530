#!/usr/bin/env python3
"""Curve encodings studied outside C++, on the curves exported by export_curve_features.

The candidates of the curve-encoding ablation (README, "What the curves carry") that the library
does not implement were measured with this script; those it does implement (VLAD, Fisher vectors,
words + either: `enc=` of `Bof_configuration`) were measured by bof_benchmark, and this script's
versions of them agree with bof_benchmark within 0.002 FT (the words), 0.011 (words + VLAD or
Fisher) and 0.045 (VLAD or Fisher alone): its k-means has fewer restarts and other seeds.
Every distance is L1 between fixed-length vectors (what an index can hold); the scores are PSB's
(query excluded, DCG), computed here.

    build/release/benchmark/export_curve_features ../shared/data/shrec10_nonrigid OUT/nonrigid
    benchmark/curve_encoding_study.py OUT/nonrigid [OUT/mcgill ...]

Columns of curves.f32 (see export_curve_features.cpp): model, level, loop, level value, relative
length, distance to the mean, 3T tangent coordinates, centroid (3), T positions (x, y, z).
"""
import sys
import numpy as np
from scipy.spatial.distance import cdist


def load(folder):
    rows, cols, T = map(int, open(folder + '/shape.txt').read().split())
    X = np.fromfile(folder + '/curves.f32', dtype=np.float32).reshape(rows, cols)
    classes = [line.rstrip('\n').split('\t')[2] for line in open(folder + '/models.tsv')]
    names = sorted(set(classes))
    return X, T, np.array([names.index(c) for c in classes])


def psb(D, y):
    """NN, FT, ST, DCG with the query left out (psbTable's convention)."""
    n = len(y)
    disc = np.concatenate([[1.0], 1 / np.log2(np.arange(2, n))])
    s = np.zeros(4)
    for i in range(n):
        d = D[i].copy()
        d[i] = np.inf
        rel = (y[np.argsort(d, kind='stable')[:n - 1]] == y[i]).astype(float)
        C = int(rel.sum())
        s += [rel[0], rel[:C].sum() / C, rel[:2 * C].sum() / C, (rel * disc).sum() / disc[:C].sum()]
    return s / n


def l1(H):
    return cdist(H, H, 'cityblock')


def fuse(*Ds):
    """Late fusion by medians: sum of D / median(off-diagonal D)."""
    iu = np.triu_indices(len(Ds[0]), 1)
    return sum(D / np.median(D[iu]) for D in Ds)


def kmeans(X, K, restarts=2, iterations=50, seed=0):
    rng = np.random.default_rng(seed)
    x2 = (X * X).sum(1)
    best = None
    for _ in range(restarts):
        C = [X[rng.integers(len(X))]]
        d = ((X - C[0]) ** 2).sum(1)
        for _ in range(1, K):  # k-means++
            i = rng.choice(len(X), p=d / d.sum())
            C.append(X[i])
            d = np.minimum(d, ((X - X[i]) ** 2).sum(1))
        C = np.array(C)
        for _ in range(iterations):
            lab = (x2[:, None] - 2 * X @ C.T + (C * C).sum(1)).argmin(1)
            Cn = np.array([X[lab == k].mean(0) if (lab == k).any() else C[k] for k in range(K)])
            if np.allclose(Cn, C):
                break
            C = Cn
        D = x2[:, None] - 2 * X @ C.T + (C * C).sum(1)
        lab = D.argmin(1)
        inertia = D[np.arange(len(X)), lab].sum()
        if best is None or inertia < best[0]:
            best = (inertia, C, lab)
    return best[1], best[2]


def soft_votes(F, C):
    D2 = np.maximum(0, (F * F).sum(1)[:, None] - 2 * F @ C.T + (C * C).sum(1))
    bw = np.median(np.sqrt(D2.min(1)))
    W = np.exp(-(D2 - D2.min(1, keepdims=True)) / (2 * bw * bw))
    return W / W.sum(1, keepdims=True)


def power_l2(H):
    H = np.sign(H) * np.sqrt(np.abs(H))
    return H / np.maximum(np.linalg.norm(H, axis=1, keepdims=True), 1e-12)


class Curves:
    def __init__(self, folder, pca=30, size_weight=0.35):
        X, T, self.y = load(folder)
        self.n = len(self.y)
        self.model = X[:, 0].astype(int)
        self.level = X[:, 1].astype(int)
        self.rel = X[:, 4].astype(float)
        V = X[:, 6:6 + 3 * T].astype(float)
        self.pos = X[:, 9 + 3 * T:].astype(float).reshape(len(X), T, 3)
        _, _, Wt = np.linalg.svd(V - V.mean(0), full_matrices=False)
        self.P = (V - V.mean(0)) @ Wt[:pca].T  # the PCA coordinates of the words
        sigma = np.sqrt((self.P ** 2).sum(1).mean())
        ls = np.log(np.maximum(self.rel, 1e-12))
        self.logsize = (ls - ls.mean()) / ls.std()
        self.F = np.hstack([self.P, size_weight * sigma * self.logsize[:, None]])  # bof's word space

    def pool(self, per_curve, bands=None, B=1):
        """Sum of per-curve rows per model (and level band: bands[i] in 0..B-1)."""
        bands = np.zeros(len(per_curve), int) if bands is None else bands
        D = per_curve.shape[1]
        H = np.zeros((self.n * B, D))
        np.add.at(H, self.model * B + bands, per_curve)
        return H.reshape(self.n, B * D)

    def band(self, B):
        return ((self.level - 1) * B) // 25

    def parents(self):
        """For each curve, the curve of the previous level (same model) nearest to it (minimum
        distance between their samples): an approximation of the Reeb-graph edge, -1 at level 1."""
        par = -np.ones(len(self.level), int)
        for m in range(self.n):
            idx = np.where(self.model == m)[0]
            for l in np.unique(self.level[idx])[1:]:
                cur, prev = idx[self.level[idx] == l], idx[self.level[idx] == l - 1]
                for c in cur:
                    if len(prev):
                        par[c] = min(prev, key=lambda p: np.min(((self.pos[c][:, None] - self.pos[p][None, ::4]) ** 2).sum(-1)))
        return par


def gmm_fisher(c, X, K, iterations=30):
    C, lab = kmeans(X, K, restarts=1)
    w = np.bincount(lab, minlength=K) / len(X)
    var = np.array([X[lab == k].var(0) + 1e-6 for k in range(K)])
    floor = 1e-3 * X.var(0).mean()
    mu = C
    for _ in range(iterations):
        ll = -0.5 * (((X[:, None] - mu[None]) ** 2) / var[None]).sum(-1) - 0.5 * np.log(var).sum(1) + np.log(w)
        g = np.exp(ll - ll.max(1, keepdims=True))
        g /= g.sum(1, keepdims=True)
        Nk = g.sum(0) + 1e-9
        w, mu = Nk / len(X), (g.T @ X) / Nk[:, None]
        var = np.maximum((g.T @ (X * X)) / Nk[:, None] - mu * mu, floor)
    U = (X[:, None] - mu[None]) / np.sqrt(var)[None]
    A = (g[:, :, None] * U / np.sqrt(w)[None, :, None]).reshape(len(X), -1)
    B = (g[:, :, None] * (U * U - 1) / np.sqrt(2 * w)[None, :, None]).reshape(len(X), -1)
    return power_l2(c.pool(np.hstack([A, B])))


def study(folder):
    c = Curves(folder)
    out = []

    def report(name, D):
        s = psb(D, c.y)
        out.append((name, s))
        print('%-62s %s' % (name, ' / '.join('%.3f' % v for v in s)), flush=True)

    C, lab = kmeans(c.F, 32)
    W = soft_votes(c.F, C)
    words = c.pool(W, c.level - 1, 25)
    Dw = l1(words)
    report('words, soft, 25 bands, K = 32 (bof:hks=0)', Dw)
    report('counts of curves per level only', l1(c.pool(np.ones((len(W), 1)), c.level - 1, 25)))
    # per-band vocabularies: one k-means per group of 5 levels, votes per level
    H = np.zeros((c.n, 25 * 16))
    grp = c.band(5)
    for g in range(5):
        m = grp == g
        Cg, _ = kmeans(c.F[m], 16, seed=g)
        per = np.zeros((m.sum(), 25 * 16))
        for i, (lv, wv) in enumerate(zip(c.level[m] - 1, soft_votes(c.F[m], Cg))):
            per[i, lv * 16:(lv + 1) * 16] = wv
        np.add.at(H, c.model[m], per)
    report('per-band vocabularies (5 groups of 5 levels, K = 16 each)', l1(H))
    # spatial pyramid over the level bands
    report('spatial pyramid: words at 1 + 5 + 25 bands', l1(np.hstack([c.pool(W, c.band(B), B) for B in (1, 5, 25)])))
    # position along the mapping function as a soft level: Gaussian over the 25 bands, sigma 1 level
    G = np.exp(-((c.level - 1)[:, None] - np.arange(25)[None]) ** 2 / 2.0)
    G /= G.sum(1, keepdims=True)
    report('soft level position (Gaussian, 1 level) x words', l1(c.pool((G[:, :, None] * W[:, None, :]).reshape(len(W), -1))))
    report('cumulative words along the levels (1-D EMD per word)', l1(np.cumsum(words.reshape(c.n, 25, 32), 1).reshape(c.n, -1)))
    # VLAD and Fisher vectors (no counts), then stacked with the words by medians
    Cv, labv = kmeans(c.F, 16)
    R = np.zeros((len(c.F), 16 * c.F.shape[1]))
    for k in range(16):
        R[labv == k, k * c.F.shape[1]:(k + 1) * c.F.shape[1]] = c.F[labv == k] - Cv[k]
    Dv = l1(power_l2(c.pool(R)))
    report('VLAD, K = 16, power + L2 (enc=vlad)', Dv)
    report('words + VLAD, stacked by medians (enc=words+vlad)', fuse(Dw, Dv))
    Df = l1(gmm_fisher(c, c.F, 16))
    report('Fisher vectors, K = 16, power + L2 (enc=fisher)', Df)
    report('words + Fisher vectors, stacked by medians (enc=words+fisher)', fuse(Dw, Df))
    # pairs of curves of neighbouring levels: each curve's word space extended by the log sizes of
    # its parent, grandparent and great-grandparent (approximate Reeb-graph edges)
    par = c.parents()
    anc = [np.arange(len(par))]
    for _ in range(3):
        a = anc[-1]
        anc.append(np.where(par[a] >= 0, par[a], a))
    ls = np.log(np.maximum(c.rel, 1e-9))
    chain = np.stack([ls[a] for a in anc[1:]], 1)
    chain = (chain - chain.mean(0)) / chain.std(0)
    sigma = np.sqrt((c.P ** 2).sum(1).mean())
    Fc = np.hstack([c.F, 0.35 * sigma * chain])
    Cc, _ = kmeans(Fc, 32)
    report('pairs of neighbouring levels: words of (curve, sizes of 3 ancestors)', l1(c.pool(soft_votes(Fc, Cc), c.level - 1, 25)))
    # branches of the approximate Reeb graph: runs of single-child curves
    children = [[] for _ in par]
    for i, p in enumerate(par):
        if p >= 0:
            children[p].append(i)
    feats, owner = [], []
    for s in range(len(par)):
        if par[s] >= 0 and len(children[par[s]]) == 1:
            continue
        run = [s]
        while len(children[run[-1]]) == 1:
            run.append(children[run[-1]][0])
        L = ls[run]
        slope = np.polyfit(np.arange(len(L)), L, 1)[0] if len(L) > 1 else 0.0
        feats.append([c.level[s], len(run), L.mean(), L.max(), L.min(), slope, len(children[run[-1]]), np.log(c.rel[run].sum())])
        owner.append(c.model[s])
    Fb = np.array(feats)
    Fb = (Fb - Fb.mean(0)) / np.maximum(Fb.std(0), 1e-9)
    Cb, _ = kmeans(Fb, 32)
    Hb = np.zeros((c.n, 32))
    np.add.at(Hb, np.array(owner), soft_votes(Fb, Cb))
    report('bag of Reeb-graph branches (level, length, sizes; K = 32)', l1(Hb))
    report('words + bag of branches, by medians', fuse(Dw, l1(Hb)))
    return out


if __name__ == '__main__':
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for folder in sys.argv[1:]:
        print('# %s (PSB NN / FT / ST / DCG)' % folder)
        study(folder)
