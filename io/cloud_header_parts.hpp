#pragma once
/// \file
/// Internal to io/cloud_header*.cpp: the pieces the PCD and the PLY header checks share.

#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "io/cloud_header.hpp"

namespace topomap::io::detail {

/// One header line: its text without the line end, its 1-based number, and the byte after it.
struct HeaderLine {
  std::string text;
  std::size_t number = 0;
  std::uint64_t end_offset = 0;
};

/// The data part of the file: bytes after the header, and the whole file's size (for messages).
struct DataSpan {
  std::uint64_t bytes = 0;
  std::uint64_t file_size = 0;
};

/// Reads the next line (at most kMaxHeaderLineChars); false at the end of the file.
bool read_header_line(std::istream& in, HeaderLine& line, const std::string& path);
std::vector<std::string> split_words(const std::string& text);
/// A whole number >= 0, or IoError(path, line, "WHAT: expected a whole number ..., found 'WORD'").
std::uint64_t parse_count(const std::string& word, const std::string& path, std::size_t line,
                          const std::string& what);
/// Products and sums of counts from a header saturate instead of wrapping, so a claim of 2^63 points of
/// 16 bytes can never look small.
std::uint64_t saturating_mul(std::uint64_t a, std::uint64_t b);
std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b);
/// The fewest bytes `records` ascii records of `values_per_record` numbers can take.
std::uint64_t min_ascii_bytes(std::uint64_t records, std::uint64_t values_per_record);
/// "CLAIM need at least N bytes of data, but the file has M after its header (file size S bytes): ...".
std::string too_short_message(const std::string& claim, std::uint64_t needed, const DataSpan& data);

CloudHeader check_pcd_header(std::istream& in, const std::string& path, std::uint64_t file_size);
CloudHeader check_ply_header(std::istream& in, const std::string& path, std::uint64_t file_size);

}  // namespace topomap::io::detail
