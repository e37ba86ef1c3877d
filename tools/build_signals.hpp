#pragma once
/// \file
/// SIGINT and SIGTERM during `topomap build`: the first asks every phase to stop (frames, evaluation),
/// the second ends the process at once (the handler restores the default action of both signals).

namespace topomap::tools {

/// Installs the handlers. Call once, before the first phase that should stop on a signal.
void install_stop_handlers();

/// True once SIGINT or SIGTERM has arrived.
bool stop_requested();

}  // namespace topomap::tools
