"""topomap: convex point-free polytopes from point clouds and topological maps of free space.

    polytope(points, query, box=None, margin=0.0, mode="paper", star_cells=0, relax=True,
             turn=True, split=True) -> Polytope
    Map.load(path) -> Map: info(), contains(x), path(a, b), connected(i, j), polytope(id)
    build(sequence_dir, out_dir, config=None, progress=None, poses=None) -> metrics dict

Units are metres; points are (N, 3) float64 NumPy arrays. Bad input raises ValueError, unreadable or
malformed files topomap.IoError (a subclass of OSError), with the messages of the topomap program.
See docs/api.md.
"""

from ._topomap import IoError, Map, MapPolytope, Path, Polytope, __version__, build, polytope

__all__ = ["IoError", "Map", "MapPolytope", "Path", "Polytope", "__version__", "build", "polytope"]
