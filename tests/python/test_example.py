"""examples/python_polytope_and_path.py runs on a real map and prints a path."""

import os
import subprocess
import sys
from pathlib import Path

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "python_polytope_and_path.py"


def test_example_finds_a_path(small_map):
    done = subprocess.run([sys.executable, str(EXAMPLE), str(small_map)], capture_output=True, text=True,
                          timeout=120, env=os.environ.copy())
    assert done.returncode == 0, done.stderr
    assert "<topomap.Polytope:" in done.stdout and "path of" in done.stdout


def test_example_names_a_missing_map(tmp_path):
    missing = tmp_path / "none.topomap"
    done = subprocess.run([sys.executable, str(EXAMPLE), str(missing)], capture_output=True, text=True,
                          timeout=120, env=os.environ.copy())
    assert done.returncode == 1
    assert f"{missing}: cannot open the map: no such file" in done.stderr
