#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Side-by-side peer: scikit-learn's SpectralClustering on the very same W as MotionCuts.

    tests/benchmarks/sklearn_peer.py MOTIONCUTS_CLI CLIP.amc [--sigma S | --sigma-seconds S] --k K
                                     [--working-fps F] [--features NAME] [--repeats R]

Times whole `motioncuts-cli segment` processes (reading the file included) and scikit-learn's
fit alone on W exported by the same run (--export-graph), in turn (ours, theirs, ours, ...) so
that a drifting machine moves both; reports each median, the median of the pair-by-pair
ratios with its range, and the Ncut value of each answer on W. Three MotionCuts runs:
  default   the user's answer: exact Ncut, then the cuts refined on the half-window graph
            (the refined cuts are not a cut of W alone; their Ncut on W is reported);
  exact     --no-refine: the exact Ncut of W, the same problem scikit-learn relaxes;
  spectral  --method spectral --no-refine: the paper's relaxation, like for like.
Skips (exit 0, a message) when scikit-learn is not installed: `apt-get install python3-sklearn`.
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


def time_process(command):
    t0 = time.perf_counter()
    subprocess.run(command, check=True, capture_output=True)
    return time.perf_counter() - t0


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("cli")
    parser.add_argument("clip")
    parser.add_argument("--sigma", type=float, default=None, help="sigma in working frames (default: MotionCuts' default)")
    parser.add_argument("--sigma-seconds", type=float, default=None, help="sigma in seconds (wins over --sigma)")
    parser.add_argument("--k", type=int, default=7)
    parser.add_argument("--working-fps", type=float, default=30)
    parser.add_argument("--features", default=None, help="MotionCuts feature set (default: its default)")
    parser.add_argument("--repeats", type=int, default=11)
    a = parser.parse_args()
    variants = {"default": [], "exact": ["--no-refine"], "spectral": ["--method", "spectral", "--no-refine"]}
    with tempfile.TemporaryDirectory() as tmp:
        out, graph = os.path.join(tmp, "cuts.json"), os.path.join(tmp, "W.bin")
        base = [a.cli, "segment", a.clip, "--k", str(a.k), "--working-fps", str(a.working_fps), "--out", out, "--force"]
        if a.sigma_seconds is not None:
            base += ["--sigma-seconds", str(a.sigma_seconds)]
        elif a.sigma is not None:
            base += ["--sigma", str(a.sigma)]
        if a.features:
            base += ["--features", a.features]
        subprocess.run(base + ["--no-refine", "--export-graph", graph], check=True, capture_output=True)
        W = read_graph(graph)
        ncuts = {}
        for name, extra in variants.items():
            subprocess.run(base + extra, check=True, capture_output=True)  # warm-up, and its answer
            with open(out) as f:
                ncuts[name] = json.load(f)["ncut"]
        times = {name: [] for name in variants}
        theirs, labels = [], None
        for _ in range(a.repeats):
            for name, extra in variants.items():
                times[name].append(time_process(base + extra))
            model = SpectralClustering(n_clusters=a.k, affinity="precomputed", assign_labels="discretize", random_state=0)
            t0 = time.perf_counter()
            labels = model.fit(W).labels_
            theirs.append(time.perf_counter() - t0)
    theirs_ms = statistics.median(theirs) * 1e3
    print(f"N = {W.shape[0]} working frames, K = {a.k}, sigma = {a.sigma_seconds or a.sigma or 'default'}"
          f"{' s' if a.sigma_seconds else ''}, features {a.features or 'default'}; medians of {a.repeats}, in turn")
    for name in variants:
        ours_ms = statistics.median(times[name]) * 1e3
        ratios = sorted(t / o for t, o in zip(theirs, times[name]))
        print(f"motioncuts-cli segment, {name:8s} (whole process): {ours_ms:8.1f} ms   Ncut {ncuts[name]:.4f}   "
              f"scikit-learn / this: {statistics.median(ratios):6.1f}x (pairs {ratios[0]:.1f}-{ratios[-1]:.1f})")
    print(f"scikit-learn SpectralClustering.fit only:      {theirs_ms:8.1f} ms   Ncut {ncut(W, labels):.4f}")


if __name__ == "__main__":
    main()
