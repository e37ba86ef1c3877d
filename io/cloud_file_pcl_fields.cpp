#include "io/cloud_file_pcl_fields.hpp"

#include <cstring>
#include <optional>

#include "io/error.hpp"

namespace topomap::io::detail {

namespace {

using Field = pcl::PCLPointField;

/// Bytes of one value of a PCL field type, or 0 for a type that is not a number.
std::size_t type_size(std::uint8_t type) {
  switch (type) {
    case Field::INT8:
    case Field::UINT8:
      return 1;
    case Field::INT16:
    case Field::UINT16:
      return 2;
    case Field::INT32:
    case Field::UINT32:
    case Field::FLOAT32:
      return 4;
    case Field::INT64:
    case Field::UINT64:
    case Field::FLOAT64:
      return 8;
    default:
      return 0;
  }
}

template <typename T>
double load(const std::uint8_t* p) {
  T value;
  std::memcpy(&value, p, sizeof value);
  return static_cast<double>(value);
}

/// One value of `type` at `p`, as double (64-bit integers above 2^53 round, far beyond any coordinate).
double load_value(const std::uint8_t* p, std::uint8_t type) {
  switch (type) {
    case Field::INT8:
      return load<std::int8_t>(p);
    case Field::UINT8:
      return load<std::uint8_t>(p);
    case Field::INT16:
      return load<std::int16_t>(p);
    case Field::UINT16:
      return load<std::uint16_t>(p);
    case Field::INT32:
      return load<std::int32_t>(p);
    case Field::UINT32:
      return load<std::uint32_t>(p);
    case Field::INT64:
      return load<std::int64_t>(p);
    case Field::UINT64:
      return load<std::uint64_t>(p);
    case Field::FLOAT32:
      return load<float>(p);
    default:
      return load<double>(p);  // FLOAT64; type_size() refused everything else
  }
}

struct Reader {
  std::size_t offset = 0;
  std::uint8_t type = 0;
};

/// The field called `name`, checked to be a number that lies inside the point record.
std::optional<Reader> find_field(const pcl::PCLPointCloud2& blob, const std::string& name,
                                 const std::string& path) {
  for (const Field& f : blob.fields) {
    if (f.name != name) continue;
    const std::size_t size = type_size(f.datatype);
    if (size == 0) {
      throw IoError(path, "field '" + name + "' has PCL type " + std::to_string(f.datatype) +
                              ", not a number type (int8..uint64, float32, float64)");
    }
    if (static_cast<std::size_t>(f.offset) + size > blob.point_step) {
      throw IoError(path, "field '" + name + "' at byte " + std::to_string(f.offset) +
                              " of its record lies outside the record of " + std::to_string(blob.point_step) +
                              " bytes");
    }
    return Reader{f.offset, f.datatype};
  }
  return std::nullopt;
}

}  // namespace

void append_blob_points(const pcl::PCLPointCloud2& blob, const std::string& path, PointCloud& cloud) {
  Reader axes[3];
  const char* names[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const auto r = find_field(blob, names[a], path);
    if (!r) throw IoError(path, std::string("no '") + names[a] + "' field");
    axes[a] = *r;
  }
  const std::optional<Reader> intensity = find_field(blob, "intensity", path);
  const std::uint64_t width = blob.width, height = blob.height;
  // Each of `height` rows holds `width` records of point_step bytes, rows row_step apart.
  const std::uint64_t row_bytes = width * blob.point_step;
  if (height > 0 && width > 0 &&
      (row_bytes > blob.row_step || (height - 1) * blob.row_step + row_bytes > blob.data.size())) {
    throw IoError(path, "the parsed cloud of " + std::to_string(width) + " x " + std::to_string(height) +
                            " points of " + std::to_string(blob.point_step) + " bytes has only " +
                            std::to_string(blob.data.size()) + " bytes of data");
  }
  cloud.points.reserve(cloud.points.size() + width * height);
  if (intensity) cloud.intensity.reserve(cloud.intensity.size() + width * height);
  for (std::uint64_t row = 0; row < height; ++row) {
    for (std::uint64_t col = 0; col < width; ++col) {
      const std::uint8_t* record = blob.data.data() + row * blob.row_step + col * blob.point_step;
      const Eigen::Vector3d p(load_value(record + axes[0].offset, axes[0].type),
                              load_value(record + axes[1].offset, axes[1].type),
                              load_value(record + axes[2].offset, axes[2].type));
      if (!p.allFinite()) {
        ++cloud.dropped_nonfinite;
        continue;
      }
      cloud.points.push_back(p);
      if (intensity) {
        cloud.intensity.push_back(
            static_cast<float>(load_value(record + intensity->offset, intensity->type)));
      }
    }
  }
}

}  // namespace topomap::io::detail
