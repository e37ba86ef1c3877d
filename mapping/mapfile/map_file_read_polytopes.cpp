// Decoding and validating the polytopes of a map file: records, their ranges into the sub-blocks,
// references into the keyframes, unit normals, and a non-empty interior.
#include <cmath>

#include "mapping/mapfile/map_file_reader.hpp"

namespace topomap::mapping::map_file {

namespace {
constexpr double kUnitTolerance = 1e-6;  ///< on |normal| - 1
const char* const kRangeNames[5] = {"box points", "source keyframes", "star vertices", "planes", "vertices"};
}  // namespace

PointRef Decoder::point_ref(ByteReader& r, const TopoMap& map, const MapPolytope& p,
                            const Where& where) const {
  const std::size_t start = r.offset();
  PointRef ref;
  ref.keyframe = r.u32();
  ref.index = r.u32();
  const bool ok = ref.is_box() ? ref.index < p.box_points_local.size()
                               : ref.keyframe < map.keyframes.size() &&
                                     ref.index < map.keyframes[ref.keyframe].points_local.size();
  if (!ok) {
    fail(start, where,
         ref.is_box()
             ? "box point " + std::to_string(ref.index) + " out of range (" +
                   std::to_string(p.box_points_local.size()) + " box points)"
             : "point (" + std::to_string(ref.keyframe) + ", " + std::to_string(ref.index) +
                   ") out of range (" + std::to_string(map.keyframes.size()) + " keyframes" +
                   (ref.keyframe < map.keyframes.size()
                        ? ", that one has " +
                              std::to_string(map.keyframes[ref.keyframe].points_local.size()) + " points)"
                        : ")"));
  }
  return ref;
}

void Decoder::read_polytopes(TopoMap& map) {
  // Halfspaces are read with the plane ranges (no range of their own), so their count is checked here.
  if (blocks_[kHalfspaces].records != blocks_[kPlaneRefs].records) {
    fail(blocks_[kHalfspaces].begin, "block halfspaces",
         "has " + std::to_string(blocks_[kHalfspaces].records) + " records for " +
             std::to_string(blocks_[kPlaneRefs].records) + " plane references: one halfspace per plane");
  }
  for_each_record(kPolytopes, "polytope", map.polytopes,
                  [&](MapPolytope& p, ByteReader& r, const Where& where, std::size_t start) {
                    p.id = record_id(r, start, where);
                    p.anchor = r.u32();
                    if (p.anchor >= map.keyframes.size()) {
                      fail(start + 4, where,
                           "anchor keyframe " + std::to_string(p.anchor) + " out of range (" +
                               std::to_string(map.keyframes.size()) + " keyframes)");
                    }
                    p.margin = real(r, where("margin"));
                    if (p.margin < 0.0) fail(start + 8, where, "negative margin");
                    for (Eigen::Vector3d* v : {&p.query_local, &p.box_min_local, &p.box_max_local,
                                               &p.interior_world, &p.aabb_min, &p.aabb_max}) {
                      *v = vector3(r, where("geometry"));
                    }
                    if ((p.box_min_local.array() > p.box_max_local.array()).any())
                      fail(start + 40, where, "box min exceeds box max");
                    if ((p.aabb_min.array() > p.aabb_max.array()).any())
                      fail(start + 112, where, "aabb min exceeds aabb max");
                    p.interior_depth = real(r, where("interior depth"));
                    p.volume_m3 = real(r, where("volume"));
                    if (!(p.interior_depth > 0.0) || !(p.volume_m3 > 0.0)) {
                      fail(start + 160, where,
                           "empty polytope (depth " + std::to_string(p.interior_depth) + " m, volume " +
                               std::to_string(p.volume_m3) + " m^3)");
                    }
                    std::array<std::uint64_t, 5> counts{};
                    for (std::size_t range = 0; range < 5; ++range) {
                      const std::size_t at = r.offset();
                      const Block block = kPolytopeRanges[range];
                      const std::uint64_t first = r.u64();
                      counts[range] = r.u64();
                      if (first != next_record_[block] || counts[range] > blocks_[block].records - first) {
                        fail(at, where,
                             std::string(kRangeNames[range]) + " [" + std::to_string(first) + ", +" +
                                 std::to_string(counts[range]) + ") are not the next records of block " +
                                 kBlockNames[block] + " (expected first " +
                                 std::to_string(next_record_[block]) + ", block has " +
                                 std::to_string(blocks_[block].records) + ")");
                      }
                    }
                    read_polytope_parts(map, p, counts, where);
                    check_polytope_geometry(p, start, where);
                  });
  for (const Block block : kPolytopeRanges) {
    if (next_record_[block] != blocks_[block].records) {
      fail(blocks_[block].begin, std::string("block ") + kBlockNames[block],
           "holds records no polytope owns");
    }
  }
  next_record_[kHalfspaces] = next_record_[kPlaneRefs];
}

void Decoder::read_polytope_parts(const TopoMap& map, MapPolytope& p,
                                  const std::array<std::uint64_t, 5>& counts, const Where& where) {
  auto take = [&](std::size_t range) {
    const Block block = kPolytopeRanges[range];
    ByteReader reader = records(block, next_record_[block], counts[range]);
    next_record_[block] += counts[range];
    return reader;
  };
  ByteReader box = take(0);
  p.box_points_local.resize(counts[0]);
  for (Eigen::Vector3d& v : p.box_points_local) v = vector3(box, where("box point"));
  ByteReader sources = take(1);
  p.source_keyframes.resize(counts[1]);
  for (KeyframeId& id : p.source_keyframes) {
    id = sources.u32();
    if (id >= map.keyframes.size()) fail(sources.offset() - 4, where, "source keyframe out of range");
  }
  ByteReader star = take(2);
  p.star_vertices.resize(counts[2]);
  for (PointRef& ref : p.star_vertices) ref = point_ref(star, map, p, where("star vertex"));
  const std::uint64_t first_plane = next_record_[kPlaneRefs];
  ByteReader planes = take(3);
  ByteReader halfspaces = records(kHalfspaces, first_plane, counts[3]);
  p.planes.resize(counts[3]);
  p.A_world.resize(static_cast<Eigen::Index>(counts[3]), 3);
  p.b_world.resize(static_cast<Eigen::Index>(counts[3]));
  for (std::size_t k = 0; k < p.planes.size(); ++k) {
    const Where at = where.at("plane", k);
    PlaneRef& plane = p.planes[k];
    const std::size_t start = planes.offset();
    const std::uint8_t kind = planes.u8(), face = planes.u8(), at_margin = planes.u8(),
                       reserved = planes.u8();
    if (kind > 4) fail(start, at, "plane kind " + std::to_string(kind) + " is not 0..4");
    plane.kind = static_cast<PlaneRef::Kind>(kind);
    const bool uses_face = plane.kind == PlaneRef::Kind::box || plane.kind == PlaneRef::Kind::axis;
    if (uses_face && face > 5) fail(start + 1, at, "box face " + std::to_string(face) + " is not 0..5");
    if (at_margin > 1 || reserved != 0) fail(start + 2, at, "flag bytes must be 0 or 1, then 0");
    plane.box_face = face;
    plane.offset_at_margin = at_margin == 1;
    std::array<PointRef, 4> refs{};
    for (PointRef& ref : refs) {
      ref.keyframe = planes.u32();
      ref.index = planes.u32();
    }
    plane.normal_refs = {refs[0], refs[1], refs[2]};
    plane.offset_ref = refs[3];
    plane.fixed_normal_local = vector3(planes, at("fixed normal"));
    if (plane.kind == PlaneRef::Kind::fixed &&
        std::abs(plane.fixed_normal_local.norm() - 1.0) > kUnitTolerance) {
      fail(planes.offset() - 24, at,
           "fixed normal has length " + std::to_string(plane.fixed_normal_local.norm()));
    }
    for (std::size_t slot = 0; slot < 4; ++slot) {  // unused slots may hold anything (written as 0, 0)
      const bool used = slot < 3 ? plane.kind == PlaneRef::Kind::facet : offset_ref_used(plane);
      ByteReader at_slot(bytes_, start + 4 + 8 * slot, start + 12 + 8 * slot, name_);
      if (used) point_ref(at_slot, map, p, at("reference", slot));
    }
    const Eigen::Vector3d n = vector3(halfspaces, at("normal"));
    if (std::abs(n.norm() - 1.0) > kUnitTolerance) {
      fail(halfspaces.offset() - 24, at, "normal has length " + std::to_string(n.norm()) + ", not 1");
    }
    p.A_world.row(static_cast<Eigen::Index>(k)) = n.transpose();
    p.b_world(static_cast<Eigen::Index>(k)) = real(halfspaces, at("offset"));
  }
  ByteReader vertices = take(4);
  p.vertices_world.resize(counts[4]);
  for (Eigen::Vector3d& v : p.vertices_world) v = vector3(vertices, where("vertex"));
}

void Decoder::check_polytope_geometry(const MapPolytope& p, std::size_t record_offset, const Where& where) {
  if (p.planes.size() < 4 || p.vertices_world.size() < 4) {
    fail(record_offset + 176, where,
         "needs at least 4 planes and 4 vertices (has " + std::to_string(p.planes.size()) + " and " +
             std::to_string(p.vertices_world.size()) + ")");
  }
  const double scale = 1.0 + p.interior_world.norm();
  const Eigen::VectorXd interior_slack = p.b_world - p.A_world * p.interior_world;
  if (interior_slack.minCoeff() < p.interior_depth - 1e-6 * scale) {
    fail(record_offset + 88, where,
         "interior point is not inside the halfspaces by its depth (empty polytope?)");
  }
  for (const Eigen::Vector3d& v : p.vertices_world) {
    if (!p.contains(v, 1e-6 * (1.0 + v.norm())))
      fail(record_offset + 240, where, "a vertex lies outside the halfspaces");
    if ((v.array() < p.aabb_min.array() - 1e-9 * scale).any() ||
        (v.array() > p.aabb_max.array() + 1e-9 * scale).any()) {
      fail(record_offset + 112, where, "a vertex lies outside the bounding box");
    }
  }
}

}  // namespace topomap::mapping::map_file
