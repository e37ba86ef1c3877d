#pragma once
/// \file
/// Block and header checksums made right again, for the map-file fuzz target: a mutated block or header
/// would otherwise be rejected by its checksum before any of its fields is looked at.

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "mapping/mapfile/map_file_bytes.hpp"
#include "mapping/mapfile/map_file_layout.hpp"

namespace topomap::fuzz {

namespace detail {

inline std::optional<std::uint64_t> unsigned_member(const nlohmann::json& object, const char* key) {
  const auto found = object.find(key);
  if (found == object.end() || !found->is_number_unsigned()) return std::nullopt;
  return found->get<std::uint64_t>();
}

}  // namespace detail

/// `bytes` with every block checksum in its header replaced, in place, by the checksum of the bytes that
/// block covers, and then (from version 2 on) the header checksum in the preamble likewise. Whatever cannot
/// be fixed (no JSON header, no block table, a block outside the input, a checksum that is not 16
/// characters) is left as it is, so the decoder still sees and reports it.
inline std::string with_fixed_checksums(std::string bytes) {
  using namespace mapping::map_file;
  if (bytes.size() < kPreambleBytesV1) return bytes;
  std::uint32_t version = 0, length = 0;  // little-endian, as the decoder reads them
  std::memcpy(&version, bytes.data() + kVersionAt, sizeof version);
  std::memcpy(&length, bytes.data() + kHeaderLengthAt, sizeof length);
  const std::size_t header_begin = version == 1 ? kPreambleBytesV1 : kPreambleBytes;
  if (bytes.size() < header_begin || length > bytes.size() - header_begin) return bytes;
  const std::size_t header_end = header_begin + length;
  const auto first = bytes.begin() + static_cast<std::ptrdiff_t>(header_begin);
  const nlohmann::json header = nlohmann::json::parse(first, first + length, nullptr, false);
  if (header.is_object() && header.contains("blocks") && header["blocks"].is_array()) {
    const std::size_t data_begin = (header_end + kAlignment - 1) / kAlignment * kAlignment;
    std::size_t cursor = header_begin;  // the checksums appear in the header text in block order
    for (const nlohmann::json& block : header["blocks"]) {
      if (!block.is_object() || !block.contains("checksum") || !block["checksum"].is_string()) continue;
      const std::string stored = block["checksum"].get<std::string>();
      const auto offset = detail::unsigned_member(block, "offset");
      const auto size = detail::unsigned_member(block, "bytes");
      const std::size_t at = bytes.find(stored, cursor);
      if (stored.size() != 16 || at == std::string::npos || at + 16 > header_end) continue;
      cursor = at + 16;
      if (!offset || !size || data_begin > bytes.size() || *offset > bytes.size() - data_begin ||
          *size > bytes.size() - data_begin - *offset) {
        continue;
      }
      char hex[17];
      std::snprintf(hex, sizeof hex, "%016llx",
                    static_cast<unsigned long long>(checksum(bytes.data() + data_begin + *offset, *size)));
      bytes.replace(at, 16, hex);
    }
  }
  if (version != 1) {
    const std::uint64_t sum = checksum(bytes.data() + header_begin, length);
    std::memcpy(bytes.data() + kHeaderChecksumAt, &sum, sizeof sum);
  }
  return bytes;
}

}  // namespace topomap::fuzz
