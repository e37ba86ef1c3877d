// Decoding a map file's preamble, JSON header and block table (checked against the file's size and the
// block checksums).
#include <cstdio>
#include <cstring>

#include "io/error.hpp"
#include "mapping/mapfile/map_file.hpp"
#include "mapping/mapfile/map_file_reader.hpp"

namespace topomap::mapping::map_file {

namespace {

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

void Decoder::read_header(TopoMap& map) {
  if (bytes_.size() < kPreambleBytesV1) {
    fail(bytes_.size(), "",
         "file ends inside the preamble (" + std::to_string(kPreambleBytesV1) + " bytes needed)");
  }
  if (std::memcmp(bytes_.data(), kMagic, sizeof kMagic) != 0)
    fail(0, "", "not a topomap map file (bad magic)");
  ByteReader version_field(bytes_, kVersionAt, kVersionAt + 4, name_);
  const std::uint32_t version = version_field.u32();
  if (version < kOldestReadableVersion || version > kMapFileVersion) {
    fail(kVersionAt, "",
         "format version " + std::to_string(version) + ", this build reads versions " +
             std::to_string(kOldestReadableVersion) + " to " + std::to_string(kMapFileVersion) +
             (version > kMapFileVersion ? ": the file was written by a newer topomap" : ""));
  }
  const std::size_t preamble_bytes = version == 1 ? kPreambleBytesV1 : kPreambleBytes;
  if (bytes_.size() < preamble_bytes) {
    fail(bytes_.size(), "",
         "file ends inside the preamble (" + std::to_string(preamble_bytes) + " bytes needed)");
  }
  ByteReader preamble(bytes_, kHeaderLengthAt, preamble_bytes, name_);
  const std::uint32_t header_bytes = preamble.u32();
  if (header_bytes > bytes_.size() - preamble_bytes) {
    fail(kHeaderLengthAt, "",
         "header length " + std::to_string(header_bytes) + " runs past the end of the file (" +
             std::to_string(bytes_.size()) + " bytes)");
  }
  if (version >= 2) check_header_checksum(preamble.u64(), preamble_bytes, header_bytes);
  parse_header(map, version, preamble_bytes, header_bytes);
}

void Decoder::check_header_checksum(std::uint64_t stored, std::size_t begin, std::size_t bytes) const {
  const std::uint64_t computed = checksum(bytes_.data() + begin, bytes);
  if (stored == computed) return;
  char text[64];
  std::snprintf(text, sizeof text, "%016llx differs from the preamble's %016llx",
                static_cast<unsigned long long>(computed), static_cast<unsigned long long>(stored));
  fail(kHeaderChecksumAt, "header", std::string("checksum ") + text + ": the file is corrupt");
}

void Decoder::parse_header(TopoMap& map, std::uint32_t version, std::size_t begin, std::size_t header_bytes) {
  nlohmann::json header;
  try {
    const auto first = bytes_.begin() + static_cast<std::ptrdiff_t>(begin);
    header = nlohmann::json::parse(first, first + header_bytes);
  } catch (const nlohmann::json::parse_error& e) {
    fail(begin + (e.byte > 0 ? e.byte - 1 : 0), "header", std::string("not valid JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {
    // A number beyond the range of double ("1e999") is out_of_range, not a parse_error, and has no byte.
    fail(begin, "header", std::string("not valid JSON: ") + e.what());
  }
  data_begin_ = (begin + header_bytes + kAlignment - 1) / kAlignment * kAlignment;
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
    const std::string stored = member(header, "", "points_stored", T::string).get<std::string>();
    if (stored != "referenced" && stored != "all")
      throw std::runtime_error("/points_stored: is not \"referenced\" or \"all\"");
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

}  // namespace topomap::mapping::map_file
