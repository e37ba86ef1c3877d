// Atomic write and whole-file read of map files.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/error.hpp"
#include "mapping/mapfile/map_file.hpp"

namespace topomap::mapping {

void save_map(const std::string& path, const TopoMap& map, const MapSaveOptions& options) {
  io::write_file_atomically(path, encode_map(map, options));
}

TopoMap load_map(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) throw io::IoError(path, "is not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) throw io::IoError(path, "cannot determine its size: " + error.message());
  std::ifstream in(path, std::ios::binary);
  if (!in) throw io::IoError(path, "cannot open for reading");
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (!in.read(bytes.data(), static_cast<std::streamsize>(size))) throw io::IoError(path, "cannot read");
  return decode_map(bytes, path);
}

}  // namespace topomap::mapping
