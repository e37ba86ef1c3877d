#pragma once
/// \file
/// Rigid registration of two clouds (PCL's GICP or point-to-point ICP), for loop verification and for
/// odometry when a sequence has no poses. PCL stays inside registration.cpp.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "mapping/config/config.hpp"

namespace topomap::mapping {

struct RegistrationOptions {
  RegistrationMethod method = RegistrationMethod::gicp;
  double max_correspondence = 2.0;  ///< metres
  int max_iterations = 50;
  double voxel_size = 0.5;  ///< both clouds are downsampled to this first, metres
};

struct RegistrationResult {
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
  bool converged = false;
  double fitness = 0.0;  ///< mean squared distance of source points to their nearest target point, m^2
  std::size_t source_points = 0, target_points = 0;
};

/// Finds T_target_source aligning `source` onto `target`, starting from `guess`.
RegistrationResult register_clouds(const std::vector<Eigen::Vector3d>& source,
                                   const std::vector<Eigen::Vector3d>& target, const Eigen::Isometry3d& guess,
                                   const RegistrationOptions& options);

}  // namespace topomap::mapping
