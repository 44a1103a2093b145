// A standard random engine's whole state as text (the standard's stream form), and back: what
// Rng and GymRandomState save in a checkpoint.
#pragma once

#include <sstream>
#include <string>

#include "tla_core/common/error.h"

namespace tla {

template <typename Engine>
std::string engine_state(const Engine& engine) {
  std::ostringstream text;
  text << engine;
  return text.str();
}

// Throws InvalidInput (naming `kind`) unless text is a state of such an engine.
template <typename Engine>
Engine engine_from_state(const std::string& text, const char* kind) {
  std::istringstream in(text);
  Engine engine;
  in >> engine;
  if (in.fail()) throw InvalidInput(std::string("random state: expected a ") + kind + " state");
  return engine;
}

}  // namespace tla
