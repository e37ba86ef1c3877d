#pragma once
/// \file
/// The error of posegraph's file reading and writing: io's one error type, with the line kept.

#include <cstddef>
#include <string>

#include "io/error.hpp"

namespace topomap::posegraph {

/// An io::IoError (so one `catch (const io::IoError&)` covers every file problem of topomap) that also
/// keeps the line. `what()` reads like a compiler diagnostic: "FILE:LINE: message", or "FILE: message"
/// when the problem is not on one line (the file cannot be opened, the graph holds nothing...).
class G2oError : public io::IoError {
 public:
  G2oError(const std::string& file, const std::string& message) : io::IoError(file, message) {}
  /// \param line 1-based line number.
  G2oError(const std::string& file, std::size_t line, const std::string& message)
      : io::IoError(file, line, message), line_(line) {}
  /// The same error as `cause` (from the file checks or the atomic writer), so that posegraph's file
  /// functions throw one type.
  explicit G2oError(const io::IoError& cause) : io::IoError(cause) {}

  std::size_t line() const { return line_; }  ///< 0 when the error is not on one line

 private:
  std::size_t line_ = 0;
};

}  // namespace topomap::posegraph
