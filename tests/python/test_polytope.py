"""topomap.polytope() against `topomap polytope --json` on the same clouds, the result's arrays, and
the refusal of bad input as ValueError with a message (never a crash)."""

import math

import numpy as np
import pytest

import topomap
from conftest import shared_file, write_xyz

# Volumes agree to rounding: same doubles in, same code; only the order of summation could differ.
VOLUME_RTOL = 1e-9
# Geometric checks on the result, metres.
TOL_M = 1e-7


def hollow_cloud(n=2000, free_radius=4.0, seed=7):
    """Points uniform in [-10, 10]^3 with none inside the ball of `free_radius` at the origin."""
    rng = np.random.default_rng(seed)
    points = rng.uniform(-10.0, 10.0, size=(3 * n, 3))
    points = points[np.linalg.norm(points, axis=1) > free_radius]
    return np.ascontiguousarray(points[:n])


@pytest.mark.parametrize("mode,margin", [("paper", 0.0), ("large", 0.0), ("paper", 0.5)])
def test_same_polytope_as_the_program(tmp_path, cli, mode, margin):
    points = hollow_cloud()
    cloud = write_xyz(tmp_path / "cloud.xyz", points)
    box = [-9.0, -9.0, -6.0, 9.0, 9.0, 6.0]
    expected = cli("polytope", "--cloud", cloud, "--box", *box, "--margin", margin, "--mode", mode, "--json")
    p = topomap.polytope(points, [0.0, 0.0, 0.0], box=box, margin=margin, mode=mode)
    assert p.planes == expected["planes"]
    assert p.vertices.shape == (expected["vertices"], 3)
    assert p.volume == pytest.approx(expected["volume"], rel=VOLUME_RTOL)
    assert p.interior_point == pytest.approx(expected["interior_point"], abs=1e-9)
    assert p.interior_depth == pytest.approx(expected["interior_depth"], abs=1e-9)
    assert p.query_depth >= margin - TOL_M
    assert expected["points_inside"] == 0


def test_star_cells_same_as_the_program_and_point_free(tmp_path, cli):
    points = hollow_cloud(n=6000)
    cloud = write_xyz(tmp_path / "cloud.xyz", points)
    expected = cli("polytope", "--cloud", cloud, "--star-cells", 8, "--no-relax", "--json")
    p = topomap.polytope(points, [0.0, 0.0, 0.0], star_cells=8, relax=False)
    assert p.planes == expected["planes"]
    assert p.counts["star_cells"] == expected["star_cells"] == 8
    assert p.counts["relaxed_planes"] == 0
    relaxed = topomap.polytope(points, [0.0, 0.0, 0.0], star_cells=8)  # relaxed by default
    expected_relaxed = cli("polytope", "--cloud", cloud, "--star-cells", 8, "--json")
    assert relaxed.planes == expected_relaxed["planes"]
    assert relaxed.volume == pytest.approx(expected_relaxed["volume"], rel=VOLUME_RTOL)
    assert relaxed.counts["relaxed_planes"] == expected_relaxed["relaxed_planes"]
    assert relaxed.counts["relax_rounds"] == expected_relaxed["relax_rounds"] >= 1
    assert relaxed.counts["split_planes"] == expected_relaxed["split_planes"]
    unsplit = topomap.polytope(points, [0.0, 0.0, 0.0], star_cells=8, split=False)
    expected_unsplit = cli("polytope", "--cloud", cloud, "--star-cells", 8, "--no-split", "--json")
    assert unsplit.planes == expected_unsplit["planes"]
    assert unsplit.counts["split_planes"] == expected_unsplit["split_planes"] == 0
    assert relaxed.volume >= p.volume * (1 - 1e-9)
    assert not (points @ relaxed.A.T < relaxed.b - 1e-9).all(axis=1).any()
    assert p.volume == pytest.approx(expected["volume"], rel=VOLUME_RTOL)
    assert expected["points_inside"] == 0
    assert not (points @ p.A.T < p.b - 1e-9).all(axis=1).any()
    with pytest.raises(ValueError, match=r"star_cells = 257 is outside its valid range \[0, 256\]"):
        topomap.polytope(points, [0.0, 0.0, 0.0], star_cells=257)


def test_room_scene_same_as_the_program(cli):
    room = shared_file("bench/polytope/room.xyz")
    points = np.loadtxt(room)
    box = [-10, -10, -1.5, 10, 10, 1.5]
    expected = cli("polytope", "--cloud", room, "--box", *box, "--json")
    p = topomap.polytope(points, (0, 0, 0), box=box)
    assert len(points) == expected["points"]
    assert p.planes == expected["planes"]
    assert p.volume == pytest.approx(expected["volume"], rel=VOLUME_RTOL)


def test_arrays_describe_a_point_free_polytope():
    points = hollow_cloud()
    p = topomap.polytope(points, np.zeros(3))
    assert p.A.shape == (p.planes, 3) and p.b.shape == (p.planes,)
    assert p.A.dtype == np.float64 and p.vertices.dtype == np.float64
    assert np.allclose(np.linalg.norm(p.A, axis=1), 1.0, atol=1e-12)
    # Every vertex on or inside every plane; the interior point inside by its depth.
    assert (p.vertices @ p.A.T <= p.b + TOL_M).all()
    assert (p.b - p.A @ p.interior_point >= p.interior_depth - TOL_M).all()
    # No input point strictly inside.
    assert not ((points @ p.A.T < p.b - 1e-9).all(axis=1)).any()
    assert len(p.faces) == p.planes
    for face in p.faces:
        assert len(face) >= 3 and face.min() >= 0 and face.max() < len(p.vertices)
    assert p.contains([0, 0, 0]) and not p.contains([20, 0, 0])
    assert p.counts["input_points"] == len(points)


def test_result_arrays_are_read_only_views_that_outlive_the_object():
    p = topomap.polytope(hollow_cloud(), (0, 0, 0))
    a, b = p.A, p.A
    assert np.shares_memory(a, b), "each access copied A"
    assert not a.flags.writeable
    with pytest.raises(ValueError):
        a[0, 0] = 1.0
    volume, vertices = p.volume, p.vertices
    del p, a, b
    # The views keep the C++ result alive.
    assert vertices.shape[1] == 3 and np.isfinite(vertices).all() and volume > 0


def test_strided_input_and_the_input_left_unchanged():
    points = hollow_cloud()
    wide = np.hstack([points, np.ones((len(points), 2))])  # columns 0..2 are a strided (N, 3) view
    before = wide.copy()
    p = topomap.polytope(wide[:, :3], (0, 0, 0))
    q = topomap.polytope(points, (0, 0, 0))
    assert p.volume == q.volume and p.planes == q.planes
    assert np.array_equal(wide, before)


def test_empty_cloud_gives_the_box():
    p = topomap.polytope(np.empty((0, 3)), (0, 0, 0), box=[-1, -2, -3, 1, 2, 3])
    assert p.volume == pytest.approx(2 * 4 * 6, rel=1e-12)
    assert p.planes == 6


def test_non_finite_points_are_dropped_as_by_the_program(tmp_path, cli):
    points = hollow_cloud(n=1500)  # the program refuses clouds of fewer than 1000 points
    points[[3, 10], 1] = [np.nan, np.inf]
    # The program's reader drops the rows "nan" and "inf" already; generate() drops them here.
    expected = cli("polytope", "--cloud", write_xyz(tmp_path / "c.xyz", points), "--json")
    p = topomap.polytope(points, (0, 0, 0))
    assert expected["points"] == len(points) - 2
    assert p.counts["dropped_nonfinite"] == 2
    assert p.volume == pytest.approx(expected["volume"], rel=VOLUME_RTOL)
    assert p.planes == expected["planes"]


@pytest.mark.parametrize(
    "points,message",
    [
        (np.zeros((5, 3), dtype=np.float32), "dtype float64"),
        (np.zeros((5, 3), dtype=np.int64), "dtype float64"),
        (np.zeros((5, 2)), r"shape \(N, 3\).*\(5, 2\)"),
        (np.zeros(6), r"\(6,\)"),
        (np.zeros((2, 5, 3)), r"\(2, 5, 3\)"),
        ([[1.0, 2.0, 3.0]], "NumPy array"),
        ("cloud.xyz", "NumPy array"),
    ],
)
def test_bad_points_are_a_value_error(points, message):
    with pytest.raises(ValueError, match=message):
        topomap.polytope(points, (0, 0, 0))


@pytest.mark.parametrize(
    "kwargs,message",
    [
        ({"query": (0, math.nan, 0)}, "query must be finite"),
        ({"query": (0, 0)}, "query must be three numbers"),
        ({"query": "origin"}, "query must be three numbers"),
        ({"box": [1, 2, 3]}, "box must be six numbers"),
        ({"box": [1, 1, 1, -1, 2, 2]}, "min < max"),
        ({"box": [-1, -1, -1, 1, 1, math.inf]}, "box must be finite"),
        ({"margin": -0.1}, "margin must be a finite distance"),
        ({"margin": math.nan}, "margin must be a finite distance"),
        ({"mode": "huge"}, "mode must be 'paper' or 'large'"),
        ({"query": (20, 0, 0)}, "polytope:"),  # outside the box: the C++ message
    ],
)
def test_bad_arguments_are_a_value_error(kwargs, message):
    arguments = {"query": (0, 0, 0), **kwargs}
    with pytest.raises(ValueError, match=message):
        topomap.polytope(hollow_cloud(n=100), **arguments)


def test_query_on_a_point_keeps_the_cpp_message():
    points = hollow_cloud(n=100)
    # The row index of the offending point, as generate() names it.
    with pytest.raises(ValueError, match=r"^polytope: input point 5 is 0 m from the query"):
        topomap.polytope(points, points[5], box=[-20, -20, -20, 20, 20, 20])
