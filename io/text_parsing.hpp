#pragma once
/// \file
/// Internal helpers of io/: reading text files line by line with numbers checked.

#include <Eigen/Core>
#include <fstream>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace topomap::io::detail {

/// Opens `path` for reading; throws IoError when it is missing, not a regular file (a FIFO would block in
/// open()) or unreadable.
std::ifstream open_for_reading(const std::string& path, bool binary = false);

/// Splits `line` on white space and parses every token as a double (locale independent).
/// Returns the index of the first token that is not a number, or -1 when all parsed.
/// Non-finite values ("nan", "inf") parse; the caller decides whether to accept them.
long parse_numbers(std::string_view line, std::vector<double>& numbers);

/// parse_numbers, throwing IoError(path, line, ...) that quotes the first token that is not a number.
void parse_numbers_or_throw(const std::string& path, std::size_t line, std::string_view text,
                            std::vector<double>& numbers);

/// True when the line is empty, only white space, or a '#' comment.
bool is_blank_or_comment(std::string_view line);

/// Reads the text file `path` (open_for_reading's checks) and calls `on_line(line_number, text)` for every
/// line that is not blank or a '#' comment; line numbers start at 1, as an editor shows them.
void for_each_content_line(const std::string& path,
                           const std::function<void(std::size_t, std::string_view)>& on_line);

/// for_each_content_line with the line's white-space separated numbers parsed: throws IoError(path, line)
/// quoting the first token that is not a number, else calls `on_line(line_number, numbers)`.
void for_each_number_line(const std::string& path,
                          const std::function<void(std::size_t, const std::vector<double>&)>& on_line);

/// Throws IoError(path, line, ...) unless `numbers` holds exactly `expected` finite values.
void require_finite_count(const std::string& path, std::size_t line, const std::vector<double>& numbers,
                          std::size_t expected, std::string_view what);

/// The largest translation a pose file may give: 10,000 km (1e7 m). A vehicle's trajectory in a local frame
/// stays far below it (a KITTI drive is a few km); a larger value is a corrupt file, and the geometry built
/// from it (hulls of points 1e30 m away) would fail far from the file that caused it.
constexpr double kMaxTranslationMetres = 1e7;

/// Throws IoError(path, line, "translation of D m: expected at most 10000000 m ...") when |t| > 1e7 m.
void require_plausible_translation(const std::string& path, std::size_t line, const Eigen::Vector3d& t);

}  // namespace topomap::io::detail
