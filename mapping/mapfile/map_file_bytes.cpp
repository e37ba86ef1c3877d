#include "mapping/mapfile/map_file_bytes.hpp"

namespace topomap::mapping::map_file {

std::uint64_t checksum(const char* data, std::size_t bytes) {
  std::uint64_t h = 0x243F6A8885A308D3ull;
  for (std::size_t i = 0; i < bytes; i += 8) {
    std::uint64_t w = 0;
    if (i + 8 <= bytes) {
      std::memcpy(&w, data + i, 8);
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
      w = __builtin_bswap64(w);
#endif
    }
    for (std::size_t k = 0; i + 8 > bytes && k < 8 && i + k < bytes; ++k) {
      w |= static_cast<std::uint64_t>(static_cast<unsigned char>(data[i + k])) << (8 * k);
    }
    h ^= w;
    h = (h << 29) | (h >> 35);
    h *= 0x9E3779B97F4A7C15ull;
  }
  return h ^ static_cast<std::uint64_t>(bytes);
}

}  // namespace topomap::mapping::map_file
