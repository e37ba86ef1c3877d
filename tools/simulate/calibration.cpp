// KITTI odometry calibration of sequences 00-02, the simulator's default sensor set-up.
#include <Eigen/SVD>

#include "tools/simulate/trajectory.hpp"

namespace topomap::simulate {

namespace {

Eigen::Matrix<double, 3, 4> row_major(const double (&v)[12]) {
  Eigen::Matrix<double, 3, 4> m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = v[4 * r + c];
  return m;
}

}  // namespace

io::Calibration kitti00_calibration() {
  // Values of the published KITTI odometry calib.txt for sequences 00-02.
  const double p0[12] = {718.856, 0, 607.1928, 0, 0, 718.856, 185.2157, 0, 0, 0, 1, 0};
  const double p1[12] = {718.856, 0, 607.1928, -386.1448, 0, 718.856, 185.2157, 0, 0, 0, 1, 0};
  const double p2[12] = {718.856,  0,          607.1928, 45.38225, 0, 718.856,
                         185.2157, -0.1130887, 0,        0,        1, 0.003779761};
  const double p3[12] = {718.856,  0,        607.1928, -337.2877, 0, 718.856,
                         185.2157, 2.369057, 0,        0,         1, 0.004915215};
  const double tr[12] = {4.276802385584e-04,  -9.999672484946e-01, -8.084491683471e-03, -1.198459927713e-02,
                         -7.210626507497e-03, 8.081198471645e-03,  -9.999413164504e-01, -5.403984729748e-02,
                         9.999738645903e-01,  4.859485810390e-04,  -7.206933692422e-03, -2.921968648686e-01};
  io::Calibration calib;
  calib.P[0] = row_major(p0);
  calib.P[1] = row_major(p1);
  calib.P[2] = row_major(p2);
  calib.P[3] = row_major(p3);
  calib.T_cam0_velo.matrix().topRows<3>() = row_major(tr);
  // The published rotation is orthonormal only to ~1e-7 (13 printed digits of a rounded matrix); the
  // nearest rotation makes Tr * Tr^-1 exact, so poses survive the camera <-> lidar round trip unchanged.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(calib.T_cam0_velo.linear(),
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  calib.T_cam0_velo.linear() = svd.matrixU() * svd.matrixV().transpose();
  return calib;
}

}  // namespace topomap::simulate
