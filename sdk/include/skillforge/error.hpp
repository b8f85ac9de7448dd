// The two kinds of failure the kernel tells apart: bad input (exit code 2) and a failure at run
// time (exit code 1). Plugins throw these; any other std::exception counts as a run-time failure.
#pragma once

#include <stdexcept>
#include <string>

#include "skillforge/version.hpp"

namespace skillforge {

// The user gave something wrong: a config value, a file, a behaviour. The message names the
// file (and line, where there is one) and says what to do.
class SKILLFORGE_EXPORT InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Something failed while running: a simulation diverged, a worker died.
class SKILLFORGE_EXPORT RuntimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A simulator lost its world in the middle of an experiment (its server crashed or hung) and has
// made a new one: the experiment is worth running again, and the kernel does (a few times).
class SKILLFORGE_EXPORT SimulatorRestarted : public RuntimeError {
 public:
  using RuntimeError::RuntimeError;
};

}  // namespace skillforge
