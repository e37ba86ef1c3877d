#include "io/error.hpp"

namespace topomap::io {

IoError::IoError(const std::string& file, const std::string& message)
    : std::runtime_error(file + ": " + message), file_(file) {}

IoError::IoError(const std::string& file, std::size_t line, const std::string& message)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + message), file_(file) {}

IoError IoError::at_byte(const std::string& file, std::uint64_t offset, const std::string& message) {
  return IoError(file, "byte " + std::to_string(offset) + ": " + message);
}

}  // namespace topomap::io
