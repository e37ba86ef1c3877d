#include "mapping/pipeline/frame_source.hpp"

#include <stdexcept>

namespace topomap::mapping {

KittiFrameSource::KittiFrameSource(const io::KittiSequence& sequence, std::size_t first, std::size_t last)
    : sequence_(sequence), next_(first), last_(last) {
  if (first > last || last >= sequence.size())
    throw std::invalid_argument("frames " + std::to_string(first) + ".." + std::to_string(last) +
                                " are not in " + sequence.directory() + " (it has " +
                                std::to_string(sequence.size()) + " frames)");
}

KittiFrameSource::KittiFrameSource(const io::KittiSequence& sequence)
    : KittiFrameSource(sequence, 0, sequence.size() == 0 ? 0 : sequence.size() - 1) {}

std::optional<std::size_t> KittiFrameSource::frames_left() const {
  return next_ <= last_ ? last_ - next_ + 1 : 0;
}

std::optional<std::size_t> KittiFrameSource::advance() {
  if (next_ > last_) return std::nullopt;
  current_ = next_++;
  return current_;
}

std::string KittiFrameSource::label() const {
  return "frame " + std::to_string(current_) + " (" + sequence_.scan_path(current_) + ")";
}

io::Frame KittiFrameSource::read() {
  return sequence_.read(current_);
}

void FrameQueue::push(io::Frame frame) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) throw std::logic_error("FrameQueue::push after close()");
    frame.index = pushed_++;
    frames_.push_back(std::move(frame));
  }
  ready_.notify_one();
}

void FrameQueue::close() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  ready_.notify_all();
}

std::optional<std::size_t> FrameQueue::advance() {
  std::unique_lock<std::mutex> lock(mutex_);
  ready_.wait(lock, [this] { return closed_ || woken_ || !frames_.empty(); });
  if (woken_ || frames_.empty()) return std::nullopt;
  current_ = std::move(frames_.front());
  frames_.pop_front();
  current_index_ = current_->index;
  return current_index_;
}

std::string FrameQueue::label() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return "frame " + std::to_string(current_index_);
}

void FrameQueue::wake() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    woken_ = true;
  }
  ready_.notify_all();
}

io::Frame FrameQueue::read() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!current_) throw std::logic_error("FrameQueue::read before advance()");
  io::Frame frame = std::move(*current_);
  current_.reset();
  return frame;
}

}  // namespace topomap::mapping
