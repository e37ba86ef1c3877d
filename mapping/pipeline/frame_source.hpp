#pragma once
/// \file
/// Where `MapBuilder::run` takes its frames from: a KITTI-format folder read one scan at a time, or frames
/// the caller pushes from another thread as a sensor delivers them (`FrameQueue`). A frame's `index` is its
/// position in the source (the frame number of messages, trajectories and keyframes).

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>
#include <string>

#include "io/kitti_sequence.hpp"

namespace topomap::mapping {

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// How many frames are left, when known (the total of the progress callback); nullopt for a live source.
  virtual std::optional<std::size_t> frames_left() const = 0;
  /// Moves to the next frame and returns its position, or nullopt when there is none (the end of the
  /// sequence; a closed queue). May block (a queue waiting for the sensor).
  virtual std::optional<std::size_t> advance() = 0;
  /// The frame `advance` moved to, for messages: "frame 3 (SEQ/velodyne/000003.bin)" or "frame 3".
  virtual std::string label() const = 0;
  /// Reads the frame `advance` moved to: cloud in the lidar frame (metres), time (s), pose if known.
  /// Throws io::IoError for a frame that cannot be read (the builder skips it, counted and named).
  virtual io::Frame read() = 0;
  /// Called by `MapBuilder::request_stop` (from any thread): a source blocked in `advance` returns
  /// nullopt at once. Nothing to do for a source that never blocks.
  virtual void wake() {}
};

/// Frames `first`..`last` (inclusive positions) of a KITTI-format sequence, read one at a time. The
/// sequence must outlive the source.
class KittiFrameSource : public FrameSource {
 public:
  /// Throws std::invalid_argument when the range is empty or outside the sequence.
  KittiFrameSource(const io::KittiSequence& sequence, std::size_t first, std::size_t last);
  /// The whole sequence.
  explicit KittiFrameSource(const io::KittiSequence& sequence);

  std::optional<std::size_t> frames_left() const override;
  std::optional<std::size_t> advance() override;
  std::string label() const override;
  io::Frame read() override;

 private:
  const io::KittiSequence& sequence_;
  std::size_t next_, last_;
  std::size_t current_ = 0;
};

/// Frames pushed by a producer thread (a sensor driver) while `MapBuilder::run` consumes them on
/// another; `close()` ends the run once the frames pushed before it are processed. Thread-safe.
class FrameQueue : public FrameSource {
 public:
  /// Adds a frame at the next position (0, 1, ...); `frame.index` is overwritten with it.
  void push(io::Frame frame);
  /// No more frames: `advance` returns nullopt once the queue is empty. Pushing after it throws.
  void close();

  std::optional<std::size_t> frames_left() const override { return std::nullopt; }
  std::optional<std::size_t> advance() override;
  std::string label() const override;
  io::Frame read() override;
  void wake() override;

 private:
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<io::Frame> frames_;
  std::optional<io::Frame> current_;
  std::size_t current_index_ = 0;
  std::size_t pushed_ = 0;
  bool closed_ = false, woken_ = false;
};

}  // namespace topomap::mapping
