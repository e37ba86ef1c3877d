#include "polytope/qhull_hull.hpp"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <cstdio>

namespace topomap::polytope {

namespace {

bool run_qhull(const std::vector<Eigen::Vector3d>& points, std::vector<std::array<int, 3>>& triangles,
               std::vector<Eigen::Vector3d>* normals, std::vector<double>* offsets) {
  triangles.clear();
  if (points.size() < 4) return false;
  std::vector<coordT> coords(points.size() * 3);
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) coords[3 * i + k] = points[i][k];
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, stderr);
  char options[] = "qhull Qt Q12";
  const int status =
      qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False, options, nullptr, nullptr);
  if (status == 0) {
    facetT* facet;
    FORALLfacets {
      std::array<int, 3> t{};
      int k = 0;
      vertexT* vertex;
      vertexT** vertexp;
      FOREACHvertex_(facet->vertices) {
        if (k < 3) t[k] = qh_pointid(qh, vertex->point);
        ++k;
      }
      if (k != 3) continue;
      const Eigen::Vector3d n = (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]);
      const Eigen::Vector3d outward(facet->normal[0], facet->normal[1], facet->normal[2]);
      if (n.dot(outward) < 0.0) std::swap(t[1], t[2]);
      triangles.push_back(t);
      if (normals) normals->push_back(outward);
      if (offsets) offsets->push_back(-facet->offset);  // qhull's plane: normal . x + offset = 0
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  return status == 0 && !triangles.empty();
}

}  // namespace

bool qhull_triangles(const std::vector<Eigen::Vector3d>& points, std::vector<std::array<int, 3>>& triangles) {
  return run_qhull(points, triangles, nullptr, nullptr);
}

bool qhull_hull(const std::vector<Eigen::Vector3d>& points, ConvexHull3& hull) {
  std::vector<std::array<int, 3>> triangles;
  std::vector<Eigen::Vector3d> normals;
  std::vector<double> offsets;
  return run_qhull(points, triangles, &normals, &offsets) && hull.adopt(points, triangles, normals, offsets);
}

}  // namespace topomap::polytope
