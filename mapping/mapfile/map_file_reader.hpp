#pragma once
/// \file
/// Decoding and validation of a map file (internal to map_file_read*.cpp, which link nlohmann_json). Every
/// check that fails throws io::IoError with the byte offset of the offending field, or the JSON pointer of a
/// header field.

#include <Eigen/Geometry>
#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mapping/mapfile/map_file_bytes.hpp"
#include "mapping/mapfile/map_file_layout.hpp"
#include "mapping/model/topo_map.hpp"

namespace topomap::mapping::map_file {

/// A place in the map such as "polytope 3 plane 5 offset", put into words only when a message needs it
/// (building strings for every field would dominate the load time).
struct Where {
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  const char* owner = "";
  std::size_t index = kNone;
  const char* part = nullptr;
  std::size_t part_index = kNone;
  const char* field = nullptr;
  std::size_t field_index = kNone;

  Where at(const char* p, std::size_t i = kNone) const {
    Where w = *this;
    w.part = p;
    w.part_index = i;
    return w;
  }
  Where operator()(const char* f, std::size_t i = kNone) const {
    Where w = *this;
    w.field = f;
    w.field_index = i;
    return w;
  }
  std::string text() const {
    std::string t = owner;
    const auto add = [&t](const char* name, std::size_t i) {
      if (name != nullptr) t += std::string(t.empty() ? "" : " ") + name;
      if (i != kNone) t += " " + std::to_string(i);
    };
    add(nullptr, index);
    add(part, part_index);
    add(field, field_index);
    return t;
  }
};

class Decoder {
 public:
  Decoder(const std::string& bytes, const std::string& name) : bytes_(bytes), name_(name) {}
  TopoMap run();

 private:
  struct BlockSpan {
    std::size_t begin = 0;  ///< absolute byte offset
    std::uint64_t records = 0;
  };

  void read_header(TopoMap& map);
  /// Throws unless the `bytes` header bytes at `begin` have the checksum `stored` (version 2 on).
  void check_header_checksum(std::uint64_t stored, std::size_t begin, std::size_t bytes) const;
  /// Parses and checks the JSON header of `header_bytes` bytes at `begin`, then the block table.
  void parse_header(TopoMap& map, std::uint32_t version, std::size_t begin, std::size_t header_bytes);
  void read_block_table(const nlohmann::json& blocks);
  void read_keyframes(TopoMap& map);
  void read_polytopes(TopoMap& map);
  void read_polytope_parts(const TopoMap& map, MapPolytope& p, const std::array<std::uint64_t, 5>& counts,
                           const Where& where);
  void check_polytope_geometry(const MapPolytope& p, std::size_t record_offset, const Where& where);
  void read_edges(TopoMap& map);

  /// The prologue of the keyframe, polytope and edge loops: sizes `items` to block b's record count and
  /// calls read(item, reader, where, start) for each record in order, with `where` naming `owner` k and
  /// `start` the record's absolute byte offset.
  template <typename T, typename Read>
  void for_each_record(Block b, const char* owner, std::vector<T>& items, Read read) {
    ByteReader r = records(b, 0, blocks_[b].records);
    items.resize(blocks_[b].records);
    for (std::size_t k = 0; k < items.size(); ++k) {
      const std::size_t start = r.offset();
      read(items[k], r, Where{owner, k}, start);
    }
  }
  /// Reads a record's leading u32 id and fails unless it equals the record's position `where.index`.
  std::uint32_t record_id(ByteReader& r, std::size_t start, const Where& where) const;

  /// A reader over records [first, first + count) of block b.
  ByteReader records(Block b, std::uint64_t first, std::uint64_t count) const;
  double real(ByteReader& r, const Where& where) const;
  Eigen::Vector3d vector3(ByteReader& r, const Where& where) const;
  Eigen::Isometry3d pose(ByteReader& r, const Where& where) const;
  PointRef point_ref(ByteReader& r, const TopoMap& map, const MapPolytope& p, const Where& where) const;
  [[noreturn]] void fail(std::size_t offset, const Where& where, const std::string& message) const {
    fail(offset, where.text(), message);
  }
  [[noreturn]] void fail(std::size_t offset, const std::string& where, const std::string& message) const;
  [[noreturn]] void fail_header(const std::string& pointer, const std::string& message) const;

  const std::string& bytes_;
  const std::string& name_;
  std::size_t data_begin_ = 0;
  std::array<BlockSpan, kBlockCount> blocks_{};
  /// Where the next record of each polytope sub-block must start: ranges tile their blocks in order.
  std::array<std::uint64_t, kBlockCount> next_record_{};
};

}  // namespace topomap::mapping::map_file
