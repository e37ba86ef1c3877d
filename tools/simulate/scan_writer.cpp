#include "tools/simulate/scan_writer.hpp"

#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "io/cloud_file.hpp"
#include "io/kitti_sequence.hpp"

namespace topomap::simulate {

namespace {
constexpr std::uint64_t kFrameStreamBase = 1000000;  // world and odometry streams use small ids
}

ScanWriter::ScanWriter(std::vector<const Bvh*> meshes, std::vector<std::uint32_t> mesh_of_frame,
                       LidarModel lidar, std::uint64_t seed, std::string out_dir)
    : meshes_(std::move(meshes)),
      mesh_of_frame_(std::move(mesh_of_frame)),
      lidar_(std::move(lidar)),
      directions_lidar_(lidar_.ray_directions()),
      seed_(seed),
      out_dir_(std::move(out_dir)) {}

io::PointCloud ScanWriter::scan(std::size_t frame, const Eigen::Isometry3d& T_world_lidar) const {
  Rng rng = Rng::stream(seed_, kFrameStreamBase + frame);
  if (frame >= mesh_of_frame_.size() || mesh_of_frame_[frame] >= meshes_.size()) {
    throw std::out_of_range("simulate: frame " + std::to_string(frame) + " has no world mesh (" +
                            std::to_string(mesh_of_frame_.size()) + " frames, " +
                            std::to_string(meshes_.size()) + " meshes)");
  }
  return cast_scan(*meshes_[mesh_of_frame_[frame]], lidar_, directions_lidar_, T_world_lidar, rng);
}

ScanTotals ScanWriter::write_all(const io::Poses& T_world_lidar, unsigned threads,
                                 const std::function<void(std::size_t, std::size_t)>& progress) const {
  ScanTotals totals;
  totals.threads = threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::atomic<std::size_t> points{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto work = [&] {
    for (std::size_t i = next++; i < T_world_lidar.size() && !failed; i = next++) {
      try {
        const io::PointCloud cloud = scan(i, T_world_lidar[i]);
        io::write_kitti_bin(io::scan_path(out_dir_, i), cloud);
        points += cloud.points.size();
        ++done;
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> workers;
  for (unsigned t = 0; t < totals.threads; ++t) workers.emplace_back(work);
  const auto start = std::chrono::steady_clock::now();
  auto last_report = start;
  while (done < T_world_lidar.size() && !failed) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const auto now = std::chrono::steady_clock::now();
    if (now - last_report >= std::chrono::milliseconds(500)) {
      progress(done, T_world_lidar.size());
      last_report = now;
    }
  }
  for (std::thread& worker : workers) worker.join();
  if (error) std::rethrow_exception(error);
  progress(done, T_world_lidar.size());
  totals.points = points;
  return totals;
}

void remove_scans_from(const std::string& dir, std::size_t count) {
  namespace fs = std::filesystem;
  const fs::path velodyne = fs::path(dir) / "velodyne";
  std::error_code error;
  if (!fs::is_directory(velodyne, error)) return;
  for (const fs::directory_entry& entry : fs::directory_iterator(velodyne)) {
    const std::string stem = entry.path().stem().string();
    const bool numbered = entry.path().extension() == ".bin" && stem.size() == 6 &&
                          stem.find_first_not_of("0123456789") == std::string::npos;
    if (numbered && std::stoul(stem) >= count) fs::remove(entry.path());
  }
}

}  // namespace topomap::simulate
