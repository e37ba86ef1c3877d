#pragma once
/// \file
/// polytope::generate's stage timings as the `stage_ms` object of `topomap polytope --json` (and, summed
/// over a corridor's polytopes, `topomap corridor --json`'s `generate_stages`): one set of names for both.

#include <nlohmann/json.hpp>

#include "polytope/polytope.hpp"

namespace topomap::tools {

/// Wall milliseconds per stage, keyed as docs/formats.md lists them.
inline nlohmann::json polytope_stage_ms(const polytope::Timings& t) {
  return {{"crop", t.crop_ms},
          {"flip", t.flip_ms},
          {"hull", t.hull_ms},
          {"convexify", t.convexify_ms},
          {"reduce_verify_repair", t.reduce_verify_repair_ms},
          {"enlarge", t.enlarge_ms},
          {"finish", t.finish_ms},
          {"total", t.total_ms}};
}

}  // namespace topomap::tools
