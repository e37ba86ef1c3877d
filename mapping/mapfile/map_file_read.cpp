// Decoding a map file: keyframes and edges, and the checks shared by all blocks (header:
// map_file_read_header.cpp, polytopes: map_file_read_polytopes.cpp).
#include <cmath>

#include "io/error.hpp"
#include "mapping/mapfile/map_file.hpp"
#include "mapping/mapfile/map_file_reader.hpp"

namespace topomap::mapping {

namespace map_file {

namespace {

constexpr double kRotationTolerance = 1e-6;

}  // namespace

void Decoder::fail(std::size_t offset, const std::string& where, const std::string& message) const {
  throw io::IoError::at_byte(name_, offset, (where.empty() ? "" : where + ": ") + message);
}

void Decoder::fail_header(const std::string& pointer, const std::string& message) const {
  throw io::IoError(name_, "header " + pointer + ": " + message);
}

ByteReader Decoder::records(Block b, std::uint64_t first, std::uint64_t count) const {
  const std::size_t begin = blocks_[b].begin + first * kRecordBytes[b];
  return ByteReader(bytes_, begin, begin + count * kRecordBytes[b], name_);
}

double Decoder::real(ByteReader& r, const Where& where) const {
  const double v = r.f64();
  if (!std::isfinite(v)) fail(r.offset() - 8, where, "number is not finite (" + std::to_string(v) + ")");
  return v;
}

Eigen::Vector3d Decoder::vector3(ByteReader& r, const Where& where) const {
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v(i) = real(r, where);
  return v;
}

Eigen::Isometry3d Decoder::pose(ByteReader& r, const Where& where) const {
  const std::size_t offset = r.offset();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int row = 0; row < 3; ++row)
    for (int c = 0; c < 4; ++c) T.matrix()(row, c) = real(r, where);
  const Eigen::Matrix3d R = T.linear();
  const double error = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (error > kRotationTolerance || R.determinant() < 0.0) {
    fail(offset, where, "pose is not a rotation (|R^T R - I| = " + std::to_string(error) + ")");
  }
  return T;
}

void Decoder::read_keyframes(TopoMap& map) {
  std::uint64_t next_point = 0;
  for_each_record(kKeyframes, "keyframe", map.keyframes,
                  [&](Keyframe& kf, ByteReader& r, const Where& where, std::size_t start) {
                    kf.id = record_id(r, start, where);
                    const std::uint32_t count = r.u32();
                    kf.frame_index = r.u64();
                    const std::uint64_t first = r.u64();
                    if (first != next_point || count > blocks_[kPoints].records - first) {
                      fail(start + 16, where,
                           "points [" + std::to_string(first) + ", +" + std::to_string(count) +
                               ") are not the next ones of the points block (expected first " +
                               std::to_string(next_point) + ", block has " +
                               std::to_string(blocks_[kPoints].records) + ")");
                    }
                    next_point += count;
                    kf.time = real(r, where("time"));
                    kf.T_world_keyframe_odometry = pose(r, where("odometry pose"));
                    kf.T_world_keyframe = pose(r, where("optimised pose"));
                    ByteReader points = records(kPoints, first, count);
                    kf.points_local.resize(count);
                    for (Eigen::Vector3d& p : kf.points_local) p = vector3(points, where("point"));
                  });
  if (next_point != blocks_[kPoints].records) {
    fail(blocks_[kPoints].begin, "block points", "holds points no keyframe owns");
  }
}

void Decoder::read_edges(TopoMap& map) {
  for_each_record(kEdges, "edge", map.edges,
                  [&](OverlapEdge& e, ByteReader& r, const Where& where, std::size_t start) {
                    e.i = r.u32();
                    e.j = r.u32();
                    if (e.i >= map.polytopes.size() || e.j >= map.polytopes.size() || e.i == e.j) {
                      fail(start, where,
                           "joins polytopes " + std::to_string(e.i) + " and " + std::to_string(e.j) +
                               " (map has " + std::to_string(map.polytopes.size()) + ")");
                    }
                    e.depth = real(r, where("depth"));
                    if (!(e.depth > 0.0))
                      fail(start + 8, where, "depth " + std::to_string(e.depth) + " is not positive");
                    e.point_world = vector3(r, where("point"));
                    const double tolerance = 1e-6 * (1.0 + e.point_world.norm());
                    if (!map.polytopes[e.i].contains(e.point_world, tolerance) ||
                        !map.polytopes[e.j].contains(e.point_world, tolerance)) {
                      fail(start + 16, where, "overlap point is not inside both polytopes");
                    }
                  });
}

std::uint32_t Decoder::record_id(ByteReader& r, std::size_t start, const Where& where) const {
  const std::uint32_t id = r.u32();
  if (id != where.index) fail(start, where, "id " + std::to_string(id) + " differs from its position");
  return id;
}

TopoMap Decoder::run() {
  TopoMap map;
  read_header(map);
  read_keyframes(map);
  read_polytopes(map);
  read_edges(map);
  return map;
}

}  // namespace map_file

TopoMap decode_map(const std::string& bytes, const std::string& name) {
  return map_file::Decoder(bytes, name).run();
}

}  // namespace topomap::mapping
