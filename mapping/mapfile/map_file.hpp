#pragma once
/// \file
/// The map file: a versioned binary container (JSON header + little-endian record blocks), written
/// atomically and validated completely on load. The layout is documented in docs/formats.md.

#include <cstdint>
#include <string>

#include "mapping/model/topo_map.hpp"

namespace topomap::mapping {

/// The version written. 2: the JSON header is covered by a checksum in the preamble, as the blocks are by
/// theirs. Version 1 files (no header checksum) are still read.
constexpr std::uint32_t kMapFileVersion = 2;
constexpr const char* kMapFileExtension = ".topomap";

struct MapSaveOptions {
  /// false: store only the keyframe points that some polytope references, re-indexed (what queries,
  /// views and deformation need; the file stays far below 1 % of the raw scans). true: every point.
  bool all_points = false;
};

/// The file's bytes; the same map always gives the same bytes. Throws std::invalid_argument when the map
/// is inconsistent (ids not equal to positions, references out of range): a file is never written wrong.
std::string encode_map(const TopoMap& map, const MapSaveOptions& options = {});

/// Parses and validates `bytes`; `name` is used in messages. Throws io::IoError
/// ("NAME: byte N: ..." or "NAME: header /json/pointer: ...") for the first problem found.
TopoMap decode_map(const std::string& bytes, const std::string& name);

/// Writes the map atomically: a temporary file in the same folder, fsync, rename, fsync of the folder.
/// Throws io::IoError naming the file on failure; an existing file at `path` is then left unchanged.
void save_map(const std::string& path, const TopoMap& map, const MapSaveOptions& options = {});

/// Reads and validates a map file (see decode_map).
TopoMap load_map(const std::string& path);

}  // namespace topomap::mapping
