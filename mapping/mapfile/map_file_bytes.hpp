#pragma once
/// \file
/// Little-endian byte writing and bounds-checked reading for the map file, and its block checksum.

#include <cstdint>
#include <cstring>
#include <string>

#include "io/error.hpp"

namespace topomap::mapping::map_file {

/// 64-bit checksum of a block (docs/formats.md): over 8-byte little-endian words w (the tail zero-padded),
/// h = rotl(h ^ w, 29) * 0x9E3779B97F4A7C15 from h = 0x243F6A8885A308D3, then h ^ byte count.
std::uint64_t checksum(const char* data, std::size_t bytes);

class ByteWriter {
 public:
  void u8(std::uint8_t v) { out_.push_back(static_cast<char>(v)); }
  void u32(std::uint32_t v) { little_endian(v); }
  void u64(std::uint64_t v) { little_endian(v); }
  void f64(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    u64(bits);
  }
  void bytes(const std::string& s) { out_ += s; }
  void pad_to(std::size_t alignment) {
    while (out_.size() % alignment != 0) u8(0);
  }
  std::size_t size() const { return out_.size(); }
  std::string& data() { return out_; }

 private:
  template <typename T>
  void little_endian(T v) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
    char bytes[sizeof(T)];
    std::memcpy(bytes, &v, sizeof(T));
    out_.append(bytes, sizeof(T));
#else
    for (std::size_t k = 0; k < sizeof(T); ++k) u8(static_cast<std::uint8_t>(v >> (8 * k)));
#endif
  }
  std::string out_;
};

/// Reads a range of a byte string; running past its end throws io::IoError at the offending byte.
class ByteReader {
 public:
  /// A non-empty range reaching past the end of `data` is an error at once: need() checks only `end`.
  ByteReader(const std::string& data, std::size_t begin, std::size_t end, const std::string& file)
      : data_(data), offset_(begin), end_(end), file_(file) {
    if (end > begin && end > data.size()) {
      throw io::IoError::at_byte(file, begin,
                                 "record range [" + std::to_string(begin) + ", " + std::to_string(end) +
                                     ") runs past the end of the file (" + std::to_string(data.size()) +
                                     " bytes)");
    }
  }

  std::uint8_t u8() {
    need(1);
    return static_cast<std::uint8_t>(data_[offset_++]);
  }
  std::uint32_t u32() { return little_endian<std::uint32_t>(); }
  std::uint64_t u64() { return little_endian<std::uint64_t>(); }
  double f64() {
    const std::uint64_t bits = u64();
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  std::size_t offset() const { return offset_; }
  const std::string& file() const { return file_; }

 private:
  template <typename T>
  T little_endian() {
    need(sizeof(T));
    T v = 0;
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
    std::memcpy(&v, data_.data() + offset_, sizeof(T));
#else
    for (std::size_t k = 0; k < sizeof(T); ++k)
      v |= static_cast<T>(static_cast<std::uint8_t>(data_[offset_ + k])) << (8 * k);
#endif
    offset_ += sizeof(T);
    return v;
  }
  void need(std::size_t n) const {
    if (end_ - offset_ < n) {
      throw io::IoError::at_byte(file_, offset_,
                                 "file ends inside a record (" + std::to_string(n) + " bytes needed, " +
                                     std::to_string(end_ - offset_) + " left)");
    }
  }
  const std::string& data_;
  std::size_t offset_, end_;
  const std::string& file_;
};

}  // namespace topomap::mapping::map_file
