"""topomap.build against `topomap build` on the same simulated sequence: the same map file, the same
metrics; progress reported; an exception in the progress callback stops the build cleanly and is raised
again; bad input raises with the program's messages."""

import json
import os
import signal
import subprocess
import sys
import time

import pytest

import topomap

# Keys of metrics.json that are wall-clock times or the process's peak memory: they differ between any two
# runs.
TIMING_KEYS = {"seconds", "frames_per_second", "polytope_seconds", "solve_seconds", "registration_seconds",
               "odometry_scale_seconds", "peak_rss_mb", "cpu_seconds", "frames_per_cpu_second"}
FRAMES = 60


@pytest.fixture(scope="module")
def sequence(tmp_path_factory):
    root = tmp_path_factory.mktemp("build")
    path = root / "sequence"
    done = subprocess.run([os.environ["TOPOMAP_CLI"], "simulate", "--out", str(path), "--frames", str(FRAMES)],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return path


@pytest.fixture(scope="module")
def cli_build(sequence):
    out = sequence.parent / "cli"
    done = subprocess.run([os.environ["TOPOMAP_CLI"], "build", str(sequence), "--poses",
                           str(sequence / "poses_odometry.txt"), "--out", str(out), "--quiet"],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return out


def without_timings(metrics):
    return {k: v for k, v in metrics.items() if k not in TIMING_KEYS}


def test_build_makes_the_programs_map_and_metrics(sequence, cli_build, tmp_path):
    reports = []
    metrics = topomap.build(sequence, tmp_path / "py", poses=sequence / "poses_odometry.txt",
                            progress=reports.append)
    expected = json.loads((cli_build / "metrics.json").read_text())
    assert without_timings(metrics) == without_timings(expected)
    assert metrics["frames"] == FRAMES and metrics["polytopes"] >= 3 and not metrics["interrupted"]
    assert "ate_keyframes_optimized_m" in metrics, "the simulated sequence has ground truth"
    assert json.loads((tmp_path / "py" / "metrics.json").read_text()) == metrics
    assert (tmp_path / "py" / "map.topomap").read_bytes() == (cli_build / "map.topomap").read_bytes()
    for name in ("config.yaml", "trajectory_odometry_kitti.txt", "trajectory_optimized_tum.txt"):
        assert (tmp_path / "py" / name).read_bytes() == (cli_build / name).read_bytes(), name
    assert topomap.Map.load(tmp_path / "py" / "map.topomap").info()["polytopes"] == metrics["polytopes"]

    assert len(reports) == FRAMES + 1, "once per frame, and once finished"
    assert [r["frames_done"] for r in reports[:-1]] == list(range(1, FRAMES + 1))
    assert all(r["frames_total"] == FRAMES for r in reports)
    assert reports[-1]["finished"] and not any(r["finished"] for r in reports[:-1])
    assert reports[-1]["polytopes"] == metrics["polytopes"]


class Stop(Exception):
    pass


@pytest.mark.parametrize("error", [Stop, KeyboardInterrupt])
def test_an_exception_in_the_callback_stops_the_build_cleanly(sequence, tmp_path, error):
    def progress(report):
        if report["frames_used"] == 20 and not report["finished"]:
            raise error("enough")

    with pytest.raises(error, match="enough"):
        topomap.build(sequence, tmp_path / "py", poses=sequence / "poses_odometry.txt", progress=progress)
    # The map of the frames processed was written, marked interrupted, and loads.
    metrics = json.loads((tmp_path / "py" / "metrics.json").read_text())
    assert metrics["interrupted"] is True
    assert metrics["frames"] == 20
    assert "ate_keyframes_optimized_m" not in metrics, "the evaluation is skipped when interrupted"
    assert len(topomap.Map.load(tmp_path / "py" / "map.topomap")) == metrics["polytopes"] >= 1


def test_bad_input_raises_with_the_programs_messages(sequence, tmp_path):
    not_a_folder = tmp_path / "file"
    not_a_folder.write_text("x")
    with pytest.raises(ValueError, match=f"^--out {not_a_folder} exists and is not a folder$"):
        topomap.build(sequence, not_a_folder)
    missing = tmp_path / "none"
    with pytest.raises(topomap.IoError, match=str(missing)):
        topomap.build(missing, tmp_path / "out")
    bad_config = tmp_path / "bad.yaml"
    bad_config.write_text("keyframe_min_points: -5\n")
    with pytest.raises(ValueError, match=f"^{bad_config}:1: keyframe_min_points must be an integer in "):
        topomap.build(sequence, tmp_path / "out", config=bad_config)
    with pytest.raises(TypeError, match="progress must be callable"):
        topomap.build(sequence, tmp_path / "out", progress=3)
    assert not (tmp_path / "out" / "map.topomap").exists()


def test_a_sequence_that_observed_nothing_is_the_programs_error(tmp_path):
    sequence = tmp_path / "empty"
    (sequence / "velodyne").mkdir(parents=True)
    for i in range(3):
        (sequence / "velodyne" / f"{i:06d}.bin").write_bytes(b"")
    with pytest.raises(RuntimeError, match=f"^no polytope was made from {sequence}: 0 frames used, 0 unreadable, "
                                           "3 observed too little"):
        topomap.build(sequence, tmp_path / "out")
    assert not (tmp_path / "out" / "map.topomap").exists()


CHILD = """
import sys, topomap
print("start", flush=True)
try:
    topomap.build(sys.argv[1], sys.argv[2], config=sys.argv[3])
except KeyboardInterrupt:
    print("KeyboardInterrupt", flush=True)
"""


def test_ctrl_c_during_the_frames_stops_the_build(tmp_path):
    """SIGINT while the C++ loop runs (GIL released, no callback): KeyboardInterrupt within a frame."""
    sequence = tmp_path / "sequence"
    done = subprocess.run([os.environ["TOPOMAP_CLI"], "simulate", "--out", str(sequence), "--frames", "150"],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    (sequence / "poses.txt").unlink()  # registration odometry
    # GICP odometry (about 0.05 s a frame, 7 s for 120 frames on the 2-core machine, more under the
    # sanitizers) keeps the loop running well past the signal; the default ICP would finish the frames in
    # about a second, before the signal arrives.
    config = tmp_path / "gicp.yaml"
    config.write_text("odometry: gicp\n")
    child = subprocess.Popen([sys.executable, "-c", CHILD, str(sequence), str(tmp_path / "out"), str(config)],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=os.environ.copy())
    assert child.stdout.readline().strip() == "start"
    time.sleep(2.0)
    signalled = time.monotonic()
    child.send_signal(signal.SIGINT)
    out, err = child.communicate(timeout=120)
    after = time.monotonic() - signalled
    assert child.returncode == 0, err
    assert "KeyboardInterrupt" in out, out + err
    assert after < 20.0, f"{after:.1f} s from SIGINT to the end"
    metrics_file = tmp_path / "out" / "metrics.json"
    if metrics_file.exists():  # a polytope was made before the signal: that map is written
        metrics = json.loads(metrics_file.read_text())
        # Frames were left: the signal ended the loop (how many ran in 2 s depends on the machine).
        assert metrics["interrupted"] is True and metrics["frames"] < 150
