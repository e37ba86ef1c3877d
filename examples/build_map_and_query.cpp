// Build a map from a KITTI-format folder through the library (no program, no files written), reporting
// progress, then ask for a free-space path from the first keyframe to the last one.
//
//   build_map_and_query SEQUENCE_DIR
//
// The folder is as `topomap build` reads it (velodyne/NNNNNN.bin, poses.txt or registration odometry,
// calib.txt, times.txt). Positions are in the map's world frame (the lidar frame of the first pose), metres.
#include <cstdio>
#include <exception>

#include "io/kitti_sequence.hpp"
#include "mapping/pipeline/frame_source.hpp"
#include "mapping/pipeline/map_builder.hpp"
#include "mapping/query/map_query.hpp"

namespace mp = topomap::mapping;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s SEQUENCE_DIR\n", argv[0]);
    return 2;
  }
  try {
    const topomap::io::KittiSequence sequence(argv[1]);
    mp::BuildCallbacks callbacks;
    callbacks.progress = [](const mp::BuildProgress& p) {
      if (p.finished || p.frames_done % 20 == 0)
        std::printf("progress: frame %zu of %zu, %zu keyframes, %zu polytopes, %zu loops, %.1f s\n",
                    p.frames_done, p.frames_total.value_or(0), p.keyframes, p.polytopes, p.loops,
                    p.elapsed_s);
    };
    callbacks.skipped = [](const std::string& why) { std::fprintf(stderr, "skipped %s\n", why.c_str()); };
    mp::MapBuilder builder(mp::MappingConfig{}, callbacks);
    mp::KittiFrameSource source(sequence);
    builder.run(source);
    builder.finish();
    const mp::TopoMap& map = builder.map();
    if (map.polytopes.empty()) {
      std::fprintf(stderr, "%s\n", builder.why_no_polytope(argv[1]).c_str());
      return 1;
    }
    std::printf("map: %zu keyframes, %zu polytopes, %zu overlap edges\n", map.keyframes.size(),
                map.polytopes.size(), map.edges.size());

    const mp::MapIndex index(map);
    const Eigen::Vector3d from = map.keyframes.front().T_world_keyframe.translation();
    const Eigen::Vector3d to = map.keyframes.back().T_world_keyframe.translation();
    const mp::FreePath path = index.path(from, to);
    if (!path.found) {
      std::printf("no free path: %s\n", path.reason.c_str());
      return 3;
    }
    std::printf("path of %.2f m through %zu polytopes from (%.2f %.2f %.2f) to (%.2f %.2f %.2f)\n",
                path.length_m, path.polytopes.size(), from.x(), from.y(), from.z(), to.x(), to.y(), to.z());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
