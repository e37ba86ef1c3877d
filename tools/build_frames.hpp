#pragma once
/// \file
/// The console of `topomap build`: the callbacks that turn the builder's progress, skipped frames, events
/// and messages into the lines the program prints on standard error, and the stop request of a signal
/// (tools/build_signals.hpp). The frame loop itself is mapping::MapBuilder.

#include <memory>

#include "mapping/pipeline/build_sequence.hpp"

namespace topomap::tools {

/// Callbacks for build_sequence. `quiet`: no progress line and no event lines (skips and notes stay).
/// The returned callbacks share their state (the progress line, the skip count) and may be copied.
mapping::SequenceCallbacks console_callbacks(bool quiet);

}  // namespace topomap::tools
