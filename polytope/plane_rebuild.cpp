#include "polytope/plane_rebuild.hpp"

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

namespace topomap::polytope {

RebuildStatus rebuild_plane(const PlacedPlaneSource& source, const Eigen::Vector3d& query, double margin,
                            Eigen::Vector3d& n, double& offset) {
  Eigen::Vector3d normal = source.normal;
  switch (source.kind) {
    case PlaneSource::Kind::box:
      n = normal;
      offset = source.offset_at_margin ? n.dot(query) + margin : source.box_offset;
      return RebuildStatus::ok;
    case PlaneSource::Kind::facet: {
      const auto& t = source.triangle;
      normal = (t[1] - t[0]).cross(t[2] - t[0]);
      if (!(normal.norm() > kMinNormalLength)) return RebuildStatus::degenerate_triangle;
      normal.normalize();
      if (normal.dot((t[0] + t[1] + t[2]) / 3.0 - query) < 0.0) normal = -normal;
      break;
    }
    case PlaneSource::Kind::ray:
      normal = source.through - query;
      if (!(normal.norm() > kMinNormalLength)) return RebuildStatus::ray_at_query;
      normal.normalize();
      break;
    case PlaneSource::Kind::axis:
    case PlaneSource::Kind::fixed:
      break;
  }
  n = normal;
  offset = source.offset_at_margin ? n.dot(query) + margin : n.dot(source.through);
  return RebuildStatus::ok;
}

Eigen::Vector3d box_face_normal(int face) {
  if (face < 0 || face > 5) throw std::out_of_range("box face " + std::to_string(face) + " is not in 0..5");
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  n(face / 2) = face % 2 == 0 ? -1.0 : 1.0;
  return n;
}

}  // namespace topomap::polytope
