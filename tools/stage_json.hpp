#pragma once
/// \file
/// polytope::generate's stage timings as the `stage_ms` object of `topomap polytope --json` (and, summed
/// over a corridor's polytopes, `topomap corridor --json`'s `generate_stages`): one set of names for both.

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "polytope/polytope.hpp"

namespace topomap::tools {

/// Wall milliseconds per stage, keyed as docs/formats.md lists them.
inline nlohmann::json polytope_stage_ms(const polytope::Timings& t) {
  return {{"crop", t.crop_ms},
          {"flip", t.flip_ms},
          {"hull", t.hull_ms},
          {"convexify", t.convexify_ms},
          {"reduce_verify_repair", t.reduce_verify_repair_ms},
          {"relax", t.relax_ms},
          {"enlarge", t.enlarge_ms},
          {"finish", t.finish_ms},
          {"total", t.total_ms}};
}

/// Per stage, the median over `runs` (one Timings per generate() call) of polytope_stage_ms: each stage's
/// own median, so the stages need not add up to the median total.
inline nlohmann::json median_stage_ms(const std::vector<polytope::Timings>& runs) {
  std::vector<nlohmann::json> per_run;
  for (const polytope::Timings& t : runs) per_run.push_back(polytope_stage_ms(t));
  nlohmann::json medians = polytope_stage_ms(polytope::Timings{});
  for (auto& [stage, value] : medians.items()) {
    std::vector<double> ms;
    for (const nlohmann::json& run : per_run) ms.push_back(run[stage].get<double>());
    if (ms.empty()) continue;
    std::nth_element(ms.begin(), ms.begin() + static_cast<std::ptrdiff_t>(ms.size() / 2), ms.end());
    value = ms[ms.size() / 2];
  }
  return medians;
}

}  // namespace topomap::tools
