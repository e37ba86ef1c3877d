// Writes the seed corpus of fuzz_map_file: a few small valid map files (from mapping::make_synthetic_map,
// between them every plane kind and both point-storage modes) and a few nearly valid ones.
// Usage: make_map_seeds OUT_DIR   (the corpus in tests/fuzz/corpus/map_file was made with it)
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>

#include "mapping/geometry/map_geometry.hpp"
#include "mapping/mapfile/map_file.hpp"
#include "tests/fuzz/checksum_fixup.hpp"
#include "tests/support/synthetic_map.hpp"

namespace {

namespace mp = topomap::mapping;

mp::TopoMap boxes(int columns, int ray_planes, int extra_points) {
  mp::SyntheticMapOptions options;
  options.columns = columns;
  options.ray_planes = ray_planes;
  options.extra_points = extra_points;
  options.drift_yaw_rad = 0.02;
  options.box_half_m = {5.0, 5.0, 1.5};
  return mp::make_synthetic_map(options);
}

/// Two boxes cut by ray planes; polytope 0 also gets a facet, an axis and a fixed plane through far
/// points (redundant, so the geometry stays valid, but every reference kind is in the file).
mp::TopoMap every_plane_kind() {
  mp::TopoMap map = boxes(2, 3, 0);
  mp::Keyframe& kf = map.keyframes[0];
  const auto first = static_cast<std::uint32_t>(kf.points_local.size());
  kf.points_local.insert(kf.points_local.end(),
                         {{20.0, 0.0, -1.0}, {20.0, 1.0, 0.0}, {20.0, 0.0, 1.0}, {0.0, 0.0, 9.0}});
  mp::PlaneRef facet;
  facet.kind = mp::PlaneRef::Kind::facet;
  facet.normal_refs = {mp::PointRef{0, first}, mp::PointRef{0, first + 1}, mp::PointRef{0, first + 2}};
  facet.offset_ref = mp::PointRef{0, first + 1};
  mp::PlaneRef axis;
  axis.kind = mp::PlaneRef::Kind::axis;
  axis.box_face = 5;
  axis.offset_ref = mp::PointRef{0, first + 3};
  mp::PlaneRef fixed;
  fixed.kind = mp::PlaneRef::Kind::fixed;
  fixed.fixed_normal_local = Eigen::Vector3d(0.6, 0.0, 0.8);
  fixed.offset_ref = mp::PointRef{0, first + 3};
  mp::MapPolytope& p = map.polytopes[0];
  p.planes.insert(p.planes.end(), {facet, axis, fixed});
  mp::rebuild_polytope(map, p, mp::PoseSet::optimised);
  return map;
}

/// Writes the seed and says whether it loads, so that the valid and the nearly valid ones are known to be so.
void write(const std::string& dir, const std::string& name, const std::string& bytes) {
  std::ofstream(dir + "/" + name, std::ios::binary) << bytes;
  std::string outcome = "loads";
  try {
    mp::decode_map(bytes, name);
  } catch (const std::exception& e) {
    outcome = e.what();
  }
  std::printf("%s/%s: %zu bytes: %s\n", dir.c_str(), name.c_str(), bytes.size(), outcome.c_str());
}

/// Where the data section starts (the first keyframe record).
std::size_t data_begin(const std::string& bytes) {
  std::uint32_t length = 0;
  std::memcpy(&length, bytes.data() + mp::map_file::kHeaderLengthAt, sizeof length);
  return (mp::map_file::kPreambleBytes + length + 7) / 8 * 8;
}

template <typename T>
std::string patched(std::string bytes, std::size_t offset, T value) {
  std::memcpy(bytes.data() + offset, &value, sizeof value);
  return bytes;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const std::string box = mp::encode_map(boxes(1, 0, 0));
  const std::string rays = mp::encode_map(boxes(2, 4, 2));
  const std::string kinds = mp::encode_map(every_plane_kind(), {true});
  write(dir, "box.topomap", box);
  write(dir, "two_boxes_rays.topomap", rays);
  write(dir, "every_plane_kind_all_points.topomap", kinds);
  // Nearly valid: the decoder must say what is wrong and where.
  write(dir, "truncated.topomap", rays.substr(0, rays.size() / 2));
  write(dir, "version_3.topomap", patched<std::uint32_t>(box, mp::map_file::kVersionAt, 3));
  write(dir, "nan_time.topomap",
        topomap::fuzz::with_fixed_checksums(
            patched(kinds, data_begin(kinds) + 24, std::numeric_limits<double>::quiet_NaN())));
  return 0;
}
