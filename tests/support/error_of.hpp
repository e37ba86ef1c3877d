#pragma once
/// \file
/// The message of the error a call throws, for tests that check what an error says.

#include <functional>
#include <string>

namespace topomap::testing {

/// Runs `f`; returns what() of the E it throws, or "" when it throws nothing.
template <typename E>
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

}  // namespace topomap::testing
