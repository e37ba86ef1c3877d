#pragma once
/// \file
/// The map file's blocks and record sizes (docs/formats.md), shared by its writer and reader.

#include <array>
#include <cstddef>
#include <cstdint>

#include "mapping/model/map_polytope.hpp"

namespace topomap::mapping::map_file {

constexpr char kMagic[8] = {'T', 'O', 'P', 'O', 'M', 'A', 'P', '\n'};
/// Version 2 (written): magic, u32 version, u32 header length H, u64 checksum of the H header bytes.
constexpr std::size_t kPreambleBytes = 24;
/// Version 1 (still read): magic, u32 version, u32 header length; its header has no checksum.
constexpr std::size_t kPreambleBytesV1 = 16;
constexpr std::uint32_t kOldestReadableVersion = 1;
/// Byte offsets of the preamble's fields.
constexpr std::size_t kVersionAt = 8, kHeaderLengthAt = 12, kHeaderChecksumAt = 16;
constexpr std::size_t kAlignment = 8;  ///< the data section and every block start on 8 bytes

/// Blocks in file order, with the bytes of one record.
enum Block : int {
  kKeyframes,
  kPoints,
  kPolytopes,
  kBoxPoints,
  kSourceKeyframes,
  kStarVertices,
  kPlaneRefs,
  kHalfspaces,
  kVertices,
  kEdges,
  kBlockCount
};
constexpr std::array<const char*, kBlockCount> kBlockNames = {
    "keyframes",     "points",     "polytopes",  "box_points", "source_keyframes",
    "star_vertices", "plane_refs", "halfspaces", "vertices",   "edges"};
constexpr std::array<std::size_t, kBlockCount> kRecordBytes = {
    224,  // keyframe: u32 id, u32 point count, u64 frame index, u64 first point, f64 time, 2 x f64[12] poses
    24,   // point: f64 x, y, z (keyframe frame)
    256,  // polytope: u32 id, u32 anchor, f64 margin, 6 x f64[3], f64 depth, f64 volume, 5 x (u64, u64)
          // ranges
    24,   // box point: f64[3] (anchor frame)
    4,    // source keyframe: u32
    8,    // star vertex: u32 keyframe, u32 index
    60,   // plane ref: u8 kind, u8 box face, u8 offset_at_margin, u8 0, 4 x (u32 keyframe, u32 index),
          // f64[3] fixed normal (anchor frame; zero unless kind is fixed)
    32,   // halfspace: f64 nx, ny, nz, b (world)
    24,   // vertex: f64[3] (world)
    40};  // edge: u32 i, u32 j, f64 depth, f64[3] point (world)

/// The polytope's sub-blocks, in the order of its five ranges.
constexpr std::array<Block, 5> kPolytopeRanges = {kBoxPoints, kSourceKeyframes, kStarVertices, kPlaneRefs,
                                                  kVertices};

/// Whether the plane's offset_ref is a point it is built from (a ray needs it for its normal).
inline bool offset_ref_used(const PlaneRef& plane) {
  return plane.kind == PlaneRef::Kind::ray || (plane.kind != PlaneRef::Kind::box && !plane.offset_at_margin);
}

/// Calls f(ref) for every reference the plane's kind uses (unused slots are stored as (0, 0)).
template <typename F>
void for_each_used_ref(const PlaneRef& plane, F&& f) {
  if (plane.kind == PlaneRef::Kind::facet) {
    for (const PointRef& ref : plane.normal_refs) f(ref);
  }
  if (offset_ref_used(plane)) f(plane.offset_ref);
}

}  // namespace topomap::mapping::map_file
