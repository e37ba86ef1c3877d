"""Fixtures for the tests of the Python module: the topomap program (whose JSON the results are checked
against), a small simulated map built once per session, and the shared benchmark scenes.

ctest runs these with PYTHONPATH at the build tree's python/ folder, TOPOMAP_CLI at the program and
TOPOMAP_SHARED_DIR at the shared data (python/CMakeLists.txt)."""

import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest


def _cli_path():
    path = os.environ.get("TOPOMAP_CLI")
    if not path:
        pytest.fail("TOPOMAP_CLI is not set: run these tests through ctest (python/CMakeLists.txt)")
    return path


@pytest.fixture(scope="session")
def cli():
    """Runs the topomap program; returns its JSON output parsed."""
    path = _cli_path()

    def run(*args):
        done = subprocess.run([path, *map(str, args)], capture_output=True, text=True, timeout=300)
        if done.returncode != 0:
            pytest.fail(f"topomap {' '.join(map(str, args))} exited {done.returncode}: {done.stderr}")
        return json.loads(done.stdout)

    return run


@pytest.fixture(scope="session")
def small_map(tmp_path_factory):
    """A map of 80 simulated frames (about 10 polytopes), built once with the program."""
    path = _cli_path()
    root = tmp_path_factory.mktemp("sim")
    sequence, out = root / "sequence", root / "map"
    for args in (["simulate", "--out", sequence, "--frames", "80"],
                 ["build", sequence, "--poses", sequence / "poses_odometry.txt", "--out", out, "--quiet"]):
        done = subprocess.run([path, *map(str, args)], capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, f"topomap {args[0]} failed: {done.stderr}"
    map_file = out / "map.topomap"
    assert map_file.is_file(), f"topomap build wrote no {map_file}"
    return map_file


def shared_file(relative):
    """A file of the shared data folder, or a skip saying where it was looked for."""
    path = Path(os.environ.get("TOPOMAP_SHARED_DIR", "")) / relative
    if not path.is_file():
        pytest.skip(f"shared data absent: {path}")
    return path


def write_xyz(path, points):
    """An .xyz cloud the program reads back to the same doubles (17 significant digits)."""
    np.savetxt(path, points, fmt="%.17g")
    return path
