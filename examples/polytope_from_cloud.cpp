// One convex free polytope from one point cloud, printed as halfspaces: the smallest use of topomap.
//
//   polytope_from_cloud CLOUD [X Y Z]
//
// CLOUD is any cloud topomap reads (.bin KITTI scan, .xyz, .pcd, .ply); the query point (default the
// origin, the sensor of a scan) is in the cloud's frame, metres. The polytope {x : A x <= b} contains the
// query, no point of the cloud lies strictly inside it, and it is bounded by the default 20 m box around
// the query. Each output line is one halfspace "nx ny nz b": the unit normal n and the offset b of n.x <= b.
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "io/cloud_file.hpp"
#include "polytope/observation.hpp"
#include "polytope/polytope.hpp"

namespace poly = topomap::polytope;

int main(int argc, char** argv) {
  if (argc != 2 && argc != 5) {
    std::fprintf(stderr, "usage: %s CLOUD [X Y Z]\n", argv[0]);
    return 2;
  }
  try {
    const topomap::io::PointCloud cloud = topomap::io::read_cloud(argv[1]);
    const Eigen::Vector3d query =
        argc == 5 ? Eigen::Vector3d(std::atof(argv[2]), std::atof(argv[3]), std::atof(argv[4]))
                  : Eigen::Vector3d::Zero();
    // A cloud that saw nothing around the query would give a box-sized polytope of unmeasured space.
    const poly::ObservationRule rule;
    const std::string unseen =
        poly::why_unobserved(poly::observe(cloud.points, query, rule.near_range_m), rule);
    if (!unseen.empty()) {
      std::fprintf(stderr, "%s: observed too little around the query: %s\n", argv[1], unseen.c_str());
      return 1;
    }
    poly::Options options;
    options.box.min = query - Eigen::Vector3d::Constant(10.0);
    options.box.max = query + Eigen::Vector3d::Constant(10.0);
    const poly::Polytope p = poly::generate(cloud.points, query, options);
    std::printf("# %zu halfspaces, volume %.3f m^3, largest inscribed ball %.3f m at %.3f %.3f %.3f\n",
                p.plane_count(), p.volume(), p.interior_depth, p.interior_point.x(), p.interior_point.y(),
                p.interior_point.z());
    for (Eigen::Index k = 0; k < p.A.rows(); ++k)
      std::printf("%.9f %.9f %.9f %.9f\n", p.A(k, 0), p.A(k, 1), p.A(k, 2), p.b(k));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
