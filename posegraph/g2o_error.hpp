#pragma once
/// \file
/// The error of posegraph's file reading and writing: it names the file and, for content, the line.

#include <cstddef>
#include <stdexcept>
#include <string>

namespace topomap::posegraph {

/// `what()` reads like a compiler diagnostic: "FILE:LINE: message", or "FILE: message" when the
/// problem is not on one line (the file cannot be opened, the graph is not connected...).
class G2oError : public std::runtime_error {
 public:
  G2oError(const std::string& file, const std::string& message);
  /// \param line 1-based line number.
  G2oError(const std::string& file, std::size_t line, const std::string& message);
  /// The same error as `cause` (an io::IoError from the file checks or the atomic writer, whose message
  /// names the file already), so that posegraph's file functions throw one type.
  G2oError(const std::string& file, const std::runtime_error& cause);

  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }  ///< 0 when the error is not on one line

 private:
  std::string file_;
  std::size_t line_ = 0;
};

}  // namespace topomap::posegraph
