#include "mapping/pipeline/polytope_factory.hpp"

#include <stdexcept>
#include <unordered_map>

#include "mapping/geometry/map_geometry.hpp"
#include "polytope/polytope.hpp"

namespace topomap::mapping {

namespace {

/// The generator's input: the anchor's raw points, then neighbour keyframes' points, all in the anchor
/// frame; `origin` says where each came from (for raw points, keyframe = anchor and the raw index).
struct GeneratorInput {
  std::vector<Eigen::Vector3d> points;
  std::vector<PointRef> origin;
  std::size_t n_raw = 0;
  bool raw_is_points_local = false;  ///< the "raw" points are the anchor's points_local themselves
};

GeneratorInput gather(const TopoMap& map, KeyframeId anchor, const std::vector<Eigen::Vector3d>& scan_local,
                      const MappingConfig& config) {
  GeneratorInput in;
  auto in_box = [&](const Eigen::Vector3d& p) {
    return (p.array() >= config.box_min.array()).all() && (p.array() <= config.box_max.array()).all();
  };
  for (std::size_t i = 0; i < scan_local.size(); ++i) {
    const Eigen::Vector3d& p = scan_local[i];
    if (!in_box(p) || p.norm() < config.min_point_range) continue;
    in.points.push_back(p);
    in.origin.push_back({anchor, static_cast<std::uint32_t>(i)});
  }
  in.n_raw = in.points.size();
  const Eigen::Isometry3d T_anchor_world = map.keyframes.at(anchor).T_world_keyframe.inverse();
  const int first = std::max(0, static_cast<int>(anchor) - config.neighbour_keyframes);
  for (int k = first; k < static_cast<int>(anchor); ++k) {
    const Keyframe& kf = map.keyframes[static_cast<std::size_t>(k)];
    const Eigen::Isometry3d T_anchor_kf = T_anchor_world * kf.T_world_keyframe;
    for (std::size_t i = 0; i < kf.points_local.size(); ++i) {
      const Eigen::Vector3d p = T_anchor_kf * kf.points_local[i];
      if (!in_box(p) || p.norm() < config.min_point_range) continue;
      in.points.push_back(p);
      in.origin.push_back({kf.id, static_cast<std::uint32_t>(i)});
    }
  }
  return in;
}

/// Maps generator references to map references; raw scan points that are referenced join the anchor's
/// points_local (once each).
class RefTranslator {
 public:
  RefTranslator(const GeneratorInput& in, Keyframe& anchor) : in_(in), anchor_(anchor) {}

  PointRef operator()(const polytope::PointRef& ref) {
    if (ref.kind == polytope::PointRef::Kind::box) return {PointRef::kBoxPoint, ref.index};
    if (ref.index >= in_.n_raw || in_.raw_is_points_local) return in_.origin.at(ref.index);
    auto [it, inserted] =
        raw_to_local_.try_emplace(ref.index, static_cast<std::uint32_t>(anchor_.points_local.size()));
    if (inserted) anchor_.points_local.push_back(in_.points[ref.index]);
    return {anchor_.id, it->second};
  }

 private:
  const GeneratorInput& in_;
  Keyframe& anchor_;
  std::unordered_map<std::uint32_t, std::uint32_t> raw_to_local_;
};

PlaneRef::Kind translate(polytope::PlaneSource::Kind kind) {
  using K = polytope::PlaneSource::Kind;
  switch (kind) {
    case K::box:
      return PlaneRef::Kind::box;
    case K::facet:
      return PlaneRef::Kind::facet;
    case K::axis:
      return PlaneRef::Kind::axis;
    case K::ray:
      return PlaneRef::Kind::ray;
    case K::fixed:
      return PlaneRef::Kind::fixed;
  }
  throw std::logic_error("polytope: unknown plane kind");
}

PlaneRef translate(const polytope::PlaneSource& source, RefTranslator& tr) {
  PlaneRef plane;
  plane.kind = translate(source.kind);
  plane.box_face = source.box_face;
  plane.offset_at_margin = source.offset_at_margin;
  plane.fixed_normal_local = source.fixed_normal;  // the generator's input frame is the anchor frame
  if (source.kind == polytope::PlaneSource::Kind::facet) {
    for (int k = 0; k < 3; ++k)
      plane.normal_refs[static_cast<std::size_t>(k)] = tr(source.normal_refs[static_cast<std::size_t>(k)]);
  }
  if (source.kind != polytope::PlaneSource::Kind::box && !source.offset_at_margin) {
    plane.offset_ref = tr(source.offset_ref);
  }
  return plane;
}

}  // namespace

namespace {

bool generate_into(TopoMap& map, KeyframeId anchor, const GeneratorInput& in, const MappingConfig& config,
                   PolytopeId id, MapPolytope& out, PolytopeFailure& failure) {
  polytope::Options options;
  options.box.min = config.box_min;
  options.box.max = config.box_max;
  options.margin = config.robot_radius;
  options.mode = config.polytope_mode;
  options.radius_factor = config.polytope_radius_factor;
  options.relax = config.polytope_relax;
  options.turn = config.polytope_turn;
  options.split = config.polytope_split;
  polytope::Polytope result;
  try {
    result = polytope::generate(in.points, Eigen::Vector3d::Zero(), options);
  } catch (const std::invalid_argument& e) {
    failure.reason = e.what();
    return false;
  }
  Keyframe& kf = map.keyframes.at(anchor);
  RefTranslator translate_ref(in, kf);
  out = MapPolytope();
  out.id = id;
  out.anchor = anchor;
  out.box_min_local = config.box_min;
  out.box_max_local = config.box_max;
  out.margin = config.robot_radius;
  out.box_points_local = result.box_points;
  out.source_keyframes.push_back(anchor);
  for (int k = std::max(0, static_cast<int>(anchor) - config.neighbour_keyframes);
       k < static_cast<int>(anchor); ++k)
    out.source_keyframes.push_back(static_cast<KeyframeId>(k));
  for (const auto& ref : result.star_vertices) out.star_vertices.push_back(translate_ref(ref));
  for (const auto& source : result.plane_sources) out.planes.push_back(translate(source, translate_ref));
  // The derived geometry comes from the references, exactly as after any later deformation.
  rebuild_polytope(map, out, PoseSet::optimised);
  return true;
}

}  // namespace

bool make_polytope(TopoMap& map, KeyframeId anchor, const std::vector<Eigen::Vector3d>& scan_local,
                   const MappingConfig& config, MapPolytope& out, PolytopeFailure& failure) {
  const GeneratorInput in = gather(map, anchor, scan_local, config);
  return generate_into(map, anchor, in, config, static_cast<PolytopeId>(map.polytopes.size()), out, failure);
}

bool regenerate_polytope(TopoMap& map, PolytopeId id, const MappingConfig& config, PolytopeFailure& failure) {
  const KeyframeId anchor = map.polytopes.at(id).anchor;
  GeneratorInput in = gather(map, anchor, map.keyframes.at(anchor).points_local, config);
  in.raw_is_points_local = true;
  MapPolytope rebuilt;
  if (!generate_into(map, anchor, in, config, id, rebuilt, failure)) return false;
  map.polytopes[id] = std::move(rebuilt);
  return true;
}

}  // namespace topomap::mapping
