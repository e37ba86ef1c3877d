// PCL's registration headers are heavy: they are included here only.
#include "mapping/odometry/registration.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>
#include <pcl/registration/icp.h>

#include "mapping/odometry/single_query_kdtree.hpp"
#include "mapping/odometry/voxel_filter.hpp"

namespace topomap::mapping {

namespace {
pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const std::vector<Eigen::Vector3d>& points, double voxel) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : voxel_downsample(points, voxel)) {
    cloud->push_back(
        pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  }
  return cloud;
}
}  // namespace

RegistrationResult register_clouds(const std::vector<Eigen::Vector3d>& source,
                                   const std::vector<Eigen::Vector3d>& target, const Eigen::Isometry3d& guess,
                                   const RegistrationOptions& options) {
  RegistrationResult result;
  result.T_target_source = guess;
  const auto src = to_pcl(source, options.voxel_size);
  const auto tgt = to_pcl(target, options.voxel_size);
  result.source_points = src->size();
  result.target_points = tgt->size();
  constexpr std::size_t kMinPoints = 20;  // fewer cannot constrain six degrees of freedom reliably
  if (src->size() < kMinPoints || tgt->size() < kMinPoints) return result;

  std::unique_ptr<pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>> reg;
  if (options.method == RegistrationMethod::icp) {
    reg = std::make_unique<pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>>();
  } else {
    reg = std::make_unique<pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>>();
    // GICP's many single-point searches without an OpenMP region each (single_query_kdtree.hpp).
    reg->setSearchMethodTarget(std::make_shared<detail::SingleQueryKdTree<pcl::PointXYZ>>());
    reg->setSearchMethodSource(std::make_shared<detail::SingleQueryKdTree<pcl::PointXYZ>>());
  }
  reg->setInputSource(src);
  reg->setInputTarget(tgt);
  reg->setMaxCorrespondenceDistance(options.max_correspondence);
  reg->setMaximumIterations(options.max_iterations);
  reg->setTransformationEpsilon(1e-8);
  reg->setEuclideanFitnessEpsilon(1e-8);
  pcl::PointCloud<pcl::PointXYZ> aligned;
  reg->align(aligned, guess.matrix().cast<float>());
  result.converged = reg->hasConverged();
  Eigen::Matrix4d T = reg->getFinalTransformation().cast<double>();
  result.T_target_source.matrix() = T;
  // Re-orthonormalise: float accumulation leaves the rotation slightly off SO(3).
  result.T_target_source.linear() =
      Eigen::Quaterniond(T.topLeftCorner<3, 3>()).normalized().toRotationMatrix();
  result.fitness = reg->getFitnessScore(options.max_correspondence);
  return result;
}

}  // namespace topomap::mapping
