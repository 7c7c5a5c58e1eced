# SPDX-License-Identifier: MIT
"""Shared fixtures of the Python module's tests (registered with CTest as `python`).

Environment, set by CTest (app/python/CMakeLists.txt):
  PYTHONPATH               the folder holding the built motioncuts*.so
  MOTIONCUTS_SOURCE_DIR    the source tree (data/demo.amc, tests/data, README.md)
  MOTIONCUTS_SHARED_DATA   the real CMU clips (cmu/86/...); tests needing them skip without
                           it, except under CI=true where they fail (tests/support/shared_data.h)
  MOTIONCUTS_CLI           the motioncuts-cli of the same build, whose answers the module must give
"""
import os
import pathlib

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("MOTIONCUTS_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
SHARED_DATA = pathlib.Path(os.environ.get("MOTIONCUTS_SHARED_DATA", SOURCE_DIR.parent / "shared" / "data"))


def running_in_ci():
    return os.environ.get("CI") == "true"


def require_file(path, what):
    """`path` when it exists; otherwise skip (or fail under CI=true), saying what to set."""
    path = pathlib.Path(path)
    if not path.exists():
        message = f"{what} not found at {path}"
        if running_in_ci():
            pytest.fail(f"CI=true but {message}")
        pytest.skip(f"{message}; set it to run this test")
    return path


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR


@pytest.fixture(scope="session")
def demo_path():
    return SOURCE_DIR / "data" / "demo.amc"


@pytest.fixture(scope="session")
def cmu_86_01():
    return require_file(SHARED_DATA / "cmu" / "86" / "86_01.amc",
                        "the shared CMU data (-DMOTIONCUTS_SHARED_DATA=... / MOTIONCUTS_SHARED_DATA)")


@pytest.fixture(scope="session")
def cli():
    """The motioncuts-cli built with the module (MOTIONCUTS_CLI)."""
    path = os.environ.get("MOTIONCUTS_CLI")
    if not path:
        if running_in_ci():
            pytest.fail("CI=true but MOTIONCUTS_CLI is not set (run the tests through ctest)")
        pytest.skip("MOTIONCUTS_CLI not set: run through ctest to compare with the command line")
    return require_file(path, "motioncuts-cli (build the motioncuts-cli target)")


@pytest.fixture(scope="session")
def clip_86_01(cmu_86_01):
    import motioncuts
    return motioncuts.load(cmu_86_01)
