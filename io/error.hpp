#pragma once
/// \file
/// The one error type of io/: every failure names the file and the place in it.

#include <cstdint>
#include <stdexcept>
#include <string>

namespace topomap::io {

/// A file could not be read or written, or its content is malformed.
/// `what()` reads like a compiler diagnostic: "FILE:LINE: message" or "FILE: byte OFFSET: message".
class IoError : public std::runtime_error {
 public:
  IoError(const std::string& file, const std::string& message);
  /// \param line 1-based line number in a text file.
  IoError(const std::string& file, std::size_t line, const std::string& message);
  /// A place in a binary file, given as a byte offset.
  static IoError at_byte(const std::string& file, std::uint64_t offset, const std::string& message);

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

}  // namespace topomap::io
