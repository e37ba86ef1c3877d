#pragma once
/// \file
/// Helpers for the map tests: a small hand-made map with every kind of plane, and field-by-field comparison.

#include <gtest/gtest.h>

#include "mapping/geometry/map_geometry.hpp"
#include "tests/support/synthetic_map.hpp"

namespace topomap::mapping::testing {

/// 3 x 2 serpentine of boxes cut by ray planes, with odometry drift; polytope 0 also gets a facet plane and
/// an axis plane through far keyframe points (redundant, but exercising every reference kind).
inline TopoMap small_map() {
  SyntheticMapOptions options;
  options.columns = 3;
  options.rows = 2;
  options.ray_planes = 8;
  options.extra_points = 12;
  options.drift_yaw_rad = 0.02;
  TopoMap map = make_synthetic_map(options);
  Keyframe& kf = map.keyframes[0];
  const auto first = static_cast<std::uint32_t>(kf.points_local.size());
  kf.points_local.insert(kf.points_local.end(),
                         {{20.0, 0.0, -1.0}, {20.0, 1.0, 0.0}, {20.0, 0.0, 1.0}, {0.0, 0.0, 9.0}});
  MapPolytope& p = map.polytopes[0];
  PlaneRef facet;
  facet.kind = PlaneRef::Kind::facet;
  facet.normal_refs = {PointRef{0, first}, PointRef{0, first + 1}, PointRef{0, first + 2}};
  facet.offset_ref = PointRef{0, first + 1};
  PlaneRef axis;
  axis.kind = PlaneRef::Kind::axis;
  axis.box_face = 5;
  axis.offset_ref = PointRef{0, first + 3};
  p.planes.push_back(facet);
  p.planes.push_back(axis);
  rebuild_polytope(map, p, PoseSet::optimised);
  return map;
}

inline void expect_same_vectors(const std::vector<Eigen::Vector3d>& a,
                                const std::vector<Eigen::Vector3d>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << "element " << i;
}

inline void expect_same_map(const TopoMap& a, const TopoMap& b) {
  EXPECT_EQ(a.source, b.source);
  EXPECT_EQ(a.configuration_yaml, b.configuration_yaml);
  ASSERT_EQ(a.keyframes.size(), b.keyframes.size());
  for (std::size_t k = 0; k < a.keyframes.size(); ++k) {
    const Keyframe &x = a.keyframes[k], &y = b.keyframes[k];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.frame_index, y.frame_index);
    EXPECT_EQ(x.time, y.time);
    EXPECT_EQ(x.T_world_keyframe.matrix(), y.T_world_keyframe.matrix());
    EXPECT_EQ(x.T_world_keyframe_odometry.matrix(), y.T_world_keyframe_odometry.matrix());
    expect_same_vectors(x.points_local, y.points_local);
  }
  ASSERT_EQ(a.polytopes.size(), b.polytopes.size());
  for (std::size_t k = 0; k < a.polytopes.size(); ++k) {
    const MapPolytope &x = a.polytopes[k], &y = b.polytopes[k];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.anchor, y.anchor);
    EXPECT_EQ(x.query_local, y.query_local);
    EXPECT_EQ(x.box_min_local, y.box_min_local);
    EXPECT_EQ(x.box_max_local, y.box_max_local);
    EXPECT_EQ(x.margin, y.margin);
    expect_same_vectors(x.box_points_local, y.box_points_local);
    EXPECT_EQ(x.source_keyframes, y.source_keyframes);
    EXPECT_EQ(x.star_vertices, y.star_vertices);
    ASSERT_EQ(x.planes.size(), y.planes.size());
    for (std::size_t i = 0; i < x.planes.size(); ++i) {
      EXPECT_EQ(x.planes[i].kind, y.planes[i].kind);
      EXPECT_EQ(x.planes[i].box_face, y.planes[i].box_face);
      EXPECT_EQ(x.planes[i].normal_refs, y.planes[i].normal_refs);
      EXPECT_EQ(x.planes[i].offset_ref, y.planes[i].offset_ref);
      EXPECT_EQ(x.planes[i].offset_at_margin, y.planes[i].offset_at_margin);
    }
    EXPECT_EQ(x.A_world, y.A_world);
    EXPECT_EQ(x.b_world, y.b_world);
    expect_same_vectors(x.vertices_world, y.vertices_world);
    EXPECT_EQ(x.interior_world, y.interior_world);
    EXPECT_EQ(x.interior_depth, y.interior_depth);
    EXPECT_EQ(x.volume_m3, y.volume_m3);
    EXPECT_EQ(x.aabb_min, y.aabb_min);
    EXPECT_EQ(x.aabb_max, y.aabb_max);
  }
  ASSERT_EQ(a.edges.size(), b.edges.size());
  for (std::size_t k = 0; k < a.edges.size(); ++k) {
    EXPECT_EQ(a.edges[k].i, b.edges[k].i);
    EXPECT_EQ(a.edges[k].j, b.edges[k].j);
    EXPECT_EQ(a.edges[k].depth, b.edges[k].depth);
    EXPECT_EQ(a.edges[k].point_world, b.edges[k].point_world);
  }
}

}  // namespace topomap::mapping::testing
