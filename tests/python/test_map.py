"""topomap.Map against `topomap query MAP ... --json` on the same map file, and file errors as
topomap.IoError (an OSError) with the program's message."""

import os

import numpy as np
import pytest

import topomap

# Both sides compute the same doubles; the JSON prints them to round trip.
TOL_M = 1e-9


@pytest.fixture(scope="module")
def loaded(small_map):
    return topomap.Map.load(small_map)


def test_info_is_the_programs(loaded, small_map, cli):
    expected = cli("query", small_map, "info", "--json")
    info = loaded.info()
    assert info == expected
    assert len(loaded) == expected["polytopes"] >= 3
    assert loaded.components == expected["connected_components"]


def test_polytopes_match_info_and_are_consistent(loaded, small_map, cli):
    for entry in cli("query", small_map, "info", "--json")["polytope_list"]:
        p = loaded.polytope(entry["id"])
        assert p.id == entry["id"] and p.keyframe == entry["keyframe"]
        assert p.volume == pytest.approx(entry["volume"], rel=1e-12)
        assert p.interior_point == pytest.approx(entry["interior"], abs=TOL_M)
        assert p.A.shape == (len(p.b), 3) and len(p.b) >= 4
        assert (p.vertices @ p.A.T <= p.b + 1e-6).all()
        assert p.contains(p.interior_point)


def test_polytope_halfspaces_are_the_programs(loaded, small_map, cli):
    for k in range(len(loaded)):
        expected = cli("query", small_map, "polytope", k, "--json")["polytope"]
        p = loaded.polytope(k)
        assert p.id == expected["id"] and p.keyframe == expected["anchor_keyframe"]
        assert np.array_equal(p.A, np.array(expected["halfspaces"]["normals"]))
        assert np.array_equal(p.b, np.array(expected["halfspaces"]["offsets"]))
        # The program recomputes the volume from a mesh of the halfspaces; the map stores its own.
        assert p.volume == pytest.approx(expected["volume_m3"], rel=1e-6)


def test_contains_is_the_programs(loaded, small_map, cli):
    info = loaded.info()
    points = [entry["interior"] for entry in info["polytope_list"]] + [[500.0, 0.0, 0.0]]
    for x in points:
        expected = cli("query", small_map, "contains", *x, "--json")
        assert loaded.contains(x) == expected["polytopes"]
    assert loaded.contains([500.0, 0.0, 0.0]) == []


def test_path_is_the_programs(loaded, small_map, cli):
    info = loaded.info()["polytope_list"]
    a, b = info[0]["interior"], info[-1]["interior"]
    expected = cli("query", small_map, "path", *a, *b, "--json")
    path = loaded.path(np.array(a), b)
    assert bool(path) == path.found == expected["found"]
    assert path.polytopes == expected["polytopes"]
    assert path.waypoints == pytest.approx(np.array(expected["waypoints"]), abs=TOL_M)
    assert path.length_m == pytest.approx(expected["length_m"], rel=1e-12)
    assert path.found, path.reason
    # The program's corridor: the halfspaces of each segment's polytope.
    corridor = expected["corridor"]
    assert len(corridor) == len(path.halfspaces)
    for (A, b_), c in zip(path.halfspaces, corridor):
        assert np.array_equal(A, np.array(c["halfspaces"]["normals"]))
        assert np.array_equal(b_, np.array(c["halfspaces"]["offsets"]))
    # Each segment inside its polytope, by the halfspaces handed out with the path.
    assert len(path.halfspaces) == len(path.polytopes) == len(path.waypoints) - 1
    for k, (A, b_) in enumerate(path.halfspaces):
        assert np.array_equal(A, loaded.polytope(path.polytopes[k]).A)
        for w in (path.waypoints[k], path.waypoints[k + 1]):
            assert (A @ w <= b_ + 1e-6).all()


def test_no_path_gives_the_programs_reason(loaded, small_map, cli):
    a, b = [0.0, 0.0, 0.0], [500.0, 0.0, 0.0]
    expected = cli("query", small_map, "path", *a, *b, "--json")
    path = loaded.path(a, b)
    assert not path and not expected["found"]
    assert path.reason == expected["reason"] and path.reason


def test_connected_is_the_programs(loaded, small_map, cli):
    last = len(loaded) - 1
    expected = cli("query", small_map, "connected", 0, last, "--json")
    path = loaded.connected(0, last)
    assert path.found == expected["connected"]
    assert path.polytopes == expected["polytopes"]


def test_unknown_polytope_is_an_index_error(loaded, small_map, cli):
    n = len(loaded)
    reason = cli("query", small_map, "connected", 0, n, "--json")["reason"]
    for bad in (n, -1):
        with pytest.raises(IndexError, match=f"polytope {bad} is not in the map"):
            loaded.polytope(bad)
    with pytest.raises(IndexError) as error:
        loaded.connected(0, n)
    assert str(error.value) == reason


def test_views_keep_the_map_alive(small_map):
    m = topomap.Map.load(small_map)
    A = m.polytope(0).A
    path = m.path(m.polytope(0).interior_point, m.polytope(0).interior_point)
    expected = A.copy()
    del m
    assert np.array_equal(A, expected) and path.found and len(path.halfspaces) >= 1


@pytest.mark.parametrize("x", [[np.nan, 0, 0], [0, np.inf, 0], [1, 2], "here"])
def test_bad_points_are_a_value_error(loaded, x):
    with pytest.raises(ValueError, match="x must be"):
        loaded.contains(x)
    with pytest.raises(ValueError, match="b must be"):
        loaded.path([0, 0, 0], x)


def test_missing_file_is_an_io_error(tmp_path):
    missing = tmp_path / "none.topomap"
    with pytest.raises(topomap.IoError, match=f"^{missing}: cannot open the map: no such file$"):
        topomap.Map.load(missing)
    assert issubclass(topomap.IoError, OSError)


def test_folder_is_an_io_error(tmp_path):
    with pytest.raises(OSError, match="it is a directory"):
        topomap.Map.load(str(tmp_path))


def test_damaged_file_names_the_byte(small_map, tmp_path):
    data = small_map.read_bytes()
    truncated = tmp_path / "truncated.topomap"
    truncated.write_bytes(data[: len(data) // 2])
    flipped = tmp_path / "flipped.topomap"
    flipped.write_bytes(data[:-9] + bytes([data[-9] ^ 0x40]) + data[-8:])
    for damaged in (truncated, flipped):
        with pytest.raises(topomap.IoError, match=f"^{damaged}: (byte \\d+|header)"):
            topomap.Map.load(damaged)
    assert os.path.getsize(small_map) == len(data)
