#pragma once
/// \file
/// Decoding and validation of a map file (internal to map_file_read*.cpp, which link nlohmann_json). Every
/// check that fails throws io::IoError with the byte offset of the offending field, or the JSON pointer of a
/// header field.

#include <Eigen/Geometry>
#include <array>
#include <nlohmann/json.hpp>
#include <string>

#include "mapping/map_file_bytes.hpp"
#include "mapping/map_file_layout.hpp"
#include "mapping/topo_map.hpp"

namespace topomap::mapping::map_file {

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
  void read_block_table(const nlohmann::json& blocks);
  void read_keyframes(TopoMap& map);
  void read_polytopes(TopoMap& map);
  void read_polytope_parts(const TopoMap& map, MapPolytope& p, const std::array<std::uint64_t, 5>& counts,
                           const std::string& where);
  void check_polytope_geometry(const MapPolytope& p, std::size_t record_offset, const std::string& where);
  void read_edges(TopoMap& map);

  /// A reader over records [first, first + count) of block b.
  ByteReader records(Block b, std::uint64_t first, std::uint64_t count) const;
  double real(ByteReader& r, const std::string& where) const;
  Eigen::Vector3d vector3(ByteReader& r, const std::string& where) const;
  Eigen::Isometry3d pose(ByteReader& r, const std::string& where) const;
  PointRef point_ref(ByteReader& r, const TopoMap& map, const MapPolytope& p, const std::string& where) const;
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
