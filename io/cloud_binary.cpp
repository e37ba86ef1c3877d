#include "io/cloud_binary.hpp"

#include <pcl/io/lzf.h>

#include <algorithm>
#include <cstring>
#include <fstream>

#include "io/error.hpp"

namespace topomap::io::detail {

namespace {

/// One value of type `t` at `p` (the file's byte order), as double. 64-bit integers above 2^53 round,
/// far beyond any coordinate.
double load(const char* p, const ScalarType& t, bool big_endian) {
  unsigned char b[8];
  // The header check allows 1, 2, 4 or 8 bytes; the bound is also stated here, for the compiler.
  const std::size_t n = std::min<std::size_t>(t.bytes, sizeof b);
  std::memcpy(b, p, n);
  if (big_endian) std::reverse(b, b + n);
  const auto as = [&](auto v) {
    std::memcpy(&v, b, sizeof v);
    return static_cast<double>(v);
  };
  if (t.kind == 'F') return t.bytes == 4 ? as(float{}) : as(double{});
  if (t.kind == 'I') {
    switch (t.bytes) {
      case 1:
        return as(std::int8_t{});
      case 2:
        return as(std::int16_t{});
      case 4:
        return as(std::int32_t{});
      default:
        return as(std::int64_t{});
    }
  }
  switch (t.bytes) {
    case 1:
      return as(std::uint8_t{});
    case 2:
      return as(std::uint16_t{});
    case 4:
      return as(std::uint32_t{});
    default:
      return as(std::uint64_t{});
  }
}

std::string read_data(const std::string& path, const CloudHeader& header) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(0, std::ios::end);
  const std::streamoff end = in.tellg();
  const auto first = static_cast<std::streamoff>(header.header_bytes);
  if (!in || end < first)
    throw IoError::at_byte(path, header.header_bytes, "cannot read the data after the header");
  std::string data(static_cast<std::size_t>(end - first), '\0');
  in.seekg(first);
  if (!in.read(data.data(), static_cast<std::streamsize>(data.size())))
    throw IoError::at_byte(path, header.header_bytes, "read failed");
  return data;
}

void add_point(PointCloud& cloud, const Eigen::Vector3d& p, const double* intensity) {
  if (!p.allFinite()) {
    ++cloud.dropped_nonfinite;
    return;
  }
  cloud.points.push_back(p);
  if (intensity != nullptr) cloud.intensity.push_back(static_cast<float>(*intensity));
}

/// PLY: records one after the other, a list as its length then its items.
PointCloud read_ply(const std::string& path, const CloudHeader& header, const std::string& data) {
  PointCloud cloud;
  std::size_t at = 0;
  std::vector<double> values;
  for (std::size_t index = 0; index <= header.points_element; ++index) {
    const Element& e = header.elements[index];
    const bool points = index == header.points_element;
    const PointColumns columns = find_point_columns(e);
    if (points) cloud.points.reserve(static_cast<std::size_t>(e.count));
    for (std::uint64_t r = 0; r < e.count; ++r) {
      values.clear();
      for (const Property& p : e.properties) {
        // The message is made only when thrown: a cloud has millions of values. part: 0 the property's
        // value, 1 a list's length, 2 a list's items.
        const auto need = [&](std::uint64_t bytes, int part, std::uint64_t items) {
          if (bytes <= data.size() - at) return;
          const std::string record = e.name + " " + std::to_string(r + 1) + " of " + std::to_string(e.count);
          const std::string what = part == 0 ? ", property '" + p.name + "'"
                                   : part == 1
                                       ? ", the length of list '" + p.name + "'"
                                       : ", list '" + p.name + "' of " + std::to_string(items) + " items";
          throw IoError::at_byte(path, header.header_bytes + at,
                                 record + what + " needs " + std::to_string(bytes) + " bytes, the file has " +
                                     std::to_string(data.size() - at) + " left");
        };
        if (!p.list) {
          need(p.type.bytes, 0, 0);
          values.push_back(load(data.data() + at, p.type, header.big_endian));
          at += p.type.bytes;
          continue;
        }
        need(p.count_type.bytes, 1, 0);
        const double n = load(data.data() + at, p.count_type, header.big_endian);
        if (n < 0) {
          throw IoError::at_byte(
              path, header.header_bytes + at,
              e.name + " " + std::to_string(r + 1) + ": list '" + p.name + "' has a negative length");
        }
        at += p.count_type.bytes;
        const auto items = static_cast<std::uint64_t>(n);
        need(items * p.type.bytes, 2, items);
        at += static_cast<std::size_t>(items * p.type.bytes);
        values.push_back(n);
      }
      if (!points) continue;
      const Eigen::Vector3d q(values[static_cast<std::size_t>(columns.axis[0])],
                              values[static_cast<std::size_t>(columns.axis[1])],
                              values[static_cast<std::size_t>(columns.axis[2])]);
      add_point(cloud, q,
                columns.intensity >= 0 ? &values[static_cast<std::size_t>(columns.intensity)] : nullptr);
    }
  }
  return cloud;
}

/// PCD: binary is point-major (record after record); binary_compressed unpacks to field-major (all x, then
/// all y, ...). Either way value k of point i is at base[k] + i * stride[k].
PointCloud read_pcd(const std::string& path, const CloudHeader& header, const std::string& raw) {
  const Element& e = header.elements[0];
  std::uint64_t record = 0;
  for (const Property& p : e.properties) record += p.type.bytes;
  const std::uint64_t total = header.points * record;  // the header check bounded it by the file size
  std::string unpacked;
  const std::string* data = &raw;
  if (header.compressed) {
    std::uint32_t packed = 0;
    if (raw.size() >= 8) std::memcpy(&packed, raw.data(), 4);
    // Checked by the header check already; again here in case the file changed since.
    if (raw.size() < 8 || packed > raw.size() - 8)
      throw IoError::at_byte(path, header.header_bytes, "the file ends inside the compressed block");
    unpacked.resize(static_cast<std::size_t>(total));
    const unsigned got = total == 0 ? 0
                                    : pcl::lzfDecompress(raw.data() + 8, packed, unpacked.data(),
                                                         static_cast<unsigned>(total));
    if (got != total) {
      throw IoError::at_byte(path, header.header_bytes + 8,
                             "the compressed block unpacks to " + std::to_string(got) + " bytes, not the " +
                                 std::to_string(total) + " of POINTS " + std::to_string(header.points) +
                                 ": corrupt data");
    }
    data = &unpacked;
  } else if (raw.size() < total) {
    throw IoError::at_byte(path, header.header_bytes + raw.size(), "the file ends inside the points");
  }
  // Field-major: a field of COUNT n takes points * n * size bytes, its n values of one point together.
  std::vector<std::uint64_t> base, stride;
  std::uint64_t offset = 0;
  for (const Property& p : e.properties) {
    if (header.compressed) {
      const std::uint64_t field_start = offset - p.slot * p.type.bytes;
      base.push_back(field_start * header.points + p.slot * p.type.bytes);
      stride.push_back(p.slots * p.type.bytes);
    } else {
      base.push_back(offset);
      stride.push_back(record);
    }
    offset += p.type.bytes;
  }
  const PointColumns columns = find_point_columns(e);
  PointCloud cloud;
  cloud.points.reserve(static_cast<std::size_t>(header.points));
  for (std::uint64_t i = 0; i < header.points; ++i) {
    const auto value = [&](long k) {
      const auto K = static_cast<std::size_t>(k);
      return load(data->data() + base[K] + i * stride[K], e.properties[K].type, false);
    };
    const double intensity = columns.intensity >= 0 ? value(columns.intensity) : 0.0;
    add_point(cloud, Eigen::Vector3d(value(columns.axis[0]), value(columns.axis[1]), value(columns.axis[2])),
              columns.intensity >= 0 ? &intensity : nullptr);
  }
  return cloud;
}

}  // namespace

PointCloud read_binary_cloud(const std::string& path, const CloudHeader& header) {
  const std::string data = read_data(path, header);
  return header.ply ? read_ply(path, header, data) : read_pcd(path, header, data);
}

}  // namespace topomap::io::detail
