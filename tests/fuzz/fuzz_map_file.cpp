// libFuzzer target: mapping::decode_map (the .topomap map file), through its bytes overload.
// Random mutations almost never keep a block checksum right, and the decoder stops at the first wrong one;
// so the target recomputes the checksums of the mutated input before decoding it (checksum_fixup.hpp),
// letting the fuzzer reach the validation of every record. io::IoError is the documented answer to a bad
// file; anything else is a finding. A map that decodes must be consistent and must survive a save/load.
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/error.hpp"
#include "mapping/mapfile/map_file.hpp"
#include "tests/fuzz/check.hpp"
#include "tests/fuzz/checksum_fixup.hpp"

namespace {

namespace mp = topomap::mapping;
using topomap::fuzz::require;
using topomap::fuzz::require_finite;

bool ref_in_range(const mp::TopoMap& map, const mp::MapPolytope& p, const mp::PointRef& ref) {
  return ref.is_box() ? ref.index < p.box_points_local.size()
                      : ref.keyframe < map.keyframes.size() &&
                            ref.index < map.keyframes[ref.keyframe].points_local.size();
}

void check_keyframes(const mp::TopoMap& map) {
  for (std::size_t k = 0; k < map.keyframes.size(); ++k) {
    const mp::Keyframe& kf = map.keyframes[k];
    require(kf.id == k);
    require_finite(kf.T_world_keyframe.matrix());
    require_finite(kf.T_world_keyframe_odometry.matrix());
    for (const Eigen::Vector3d& p : kf.points_local) require_finite(p);
  }
}

void check_polytope(const mp::TopoMap& map, const mp::MapPolytope& p) {
  require(p.anchor < map.keyframes.size());
  for (const mp::KeyframeId id : p.source_keyframes) require(id < map.keyframes.size());
  for (const mp::PointRef& ref : p.star_vertices) require(ref_in_range(map, p, ref));
  require(static_cast<std::size_t>(p.A_world.rows()) == p.planes.size());
  require(static_cast<std::size_t>(p.b_world.size()) == p.planes.size());
  for (const mp::PlaneRef& plane : p.planes) {
    if (plane.kind == mp::PlaneRef::Kind::facet) {
      for (const mp::PointRef& ref : plane.normal_refs) require(ref_in_range(map, p, ref));
    }
  }
  require_finite(p.A_world);
  require_finite(p.b_world);
  for (const Eigen::Vector3d& v : p.vertices_world) require_finite(v);
  require(p.interior_depth > 0.0 && p.volume_m3 > 0.0);
}

void check_map(const mp::TopoMap& map) {
  check_keyframes(map);
  for (std::size_t k = 0; k < map.polytopes.size(); ++k) {
    require(map.polytopes[k].id == k);
    check_polytope(map, map.polytopes[k]);
  }
  for (const mp::OverlapEdge& e : map.edges) {
    require(e.i < map.polytopes.size() && e.j < map.polytopes.size() && e.i != e.j);
  }
}

/// A map that loads can be saved (encode_map refuses inconsistent maps) and loads again; saving is
/// deterministic, so the second save gives the bytes of the first.
void check_round_trip(const mp::TopoMap& map) {
  try {
    const std::string bytes = mp::encode_map(map, {true});
    require(mp::encode_map(mp::decode_map(bytes, "saved.topomap"), {true}) == bytes);
  } catch (const std::exception&) {
    require(false);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes =
      topomap::fuzz::with_fixed_checksums(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const mp::TopoMap map = mp::decode_map(bytes, "fuzz.topomap");
    check_map(map);
    check_round_trip(map);
  } catch (const topomap::io::IoError&) {
    // A malformed map file, reported as documented.
  }
  return 0;
}
