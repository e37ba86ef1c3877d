#pragma once
/// \file
/// The end-of-run summary of `topomap build`: a short table of what the run did (frames, keyframes,
/// loops, time and rate, free space, trajectory error with its definition, ground-truth checks with their
/// denominators), numbers rounded to three significant digits; metrics.json keeps full precision.
/// Internal (not installed): it reads metrics.json's object.

#include <nlohmann/json.hpp>
#include <string>

namespace topomap::mapping {

/// `value` with `significant` significant digits, in plain notation below 1e9 ("0.0123", "4170", "12.3").
std::string rounded(double value, int significant = 3);

/// The summary lines for a run's metrics (docs/formats.md, "metrics.json"); `out` is the output folder.
std::string build_summary(const nlohmann::json& metrics, const std::string& out);

}  // namespace topomap::mapping
