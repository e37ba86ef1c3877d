#!/usr/bin/env python3
"""One polytope from a NumPy array, then a free-space path through a map written by `topomap build`.

    PYTHONPATH=build/python /usr/bin/python3 examples/python_polytope_and_path.py [MAP.topomap]

(or, after `cmake --install build --prefix P`, PYTHONPATH=P/lib/python3/dist-packages). Metres throughout;
map coordinates are in its world frame (the lidar frame of the sequence's first pose).
"""

import sys

import numpy as np

import topomap

# A cloud: points uniform in a 20 m cube, none within 4 m of the origin.
rng = np.random.default_rng(1)
points = rng.uniform(-10.0, 10.0, size=(6000, 3))
points = points[np.linalg.norm(points, axis=1) > 4.0]

p = topomap.polytope(points, query=(0.0, 0.0, 0.0), box=(-10, -10, -3, 10, 10, 3), margin=0.2)
print(f"{p}: A {p.A.shape}, b {p.b.shape}, interior point {p.interior_point}, depth {p.interior_depth:.2f} m")
assert not (points @ p.A.T < p.b).all(axis=1).any(), "a point inside the free polytope"

if len(sys.argv) > 1:
    try:
        m = topomap.Map.load(sys.argv[1])
    except topomap.IoError as error:  # an OSError naming the file and the byte
        sys.exit(f"cannot use the map: {error}")
    info = m.info()
    print(f"{m}: {info['connected_components']} connected components, {info['total_volume_m3']:.0f} m^3")
    first, last = m.polytope(0), m.polytope(len(m) - 1)
    path = m.path(first.interior_point, last.interior_point)
    if not path:
        sys.exit(f"no free path: {path.reason}")
    print(f"path of {path.length_m:.2f} m through polytopes {path.polytopes}")
    for (A, b), start, end in zip(path.halfspaces, path.waypoints[:-1], path.waypoints[1:]):
        # Segment start -> end lies in {x : A x <= b}: hand these to a trajectory optimiser.
        print(f"  {start.round(2)} -> {end.round(2)}: {len(b)} halfspaces")
