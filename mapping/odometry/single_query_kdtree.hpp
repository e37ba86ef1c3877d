#pragma once
/// \file
/// Internal, included by registration.cpp only (PCL and FLANN headers): the k-d tree GICP searches in.
///
/// PCL's pcl::search::KdTree answers every single-point k-nearest query through FLANN's batch knnSearch,
/// which opens an OpenMP parallel region per call: one thread, yet a team start and a futex wake each
/// time. GICP makes one such query per point for the covariances and one per point and iteration for the
/// correspondences; on simulated KITTI 00 with its loop verifications that cost about a tenth of the run's
/// CPU time (perf: libgomp and the futex syscalls under flann::NNIndex::knnSearch). This tree builds the
/// same FLANN index (a single k-d tree, leaves of at most 15 points, over the cloud's finite points, as
/// pcl::KdTreeFLANN does) and answers a single query with its findNeighbors directly: the same exact search
/// with the same result set, so the same neighbours in the same order, without the parallel region.

#include <pcl/common/point_tests.h>
#include <pcl/point_cloud.h>
#include <pcl/search/kdtree.h>

#include <flann/algorithms/dist.h>
#include <flann/algorithms/kdtree_single_index.h>
#include <flann/util/result_set.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <vector>

namespace topomap::mapping::detail {

template <typename PointT>
class SingleQueryKdTree : public pcl::search::KdTree<PointT> {
 public:
  using Base = pcl::search::KdTree<PointT>;
  using typename Base::PointCloudConstPtr;
  using IndicesConstPtr = pcl::IndicesConstPtr;

  /// Indexes the finite points of `cloud` (those `indices` lists when it is given, else all of them).
  void setInputCloud(const PointCloudConstPtr& cloud,
                     const IndicesConstPtr& indices = IndicesConstPtr()) override {
    this->input_ = cloud;
    this->indices_ = indices;
    xyz_.clear();
    ids_.clear();
    const auto add = [&](pcl::index_t i) {
      const PointT& p = (*cloud)[static_cast<std::size_t>(i)];
      if (!pcl::isFinite(p)) return;
      xyz_.insert(xyz_.end(), {p.x, p.y, p.z});
      ids_.push_back(i);
    };
    if (indices) {  // as pcl::KdTreeFLANN: given indices, even none, are the points searched
      for (const pcl::index_t i : *indices) add(i);
    } else {
      for (std::size_t i = 0; i < cloud->size(); ++i) add(static_cast<pcl::index_t>(i));
    }
    index_.reset();
    if (ids_.empty()) return;
    index_ = std::make_unique<Index>(flann::Matrix<float>(xyz_.data(), ids_.size(), 3),
                                     flann::KDTreeSingleIndexParams(kLeafSize));
    index_->buildIndex();
  }

  /// The min(k, indexed points) nearest points to `point`, nearest first; squared distances (m^2).
  int nearestKSearch(const PointT& point, int k, pcl::Indices& k_indices,
                     std::vector<float>& k_sqr_distances) const override {
    const std::size_t n = index_ ? std::min(static_cast<std::size_t>(std::max(k, 0)), ids_.size()) : 0;
    k_indices.resize(n);
    k_sqr_distances.resize(n);
    if (n == 0) return 0;
    // FLANN's knnSearch keeps up to kHeapThreshold neighbours in a sorted array, more in a heap; the two
    // order equally distant neighbours differently, so the same choice is made here.
    if (n > kHeapThreshold)
      search<flann::KNNResultSet2<float>>(point, n, k_sqr_distances);
    else
      search<flann::KNNSimpleResultSet<float>>(point, n, k_sqr_distances);
    for (std::size_t j = 0; j < n; ++j) k_indices[j] = ids_[nearest_[j]];
    return static_cast<int>(n);
  }

  /// Not used by GICP; refused rather than answered from an index that was never built.
  int radiusSearch(const PointT&, double, pcl::Indices&, std::vector<float>&,
                   unsigned int = 0) const override {
    throw std::logic_error("SingleQueryKdTree: radius search is not implemented");
  }

 private:
  using Index = flann::KDTreeSingleIndex<flann::L2_Simple<float>>;
  static constexpr int kLeafSize = 15;                ///< as pcl::KdTreeFLANN builds its index
  static constexpr std::size_t kHeapThreshold = 250;  ///< FLANN's KNN_HEAP_THRESHOLD

  /// The n nearest to `point` into nearest_ (index positions) and `distances`, with FLANN's ResultSet.
  template <typename ResultSet>
  void search(const PointT& point, std::size_t n, std::vector<float>& distances) const {
    ResultSet result(n);
    const float query[3] = {point.x, point.y, point.z};
    index_->findNeighbors(result, query, search_params_);
    nearest_.resize(n);
    result.copy(nearest_.data(), distances.data(), n, this->sorted_results_);
  }
  std::vector<float> xyz_;         ///< the indexed points, x y z each
  std::vector<pcl::index_t> ids_;  ///< their indices into the input cloud
  std::unique_ptr<Index> index_;
  /// Unlimited checks and no approximation: exact search, as pcl::KdTreeFLANN's default (eps 0).
  flann::SearchParams search_params_{-1, 0.0f};
  mutable std::vector<std::size_t> nearest_;  ///< scratch of the last query
};

}  // namespace topomap::mapping::detail
