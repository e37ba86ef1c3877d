#pragma once
/// \file
/// Internal to io/: the checks made on a PCD or PLY header before PCL reads the file. PCL trusts its
/// input: a header that claims 2^31 points makes it allocate gigabytes (or throw std::bad_alloc), and a
/// field type it cannot convert reads as zeros. So the header is parsed here first, every count is checked
/// against the bytes the file really holds, and every type against the ones the converter reads.

#include <cstdint>
#include <string>
#include <vector>

namespace topomap::io::detail {

/// A number type of the file: 'F' float, 'I' signed or 'U' unsigned integer, of `bytes` bytes.
struct ScalarType {
  char kind = 'F';
  std::uint8_t bytes = 4;
};

/// One value of a record (a PCD field of COUNT n is n properties of the same name), or a PLY list.
struct Property {
  std::string name;
  ScalarType type;  ///< of the value, or of a list's items
  bool list = false;
  ScalarType count_type;    ///< of a list's length
  std::uint64_t slot = 0;   ///< PCD: which of its field's COUNT values this is
  std::uint64_t slots = 1;  ///< PCD: its field's COUNT
};

/// A PLY element, or the one record kind of a PCD ("point").
struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::size_t line = 0;  ///< the header line that declares it (PCD: POINTS)
  std::vector<Property> properties;
};

/// What the header says, as far as the point reader needs it.
struct CloudHeader {
  std::uint64_t points = 0;        ///< PCD: POINTS; PLY: the count of `element vertex`
  std::uint64_t header_bytes = 0;  ///< offset of the first data byte
  std::size_t header_lines = 0;    ///< lines up to and including DATA / end_header
  bool binary = false;             ///< PCD DATA binary / binary_compressed; PLY binary_*_endian
  bool big_endian = false;         ///< PLY binary_big_endian
  bool compressed = false;         ///< PCD binary_compressed
  bool ply = false;                ///< a PLY (else a PCD)
  std::vector<Element> elements;   ///< in file order
  std::size_t points_element = 0;  ///< index of the points' element (PLY `vertex`; PCD's only one)
};

/// Where x, y, z and intensity are among a record's properties (-1: absent; the first of each name).
struct PointColumns {
  long axis[3] = {-1, -1, -1};
  long intensity = -1;
};
PointColumns find_point_columns(const Element& e);

/// Bytes a PLY binary record or ascii value needs at the very least; an ascii value is one character and
/// one separator (the last value of the file may lack its separator).
constexpr std::uint64_t kMinAsciiBytesPerValue = 2;
/// LZF (PCD binary_compressed) turns 3 bytes into at most 264: a stream can expand at most ~88 times.
constexpr std::uint64_t kMaxLzfExpansion = 100;
/// Header lines longer than this are not a PCD or PLY header (real ones are below 200 characters).
constexpr std::size_t kMaxHeaderLineChars = 4096;
constexpr std::size_t kMaxHeaderLines = 200;

/// Parses and checks the header of `path` (a PCD, or a PLY when `is_ply`). Throws IoError naming the
/// file and the header line: unknown keyword values, field lists of different lengths, a type the reader
/// cannot convert, a missing x/y/z, or a count of points the file is too short to hold (the message gives
/// the claim, the bytes it needs and the file's size).
CloudHeader check_cloud_header(const std::string& path, bool is_ply);

}  // namespace topomap::io::detail
