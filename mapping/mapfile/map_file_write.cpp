// Encoding a map into its file bytes (deterministic) and writing them atomically.
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "mapping/mapfile/map_file.hpp"
#include "mapping/mapfile/map_file_bytes.hpp"
#include "mapping/mapfile/map_file_layout.hpp"

namespace topomap::mapping {

namespace {

using namespace map_file;
constexpr std::uint32_t kDropped = 0xFFFFFFFFu;

/// Which keyframe points are stored, and their index in the file (kDropped when not stored).
struct PointSelection {
  std::vector<std::vector<std::uint32_t>> file_index;  ///< per keyframe, per in-memory point
  std::vector<std::vector<std::uint32_t>> stored;      ///< per keyframe, the in-memory indices kept, in order
};

void check_ref(const TopoMap& map, const MapPolytope& p, const PointRef& ref) {
  const bool ok = ref.is_box() ? ref.index < p.box_points_local.size()
                               : ref.keyframe < map.keyframes.size() &&
                                     ref.index < map.keyframes[ref.keyframe].points_local.size();
  if (!ok) {
    throw std::invalid_argument("encode_map: polytope " + std::to_string(p.id) + " references (" +
                                std::to_string(ref.keyframe) + ", " + std::to_string(ref.index) +
                                "), which is not in the map");
  }
}

/// Calls f(ref) for every keyframe point reference of p (star vertices and used plane references).
template <typename F>
void for_each_point_ref(const MapPolytope& p, F&& f) {
  for (const PointRef& ref : p.star_vertices) f(ref);
  for (const PlaneRef& plane : p.planes) for_each_used_ref(plane, f);
}

void check_map(const TopoMap& map) {
  for (std::size_t k = 0; k < map.keyframes.size(); ++k) {
    if (map.keyframes[k].id != k)
      throw std::invalid_argument("encode_map: keyframe id differs from its position");
  }
  for (std::size_t k = 0; k < map.polytopes.size(); ++k) {
    const MapPolytope& p = map.polytopes[k];
    if (p.id != k) throw std::invalid_argument("encode_map: polytope id differs from its position");
    if (p.anchor >= map.keyframes.size()) throw std::invalid_argument("encode_map: anchor not in the map");
    if (static_cast<std::size_t>(p.A_world.rows()) != p.planes.size() ||
        static_cast<std::size_t>(p.b_world.size()) != p.planes.size()) {
      throw std::invalid_argument("encode_map: polytope " + std::to_string(k) +
                                  " has A, b and planes of different sizes");
    }
    for_each_point_ref(p, [&](const PointRef& ref) { check_ref(map, p, ref); });
  }
}

PointSelection select_points(const TopoMap& map, bool all_points) {
  PointSelection selection;
  for (const Keyframe& kf : map.keyframes)
    selection.file_index.emplace_back(kf.points_local.size(), all_points ? 0u : kDropped);
  for (const MapPolytope& p : map.polytopes) {
    for_each_point_ref(p, [&](const PointRef& ref) {
      if (!ref.is_box()) selection.file_index[ref.keyframe][ref.index] = 0;
    });
  }
  for (auto& indices : selection.file_index) {
    selection.stored.emplace_back();
    std::uint32_t next = 0;
    for (std::uint32_t i = 0; i < indices.size(); ++i) {
      if (indices[i] == kDropped) continue;
      indices[i] = next++;
      selection.stored.back().push_back(i);
    }
  }
  return selection;
}

void put_vector(ByteWriter& w, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) w.f64(v(i));
}

void put_pose(ByteWriter& w, const Eigen::Isometry3d& T) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) w.f64(T.matrix()(r, c));
}

void put_ref(ByteWriter& w, const PointRef& ref, const PointSelection& selection) {
  w.u32(ref.keyframe);
  w.u32(ref.is_box() ? ref.index : selection.file_index[ref.keyframe][ref.index]);
}

struct Blocks {
  std::array<ByteWriter, kBlockCount> data;
  std::array<std::uint64_t, kBlockCount> records{};
  ByteWriter& add(Block b) {
    ++records[b];
    return data[b];
  }
};

void put_keyframes(const TopoMap& map, const PointSelection& selection, Blocks& blocks) {
  for (const Keyframe& kf : map.keyframes) {
    ByteWriter& w = blocks.add(kKeyframes);
    const std::vector<std::uint32_t>& stored = selection.stored[kf.id];
    w.u32(kf.id);
    w.u32(static_cast<std::uint32_t>(stored.size()));
    w.u64(kf.frame_index);
    w.u64(blocks.records[kPoints]);
    w.f64(kf.time);
    put_pose(w, kf.T_world_keyframe_odometry);
    put_pose(w, kf.T_world_keyframe);
    for (const std::uint32_t i : stored) put_vector(blocks.add(kPoints), kf.points_local[i]);
  }
}

void put_polytope(const MapPolytope& p, const PointSelection& selection, Blocks& blocks) {
  ByteWriter& w = blocks.add(kPolytopes);
  w.u32(p.id);
  w.u32(p.anchor);
  w.f64(p.margin);
  for (const Eigen::Vector3d* v :
       {&p.query_local, &p.box_min_local, &p.box_max_local, &p.interior_world, &p.aabb_min, &p.aabb_max}) {
    put_vector(w, *v);
  }
  w.f64(p.interior_depth);
  w.f64(p.volume_m3);
  const std::array<std::size_t, 5> counts = {p.box_points_local.size(), p.source_keyframes.size(),
                                             p.star_vertices.size(), p.planes.size(),
                                             p.vertices_world.size()};
  for (std::size_t r = 0; r < counts.size(); ++r) {
    w.u64(blocks.records[kPolytopeRanges[r]]);
    w.u64(counts[r]);
  }
  for (const Eigen::Vector3d& v : p.box_points_local) put_vector(blocks.add(kBoxPoints), v);
  for (const KeyframeId k : p.source_keyframes) blocks.add(kSourceKeyframes).u32(k);
  for (const PointRef& ref : p.star_vertices) put_ref(blocks.add(kStarVertices), ref, selection);
  for (std::size_t k = 0; k < p.planes.size(); ++k) {
    const PlaneRef& plane = p.planes[k];
    ByteWriter& pw = blocks.add(kPlaneRefs);
    pw.u8(static_cast<std::uint8_t>(plane.kind));
    pw.u8(static_cast<std::uint8_t>(plane.box_face));
    pw.u8(plane.offset_at_margin ? 1 : 0);
    pw.u8(0);
    // Unused slots are written as (0, 0) without re-indexing: keyframe 0 may have no point 0 at all.
    std::array<PointRef, 4> refs{};
    std::array<bool, 4> used{};
    std::size_t slot = 0;
    for_each_used_ref(plane, [&](const PointRef& ref) {
      const std::size_t at = plane.kind == PlaneRef::Kind::facet ? slot++ : 3;
      refs[at] = ref;
      used[at] = true;
    });
    for (std::size_t s = 0; s < refs.size(); ++s) {
      if (used[s]) {
        put_ref(pw, refs[s], selection);
      } else {
        pw.u32(0);
        pw.u32(0);
      }
    }
    put_vector(pw, plane.fixed_normal_local);
    ByteWriter& hw = blocks.add(kHalfspaces);
    put_vector(hw, p.A_world.row(static_cast<Eigen::Index>(k)).transpose());
    hw.f64(p.b_world(static_cast<Eigen::Index>(k)));
  }
  for (const Eigen::Vector3d& v : p.vertices_world) put_vector(blocks.add(kVertices), v);
}

void put_edges(const TopoMap& map, Blocks& blocks) {
  for (const OverlapEdge& e : map.edges) {
    ByteWriter& w = blocks.add(kEdges);
    w.u32(e.i);
    w.u32(e.j);
    w.f64(e.depth);
    put_vector(w, e.point_world);
  }
}

std::string hex64(std::uint64_t v) {
  static const char* digits = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, v >>= 4) s[static_cast<std::size_t>(i)] = digits[v & 15u];
  return s;
}

}  // namespace

std::string encode_map(const TopoMap& map, const MapSaveOptions& options) {
  check_map(map);
  const PointSelection selection = select_points(map, options.all_points);
  Blocks blocks;
  put_keyframes(map, selection, blocks);
  for (const MapPolytope& p : map.polytopes) put_polytope(p, selection, blocks);
  put_edges(map, blocks);

  nlohmann::json header = {{"format", "topomap-map"},
                           {"version", kMapFileVersion},
                           {"source", map.source},
                           {"configuration_yaml", map.configuration_yaml},
                           {"points_stored", options.all_points ? "all" : "referenced"},
                           {"blocks", nlohmann::json::array()}};
  std::uint64_t offset = 0;
  for (int b = 0; b < kBlockCount; ++b) {
    const std::string& data = blocks.data[b].data();
    header["blocks"].push_back({{"name", kBlockNames[b]},
                                {"offset", offset},
                                {"bytes", data.size()},
                                {"records", blocks.records[b]},
                                {"record_bytes", kRecordBytes[b]},
                                {"checksum", hex64(checksum(data.data(), data.size()))}});
    offset += (data.size() + kAlignment - 1) / kAlignment * kAlignment;
  }
  const std::string text = header.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  ByteWriter file;
  file.bytes(std::string(kMagic, sizeof kMagic));
  file.u32(kMapFileVersion);
  file.u32(static_cast<std::uint32_t>(text.size()));
  file.u64(checksum(text.data(), text.size()));
  file.bytes(text);
  file.pad_to(kAlignment);
  for (ByteWriter& block : blocks.data) {
    file.bytes(block.data());
    file.pad_to(kAlignment);
  }
  return std::move(file.data());
}

}  // namespace topomap::mapping
