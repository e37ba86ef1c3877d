#pragma once
/// \file
/// Block checksums made right again, for the map-file fuzz target: a mutated block would otherwise be
/// rejected by its checksum before any of its records is looked at.

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "mapping/map_file_bytes.hpp"
#include "mapping/map_file_layout.hpp"

namespace topomap::fuzz {

namespace detail {

inline std::optional<std::uint64_t> unsigned_member(const nlohmann::json& object, const char* key) {
  const auto found = object.find(key);
  if (found == object.end() || !found->is_number_unsigned()) return std::nullopt;
  return found->get<std::uint64_t>();
}

}  // namespace detail

/// `bytes` with every block checksum in its header replaced, in place, by the checksum of the bytes that
/// block covers. Whatever cannot be fixed (no JSON header, no block table, a block outside the input, a
/// checksum that is not 16 characters) is left as it is, so the decoder still sees and reports it.
inline std::string with_fixed_checksums(std::string bytes) {
  using mapping::map_file::kAlignment;
  using mapping::map_file::kPreambleBytes;
  if (bytes.size() < kPreambleBytes) return bytes;
  std::uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, sizeof length);  // little-endian, as the decoder reads it
  if (length > bytes.size() - kPreambleBytes) return bytes;
  const auto header_begin = bytes.begin() + kPreambleBytes;
  const nlohmann::json header = nlohmann::json::parse(header_begin, header_begin + length, nullptr, false);
  if (!header.is_object() || !header.contains("blocks") || !header["blocks"].is_array()) return bytes;
  const std::size_t header_end = kPreambleBytes + length;
  const std::size_t data_begin = (header_end + kAlignment - 1) / kAlignment * kAlignment;
  std::size_t cursor = kPreambleBytes;  // the checksums appear in the header text in block order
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
                  static_cast<unsigned long long>(
                      mapping::map_file::checksum(bytes.data() + data_begin + *offset, *size)));
    bytes.replace(at, 16, hex);
  }
  return bytes;
}

}  // namespace topomap::fuzz
