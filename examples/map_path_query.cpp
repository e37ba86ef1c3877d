// Load a map written by `topomap build` and ask for a collision-free path through its free space.
//
//   map_path_query MAP.topomap X1 Y1 Z1 X2 Y2 Z2
//
// Points are in the map's world frame (the lidar frame of the sequence's first pose), metres. The path is
// a polyline whose segment k lies inside polytope k of the chain, so by convexity every point of it is in
// measured free space; the polytopes are printed with their halfspaces for a trajectory optimiser.
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "mapping/mapfile/map_file.hpp"
#include "mapping/query/map_query.hpp"

namespace mp = topomap::mapping;

int main(int argc, char** argv) {
  if (argc != 8) {
    std::fprintf(stderr, "usage: %s MAP X1 Y1 Z1 X2 Y2 Z2\n", argv[0]);
    return 2;
  }
  try {
    const mp::TopoMap map = mp::load_map(argv[1]);
    const mp::MapIndex index(map);
    const Eigen::Vector3d from(std::atof(argv[2]), std::atof(argv[3]), std::atof(argv[4]));
    const Eigen::Vector3d to(std::atof(argv[5]), std::atof(argv[6]), std::atof(argv[7]));
    std::printf("%s: %zu keyframes, %zu polytopes, %zu overlap edges\n", argv[1], map.keyframes.size(),
                map.polytopes.size(), map.edges.size());
    const mp::FreePath path = index.path(from, to);
    if (!path.found) {
      std::printf("no free path: %s\n", path.reason.c_str());
      return 3;
    }
    std::printf("path of %.2f m through %zu polytopes\n", path.length_m, path.polytopes.size());
    for (const Eigen::Vector3d& w : path.waypoints)
      std::printf("waypoint %.3f %.3f %.3f\n", w.x(), w.y(), w.z());
    for (mp::PolytopeId id : path.polytopes) {
      const mp::MapPolytope& p = map.polytopes[id];
      std::printf("polytope %u: %lld halfspaces (world frame, n.x <= b)\n", static_cast<unsigned>(id),
                  static_cast<long long>(p.A_world.rows()));
      for (Eigen::Index k = 0; k < p.A_world.rows(); ++k)
        std::printf("  %.6f %.6f %.6f %.6f\n", p.A_world(k, 0), p.A_world(k, 1), p.A_world(k, 2),
                    p.b_world(k));
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
