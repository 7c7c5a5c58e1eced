#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Side-by-side peer: scikit-learn's SpectralClustering on the very same W as MotionCuts.

    tests/benchmarks/sklearn_peer.py MOTIONCUTS_CLI CLIP.amc --sigma S --k K [--working-fps F]
                                     [--features NAME] [--repeats R]

Times the whole `motioncuts-cli segment` process (reading the file included) and
scikit-learn's fit alone on W exported by that same run (--export-graph), reports both
medians, their ratio, and the Ncut value of each answer. MotionCuts runs with --no-refine:
both sides then solve the normalized cut of that one W (refinement re-places the cuts on a
second, per-frame graph, so its answer is not a cut of W alone). Skips (exit 0, a message) when
scikit-learn is not installed: `apt-get install python3-sklearn`.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

try:
    import numpy as np
    import scipy.sparse as sp
    from sklearn.cluster import SpectralClustering
except ImportError as error:  # pragma: no cover - depends on the machine
    print(f"SKIP: scikit-learn peer not available ({error}); apt-get install python3-sklearn")
    sys.exit(0)


def read_graph(path):
    with open(path, "rb") as f:
        n, band = np.frombuffer(f.read(8), dtype="<i4")
        upper = np.frombuffer(f.read(), dtype="<f4").reshape(n, band + 1)
    rows, cols, vals = [], [], []
    for o in range(band + 1):
        i = np.arange(0, n - o)
        v = upper[i, o]
        keep = v != 0
        rows.append(i[keep]); cols.append(i[keep] + o); vals.append(v[keep])
    r, c, v = np.concatenate(rows), np.concatenate(cols), np.concatenate(vals).astype(np.float64)
    upper_m = sp.csr_matrix((v, (r, c)), shape=(n, n))
    return (upper_m + sp.triu(upper_m, 1).T).tocsr()


def ncut(W, labels):
    degrees = np.asarray(W.sum(axis=1)).ravel()
    total = 0.0
    for label in np.unique(labels):
        inside = labels == label
        vol = degrees[inside].sum()
        assoc = W[inside][:, inside].sum()
        total += (vol - assoc) / vol if vol > 0 else 0.0
    return total


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("cli")
    parser.add_argument("clip")
    parser.add_argument("--sigma", type=float, default=150)
    parser.add_argument("--k", type=int, default=7)
    parser.add_argument("--working-fps", type=float, default=30)
    parser.add_argument("--features", default=None, help="MotionCuts feature set (default: its default)")
    parser.add_argument("--repeats", type=int, default=5)
    a = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        out, graph = os.path.join(tmp, "cuts.json"), os.path.join(tmp, "W.bin")
        base = [a.cli, "segment", a.clip, "--sigma", str(a.sigma), "--k", str(a.k),
                "--working-fps", str(a.working_fps), "--no-refine", "--out", out, "--force"]
        if a.features:
            base += ["--features", a.features]
        subprocess.run(base + ["--export-graph", graph], check=True, capture_output=True)
        ours = []
        for _ in range(a.repeats):
            t0 = time.perf_counter()
            subprocess.run(base, check=True, capture_output=True)
            ours.append(time.perf_counter() - t0)
        with open(out) as f:
            our_ncut = json.load(f)["ncut"]
        W = read_graph(graph)
        theirs, labels = [], None
        for _ in range(a.repeats):
            model = SpectralClustering(n_clusters=a.k, affinity="precomputed", assign_labels="discretize", random_state=0)
            t0 = time.perf_counter()
            labels = model.fit(W).labels_
            theirs.append(time.perf_counter() - t0)
    ours_ms, theirs_ms = statistics.median(ours) * 1e3, statistics.median(theirs) * 1e3
    print(f"N = {W.shape[0]} working frames, K = {a.k}, sigma = {a.sigma}, features {a.features or 'default'}")
    print(f"motioncuts-cli segment (whole process): {ours_ms:9.1f} ms   Ncut {our_ncut:.4f}")
    print(f"sklearn SpectralClustering.fit only:    {theirs_ms:9.1f} ms   Ncut {ncut(W, labels):.4f}")
    print(f"ratio: {theirs_ms / ours_ms:.1f}x (medians of {a.repeats})")


if __name__ == "__main__":
    main()
