// Decoding a map file: preamble, JSON header, block table, keyframes and edges (polytopes: next file).
#include <cmath>
#include <cstdio>
#include <cstring>

#include "io/error.hpp"
#include "mapping/map_file.hpp"
#include "mapping/map_file_reader.hpp"

namespace topomap::mapping {

namespace map_file {

namespace {

constexpr double kRotationTolerance = 1e-6;

/// object[key] of the given type; otherwise throws runtime_error "POINTER/KEY: problem".
const nlohmann::json& member(const nlohmann::json& object, const std::string& pointer, const char* key,
                             nlohmann::json::value_t type) {
  const auto found = object.find(key);
  if (found == object.end()) throw std::runtime_error(pointer + "/" + key + ": missing");
  const bool matches = found->type() == type ||
                       (type == nlohmann::json::value_t::number_unsigned && found->is_number_unsigned());
  if (!matches) throw std::runtime_error(pointer + "/" + key + ": has type " + found->type_name());
  return *found;
}

}  // namespace

void Decoder::fail(std::size_t offset, const std::string& where, const std::string& message) const {
  throw io::IoError::at_byte(name_, offset, (where.empty() ? "" : where + ": ") + message);
}

void Decoder::fail_header(const std::string& pointer, const std::string& message) const {
  throw io::IoError(name_, "header " + pointer + ": " + message);
}

ByteReader Decoder::records(Block b, std::uint64_t first, std::uint64_t count) const {
  const std::size_t begin = blocks_[b].begin + first * kRecordBytes[b];
  return ByteReader(bytes_, begin, begin + count * kRecordBytes[b], name_);
}

double Decoder::real(ByteReader& r, const Where& where) const {
  const double v = r.f64();
  if (!std::isfinite(v)) fail(r.offset() - 8, where, "number is not finite (" + std::to_string(v) + ")");
  return v;
}

Eigen::Vector3d Decoder::vector3(ByteReader& r, const Where& where) const {
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v(i) = real(r, where);
  return v;
}

Eigen::Isometry3d Decoder::pose(ByteReader& r, const Where& where) const {
  const std::size_t offset = r.offset();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int row = 0; row < 3; ++row)
    for (int c = 0; c < 4; ++c) T.matrix()(row, c) = real(r, where);
  const Eigen::Matrix3d R = T.linear();
  const double error = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (error > kRotationTolerance || R.determinant() < 0.0) {
    fail(offset, where, "pose is not a rotation (|R^T R - I| = " + std::to_string(error) + ")");
  }
  return T;
}

void Decoder::read_header(TopoMap& map) {
  if (bytes_.size() < kPreambleBytes) {
    fail(bytes_.size(), "",
         "file ends inside the preamble (" + std::to_string(kPreambleBytes) + " bytes needed)");
  }
  if (std::memcmp(bytes_.data(), kMagic, sizeof kMagic) != 0)
    fail(0, "", "not a topomap map file (bad magic)");
  ByteReader preamble(bytes_, 8, kPreambleBytes, name_);
  const std::uint32_t version = preamble.u32();
  if (version != kMapFileVersion) {
    fail(8, "",
         "format version " + std::to_string(version) + ", this build reads version " +
             std::to_string(kMapFileVersion));
  }
  const std::uint32_t header_bytes = preamble.u32();
  if (header_bytes > bytes_.size() - kPreambleBytes) {
    fail(12, "",
         "header length " + std::to_string(header_bytes) + " runs past the end of the file (" +
             std::to_string(bytes_.size()) + " bytes)");
  }
  nlohmann::json header;
  try {
    header = nlohmann::json::parse(bytes_.begin() + kPreambleBytes,
                                   bytes_.begin() + kPreambleBytes + header_bytes);
  } catch (const nlohmann::json::parse_error& e) {
    fail(kPreambleBytes + (e.byte > 0 ? e.byte - 1 : 0), "header",
         std::string("not valid JSON: ") + e.what());
  }
  data_begin_ = (kPreambleBytes + header_bytes + kAlignment - 1) / kAlignment * kAlignment;
  using T = nlohmann::json::value_t;
  try {
    if (!header.is_object()) throw std::runtime_error(": is not an object");
    if (member(header, "", "format", T::string).get<std::string>() != "topomap-map") {
      throw std::runtime_error("/format: is not \"topomap-map\"");
    }
    if (member(header, "", "version", T::number_unsigned).get<std::uint64_t>() != version) {
      throw std::runtime_error("/version: differs from the preamble's version " + std::to_string(version));
    }
    map.source = member(header, "", "source", T::string).get<std::string>();
    map.configuration_yaml = member(header, "", "configuration_yaml", T::string).get<std::string>();
    read_block_table(member(header, "", "blocks", T::array));
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const io::IoError*>(&e) != nullptr) throw;
    const std::string text = e.what();
    const std::size_t colon = text.find(": ");
    fail_header(text.substr(0, colon).empty() ? "/" : text.substr(0, colon), text.substr(colon + 2));
  }
}

void Decoder::read_block_table(const nlohmann::json& blocks) {
  using T = nlohmann::json::value_t;
  if (blocks.size() != kBlockCount) {
    throw std::runtime_error("/blocks: has " + std::to_string(blocks.size()) + " entries, expected " +
                             std::to_string(kBlockCount));
  }
  std::size_t end_of_previous = data_begin_;
  for (int b = 0; b < kBlockCount; ++b) {
    const std::string at = "/blocks/" + std::to_string(b);
    const nlohmann::json& entry = blocks[static_cast<std::size_t>(b)];
    if (!entry.is_object()) throw std::runtime_error(at + ": is not an object");
    if (member(entry, at, "name", T::string).get<std::string>() != kBlockNames[b]) {
      throw std::runtime_error(at + "/name: expected \"" + std::string(kBlockNames[b]) + "\"");
    }
    const auto offset = member(entry, at, "offset", T::number_unsigned).get<std::uint64_t>();
    const auto size = member(entry, at, "bytes", T::number_unsigned).get<std::uint64_t>();
    const auto count = member(entry, at, "records", T::number_unsigned).get<std::uint64_t>();
    if (member(entry, at, "record_bytes", T::number_unsigned).get<std::uint64_t>() != kRecordBytes[b]) {
      throw std::runtime_error(at + "/record_bytes: expected " + std::to_string(kRecordBytes[b]));
    }
    if (size % kRecordBytes[b] != 0 || size / kRecordBytes[b] != count) {
      throw std::runtime_error(at + "/bytes: is not records x record_bytes");
    }
    const std::uint64_t available = bytes_.size() > data_begin_ ? bytes_.size() - data_begin_ : 0;
    if (offset % kAlignment != 0 || offset > available || size > available - offset ||
        data_begin_ + offset < end_of_previous) {
      throw std::runtime_error(
          at + "/offset: block lies outside the file or overlaps the previous one (file has " +
          std::to_string(bytes_.size()) + " bytes: truncated?)");
    }
    const std::string stored = member(entry, at, "checksum", T::string).get<std::string>();
    blocks_[b].begin = data_begin_ + offset;
    blocks_[b].records = count;
    end_of_previous = blocks_[b].begin + size;
    char computed[17];
    std::snprintf(computed, sizeof computed, "%016llx",
                  static_cast<unsigned long long>(checksum(bytes_.data() + blocks_[b].begin, size)));
    if (stored != computed) {
      fail(blocks_[b].begin, std::string("block ") + kBlockNames[b],
           "checksum " + std::string(computed) + " differs from the header's " + stored +
               ": the file is corrupt");
    }
  }
}

void Decoder::read_keyframes(TopoMap& map) {
  ByteReader r = records(kKeyframes, 0, blocks_[kKeyframes].records);
  std::uint64_t next_point = 0;
  map.keyframes.resize(blocks_[kKeyframes].records);
  for (std::size_t k = 0; k < map.keyframes.size(); ++k) {
    const Where where{"keyframe", k};
    Keyframe& kf = map.keyframes[k];
    const std::size_t start = r.offset();
    kf.id = r.u32();
    if (kf.id != k) fail(start, where, "id " + std::to_string(kf.id) + " differs from its position");
    const std::uint32_t count = r.u32();
    kf.frame_index = r.u64();
    const std::uint64_t first = r.u64();
    if (first != next_point || count > blocks_[kPoints].records - first) {
      fail(start + 16, where,
           "points [" + std::to_string(first) + ", +" + std::to_string(count) +
               ") are not the next ones of the points block (expected first " + std::to_string(next_point) +
               ", block has " + std::to_string(blocks_[kPoints].records) + ")");
    }
    next_point += count;
    kf.time = real(r, where("time"));
    kf.T_world_keyframe_odometry = pose(r, where("odometry pose"));
    kf.T_world_keyframe = pose(r, where("optimised pose"));
    ByteReader points = records(kPoints, first, count);
    kf.points_local.resize(count);
    for (Eigen::Vector3d& p : kf.points_local) p = vector3(points, where("point"));
  }
  if (next_point != blocks_[kPoints].records) {
    fail(blocks_[kPoints].begin, "block points", "holds points no keyframe owns");
  }
}

void Decoder::read_edges(TopoMap& map) {
  ByteReader r = records(kEdges, 0, blocks_[kEdges].records);
  map.edges.resize(blocks_[kEdges].records);
  for (std::size_t k = 0; k < map.edges.size(); ++k) {
    const Where where{"edge", k};
    OverlapEdge& e = map.edges[k];
    const std::size_t start = r.offset();
    e.i = r.u32();
    e.j = r.u32();
    if (e.i >= map.polytopes.size() || e.j >= map.polytopes.size() || e.i == e.j) {
      fail(start, where,
           "joins polytopes " + std::to_string(e.i) + " and " + std::to_string(e.j) + " (map has " +
               std::to_string(map.polytopes.size()) + ")");
    }
    e.depth = real(r, where("depth"));
    if (!(e.depth > 0.0)) fail(start + 8, where, "depth " + std::to_string(e.depth) + " is not positive");
    e.point_world = vector3(r, where("point"));
    const double tolerance = 1e-6 * (1.0 + e.point_world.norm());
    if (!map.polytopes[e.i].contains(e.point_world, tolerance) ||
        !map.polytopes[e.j].contains(e.point_world, tolerance)) {
      fail(start + 16, where, "overlap point is not inside both polytopes");
    }
  }
}

TopoMap Decoder::run() {
  TopoMap map;
  read_header(map);
  read_keyframes(map);
  read_polytopes(map);
  read_edges(map);
  return map;
}

}  // namespace map_file

TopoMap decode_map(const std::string& bytes, const std::string& name) {
  return map_file::Decoder(bytes, name).run();
}

}  // namespace topomap::mapping
