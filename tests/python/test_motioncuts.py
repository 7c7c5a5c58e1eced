# SPDX-License-Identifier: MIT
"""The motioncuts module: loading, segmentation (equal to motioncuts-cli), features, the graph
W, evaluation, errors and the GIL."""
import json
import math
import subprocess
import threading
import time

import numpy as np
import pytest
import scipy.sparse as sp

import motioncuts

# What `motioncuts-cli segment 86_01.amc --out x.json` gives today (sigma 5 s, K 7). The tests
# compare with the CLI run in the same test; this list only makes a failure message readable.
KNOWN_86_01_CUTS = [565, 1145, 1957, 2505, 3293, 4109]


# ---------------------------------------------------------------------------------------
# Loading


def test_demo_clip_loads(demo_path):
    clip = motioncuts.load(demo_path)
    assert clip.format == "amc"
    assert clip.fps == 120.0
    assert clip.first_frame == 1
    assert clip.frames == len(clip) == 4320  # data/demo_groundtruth.csv ends at 4320
    assert clip.last_frame == 4320
    assert clip.duration == pytest.approx(36.0)
    assert clip.skeleton_path.endswith("demo.asf")
    assert clip.path == str(demo_path)
    assert clip.joint_names[0] == "root"
    assert "lfemur" in clip.joint_names and "head" in clip.joint_names
    assert len(clip.joint_parents) == len(clip.joint_names) and clip.joint_parents[0] == -1
    assert list(clip.frame_numbers()[[0, -1]]) == [1, 4320]
    assert "demo.amc" in repr(clip)


def test_positions_are_metres_y_up(demo_path):
    clip = motioncuts.load(demo_path)
    p = clip.positions()
    assert p.shape == (clip.frames, len(clip.joint_names), 3)
    assert p.dtype == np.float64 and p.flags.c_contiguous
    assert np.isfinite(p).all()
    head = clip.joint_names.index("head")
    foot = clip.joint_names.index("lfoot")
    # A standing adult: the head about 1.5-1.9 m above the feet, along Y.
    height = np.median(p[:, head, 1] - p[:, foot, 1])
    assert 1.2 < height < 2.0
    # The array owns its data: it outlives the clip.
    del clip
    assert np.isfinite(p.sum())


def test_bvh_units_and_up(source_dir):
    bvh = source_dir / "tests" / "data" / "bvh"
    cm = motioncuts.load(bvh / "figure_cm.bvh")
    assert cm.format == "bvh" and cm.skeleton_path is None
    metres = motioncuts.load(bvh / "figure_cm.bvh", units="m")  # the file read as metres: 100x larger
    np.testing.assert_allclose(metres.positions(), 100.0 * cm.positions(), rtol=1e-9, atol=1e-9)
    z_up = motioncuts.load(bvh / "figure_z_up_cm.bvh").positions()
    extent = z_up.max(axis=1) - z_up.min(axis=1)  # per frame, per axis
    assert np.median(extent[:, 1]) > 2 * np.median(extent[:, 2])  # turned to Y up
    with pytest.raises(ValueError, match="units must be"):
        motioncuts.load(bvh / "figure_cm.bvh", units="furlong")
    with pytest.raises(ValueError, match="up must be"):
        motioncuts.load(bvh / "figure_cm.bvh", up="x")


def test_real_clip_loads(clip_86_01):
    assert clip_86_01.frames == 4579
    assert clip_86_01.fps == 120.0
    assert clip_86_01.skeleton_path.endswith("86.asf")
    assert clip_86_01.positions().shape == (4579, len(clip_86_01.joint_names), 3)


# ---------------------------------------------------------------------------------------
# Errors


def test_missing_file_names_the_path(tmp_path):
    missing = tmp_path / "no_such_clip.amc"
    with pytest.raises(FileNotFoundError) as error:
        motioncuts.load(missing)
    assert str(missing) in str(error.value)
    assert error.value.filename == str(missing)
    with pytest.raises(FileNotFoundError, match="nope.asf"):
        motioncuts.load(_demo_like(tmp_path), asf=tmp_path / "nope.asf")


def _demo_like(tmp_path):
    path = tmp_path / "clip.amc"
    path.write_text(":FULLY-SPECIFIED\n:DEGREES\n")
    return path


def test_amc_without_asf_asks_for_the_keyword(tmp_path):
    with pytest.raises(motioncuts.ParseError, match=r"pass asf=$"):
        motioncuts.load(_demo_like(tmp_path))


def _broken_cases():
    import conftest
    table = conftest.SOURCE_DIR / "tests" / "data" / "broken" / "EXPECTED.tsv"
    for line in table.read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        name, expected_line, substring = line.split("\t")
        if name.endswith(".mclib"):
            continue  # library files: the CLI's and the editor's (broken_file_corpus_test), not the module's
        yield pytest.param(name, int(expected_line), substring, id=name)


@pytest.mark.parametrize("name,expected_line,substring", list(_broken_cases()))
def test_broken_file_raises_parse_error_with_location(source_dir, name, expected_line, substring):
    data = source_dir / "tests" / "data"
    path = data / "broken" / name
    with pytest.raises(motioncuts.ParseError) as error:
        if name.startswith("gt_"):
            motioncuts.evaluate([], path)
        elif name.endswith(".asf"):
            motioncuts.load(data / "amc" / "minimal.amc", asf=path)
        elif name.endswith(".bvh"):
            motioncuts.load(path)
        else:
            motioncuts.load(path, asf=data / "asf" / "minimal.asf")
    e = error.value
    assert isinstance(e, ValueError)
    assert substring in str(e)
    assert e.path == str(path)
    assert e.line == expected_line
    location = f"{path}:{expected_line}" if expected_line else f"{path}: "
    assert str(e).startswith(location)
    assert e.message in str(e)


def test_bad_arguments_are_value_errors(demo_path):
    clip = motioncuts.load(demo_path)
    with pytest.raises(ValueError, match="not both"):
        motioncuts.segment(clip, sigma_seconds=5, sigma_frames=150)
    with pytest.raises(ValueError, match="unknown method 'ncut'; expected one of spectral, exact"):
        motioncuts.segment(clip, method="ncut")
    with pytest.raises(ValueError, match="unknown features"):
        motioncuts.features(clip, features="colour")
    with pytest.raises(ValueError, match="K must be at least 1"):  # the engine's own message
        motioncuts.segment(clip, k=0)
    with pytest.raises(ValueError, match="do not fit"):
        motioncuts.segment(clip, k=100, min_segment_seconds=1.0)
    with pytest.raises(ValueError, match="sigma_seconds must be a positive"):
        motioncuts.graph(clip, sigma_seconds=-1)
    with pytest.raises(ValueError, match="format must be"):
        motioncuts.graph(clip, format="dense")
    with pytest.raises(TypeError):
        motioncuts.segment(clip, 5.0)  # keywords only


# ---------------------------------------------------------------------------------------
# Segmentation equals the command line


def _run_cli(cli, clip_path, out_dir, *extra):
    out = out_dir / "cuts.json"
    graph = out_dir / "graph.bin"
    subprocess.run([str(cli), "segment", str(clip_path), "--out", str(out), "--export-graph", str(graph), *extra],
                   check=True, capture_output=True, text=True)
    with open(graph, "rb") as f:
        n, band = np.frombuffer(f.read(8), dtype="<i4")
        upper = np.frombuffer(f.read(), dtype="<f4").reshape(n, band + 1)
    return json.loads(out.read_text()), upper


@pytest.fixture(scope="module")
def cli_86_01(cli, cmu_86_01, tmp_path_factory):
    return _run_cli(cli, cmu_86_01, tmp_path_factory.mktemp("cli"), "--sigma-seconds", "5")


def test_segment_86_01_equals_the_cli(clip_86_01, cli_86_01, tmp_path):
    result = motioncuts.segment(clip_86_01, sigma_seconds=5.0, k=7)
    report, _ = cli_86_01
    cli_cuts = [s["start_frame"] for s in report["segments"][1:]]
    assert result.cuts == cli_cuts, f"module {result.cuts}, CLI {cli_cuts} (known: {KNOWN_86_01_CUTS})"
    assert len(result.cuts) == 6 and len(result.labels) == 7
    assert result.k == 7 and result.sigma_frames == 150.0 and result.sigma_seconds == 5.0
    assert result.method == "exact" and result.features == "windowed" and result.status == "ok"
    assert 0.0 < result.ncut < 7.0 and math.isfinite(result.ncut)
    assert [s[0] for s in result.segments] == [1] + result.cuts
    assert result.segments[-1][1] == clip_86_01.last_frame
    d = result.to_dict()
    assert d["cuts"] == result.cuts and d["ncut"] == result.ncut and d["sigma_frames"] == 150.0
    # The cut list written from Python holds the CLI's segments.
    result.save(tmp_path / "mine.json")
    assert json.loads((tmp_path / "mine.json").read_text())["segments"] == report["segments"]
    with pytest.raises(RuntimeError):
        result.save(tmp_path / "mine.json")  # never overwrites unless asked
    result.save(tmp_path / "mine.json", overwrite=True)
    result.save(tmp_path / "mine.csv")
    assert (tmp_path / "mine.csv").read_text().startswith("start_frame,end_frame,label\n1,")


def test_sigma_frames_is_sigma_seconds_at_the_working_rate(clip_86_01):
    by_seconds = motioncuts.segment(clip_86_01, sigma_seconds=5.0, k=7)
    by_frames = motioncuts.segment(clip_86_01, sigma_frames=150.0, k=7)
    assert by_seconds.cuts == by_frames.cuts
    assert by_seconds.ncut == by_frames.ncut
    # The default sigma is 10 s (chosen on splices; evaluate-splices).
    default = motioncuts.segment(clip_86_01)
    assert default.sigma_seconds == 10.0 and default.cuts == motioncuts.segment(clip_86_01, sigma_seconds=10.0, k=7).cuts


def test_other_methods_and_automatic_parameters(demo_path):
    clip = motioncuts.load(demo_path)
    spectral = motioncuts.segment(clip, method="spectral", k=6)
    assert spectral.method == "spectral" and len(spectral.cuts) == 5
    automatic = motioncuts.segment(clip, auto_k=True, auto_sigma=True)
    assert automatic.k == len(automatic.cuts) + 1 and automatic.sigma_frames > 0
    unrefined = motioncuts.segment(clip, k=6, refine=False)
    assert len(unrefined.cuts) == 5
    pca = motioncuts.segment(clip, method="pca")
    assert pca.method == "pca"


def test_progress_and_cancel(demo_path):
    clip = motioncuts.load(demo_path)
    seen = []
    motioncuts.segment(clip, k=6, working_fps=60.0, progress=seen.append)
    assert seen and all(0.0 <= f <= 1.0 for f in seen)
    with pytest.raises(motioncuts.Cancelled):
        motioncuts.segment(clip, k=6, working_fps=40.0, progress=lambda f: False)

    def broken(fraction):
        raise KeyError("from the callback")

    with pytest.raises(KeyError, match="from the callback"):
        motioncuts.segment(clip, k=6, working_fps=50.0, progress=broken)
    # The clip still segments after a cancelled run.
    assert len(motioncuts.segment(clip, k=6, working_fps=40.0).cuts) == 5


def test_gil_is_released_while_segmenting(cmu_86_01):
    clip = motioncuts.load(cmu_86_01)  # a fresh clip: nothing cached
    ticks = 0
    running = threading.Event()
    done = threading.Event()

    def ticker():
        nonlocal ticks
        running.set()
        while not done.is_set():
            ticks += 1
            sum(range(200))  # Python bytecode: needs the GIL
    thread = threading.Thread(target=ticker)
    thread.start()
    running.wait()
    try:
        start_ticks = ticks
        started = time.perf_counter()
        motioncuts.segment(clip, sigma_seconds=5.0, k=7, working_fps=60.0)  # ~0.5 s of core work
        elapsed = time.perf_counter() - started
        during = ticks - start_ticks
    finally:
        done.set()
        thread.join()
    assert elapsed > 0.1
    # With the GIL held, the ticker would only run at the interpreter's switch points (none in C++).
    assert during > 1000, f"only {during} ticks in {elapsed:.2f} s"


# ---------------------------------------------------------------------------------------
# Features and the graph W


def test_features_are_what_w_is_built_on(demo_path):
    clip = motioncuts.load(demo_path)
    values, names = motioncuts.features(clip)
    rows = clip.working_frames()
    assert values.shape == (len(rows), len(names)) and values.dtype == np.float64
    assert names[0] == "pc1"
    assert rows[0] == 1 and np.all(np.diff(rows) == 4)  # 120 -> 30 fps
    raw, raw_names = motioncuts.features(clip, reduced=False)
    assert raw.shape == (len(rows), len(raw_names)) and len(raw_names) > len(names)
    assert raw_names[0].startswith("mean ") and any(n.startswith("std ") for n in raw_names)
    np.testing.assert_allclose(raw.mean(axis=0), 0.0, atol=1e-9)  # standardised
    q, q_names = motioncuts.features(clip, features="quaternions", working_fps=60.0)
    assert q.shape == (len(clip.working_frames(60.0)), len(q_names))
    W = motioncuts.graph(clip, sigma_seconds=2.0)
    assert W.shape == (len(rows), len(rows))


def test_graph_86_01_is_our_w(clip_86_01, cli_86_01):
    W = motioncuts.graph(clip_86_01, sigma_seconds=5.0)
    assert sp.isspmatrix_csr(W) and W.dtype == np.float32
    n = len(clip_86_01.working_frames(30.0))
    assert W.shape == (n, n)
    assert (W != W.T).nnz == 0  # symmetric
    assert W.data.min() >= 0.0 and W.data.max() <= 1.0  # nonnegative
    np.testing.assert_array_equal(W.diagonal(), 1.0)
    band = min(n - 1, math.ceil(150.0 * math.log(1e4)))  # MotionSimilarityGraph::bandFor, tolerance 1e-4
    coo = W.tocoo()
    assert np.abs(coo.row - coo.col).max() <= band  # banded
    # Exactly the W the CLI exports for the same run.
    _, cli_upper = cli_86_01
    upper = motioncuts.graph(clip_86_01, sigma_seconds=5.0, format="bands")
    assert upper.dtype == np.float32 and upper.shape == cli_upper.shape == (n, band + 1)
    np.testing.assert_array_equal(upper, cli_upper)
    # The CSR holds the same numbers as the band.
    i = np.arange(n - 1)
    np.testing.assert_array_equal(np.asarray(W[i, i + 1]).ravel(), upper[:-1, 1])


def test_ncut_recomputed_in_numpy_on_w(clip_86_01):
    result = motioncuts.segment(clip_86_01, sigma_seconds=5.0, k=7)
    W = motioncuts.graph(clip_86_01, sigma_seconds=5.0).astype(np.float64)
    starts = np.searchsorted(clip_86_01.working_frames(), result.cuts)
    bounds = [0, *starts, W.shape[0]]
    degrees = np.asarray(W.sum(axis=1)).ravel()
    ncut = 0.0
    for a, b in zip(bounds[:-1], bounds[1:]):
        volume = degrees[a:b].sum()
        ncut += (volume - W[a:b, a:b].sum()) / volume
    assert ncut == pytest.approx(result.ncut, rel=1e-6)


# ---------------------------------------------------------------------------------------
# Evaluation


def test_evaluate_lists():
    e = motioncuts.evaluate([100, 500], [110, 900], tolerance=1.0, fps=120)
    assert (e.precision, e.recall, e.f1) == (50.0, 50.0, 50.0)
    assert (e.correct, e.reported, e.truth) == (1, 2, 2)
    assert e.matched_truth == [0, -1]
    assert e.mean_boundary_error_seconds == pytest.approx(10 / 120)
    assert motioncuts.evaluate([100], [300], tolerance=2.0).f1 == 100.0  # 200 frames <= 2 s at 120 fps
    assert motioncuts.evaluate([100], [300], tolerance=2.0, fps=60).f1 == 0.0
    assert motioncuts.evaluate(np.array([100]), (100,)).to_dict()["f1"] == 100.0
    with pytest.raises(ValueError):
        motioncuts.evaluate([1], [1], tolerance=-1.0)


def test_evaluate_against_ground_truth_files(demo_path, source_dir, tmp_path):
    clip = motioncuts.load(demo_path)
    result = motioncuts.segment(clip, k=6)
    truth_file = source_dir / "data" / "demo_groundtruth.csv"
    truth_cuts = [841, 1561, 2281, 3001, 3601]
    by_file = motioncuts.evaluate(result.cuts, truth_file)
    by_list = motioncuts.evaluate(result.cuts, truth_cuts)
    assert by_file.to_dict() == by_list.to_dict()
    assert by_file.truth == 5 and by_file.f1 > 50.0
    with pytest.raises(FileNotFoundError):
        motioncuts.evaluate([1], tmp_path / "missing.csv")


def test_evaluate_86_01(clip_86_01, cmu_86_01):
    table = cmu_86_01.parent / "groundtruth" / "aca_mocap.txt"
    result = motioncuts.segment(clip_86_01, sigma_seconds=5.0, k=7)
    e = motioncuts.evaluate(result.cuts, table, trial="86_01")
    assert e.truth == 6 and e.reported == 6 and e.f1 > 80.0


def test_ctrl_c_interrupts_a_run(cmu_86_01):
    import _thread
    clip = motioncuts.load(cmu_86_01)  # fresh: the run takes ~0.5 s at 60 fps
    timer = threading.Timer(0.05, _thread.interrupt_main)
    timer.start()
    returned = False
    try:
        with pytest.raises(KeyboardInterrupt):
            motioncuts.segment(clip, sigma_seconds=5.0, k=7, working_fps=60.0)
            returned = True
            time.sleep(5)
    finally:
        timer.cancel()
    assert not returned, "the interrupt must land inside segment(), not after it"
    assert len(motioncuts.segment(clip, k=7).cuts) == 6  # usable afterwards


def test_undecodable_file_names_round_trip(source_dir, tmp_path):
    import os
    name = os.fsdecode(b"broken-\xff.bvh")  # not UTF-8: a surrogate escape in Python
    path = tmp_path / name
    path.write_bytes((source_dir / "tests" / "data" / "broken" / "bvh_nan.bvh").read_bytes())
    with pytest.raises(motioncuts.ParseError) as error:
        motioncuts.load(path)
    assert error.value.path == str(path)  # os.fsencode(path) is the file's name
    assert "broken-\\xff.bvh" in str(error.value)  # the text shows the byte
    with pytest.raises(FileNotFoundError):
        motioncuts.load(tmp_path / os.fsdecode(b"missing-\xff.bvh"))
