// Recordings of the official server, as test data (tests/data/server-recordings): one folder
// each, under a folder naming its set (training or validation), holding
//   run.cfg      the run config recorded (a probe's, or @include of a shipped one)
//   server.csv   every cycle on rcssserver3d, as `skillforge run --trace` writes it
//   outcome.json what the experiment measured there (`skillforge run --json`)
// made by that folder's record.sh. They let a simulator be held against the server without one.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "tools/simulator_comparison.hpp"

namespace skillforge::kernel {

struct ServerRecording {
  std::string name;                 // the folder's: "strike_fast"
  std::string set;                  // its parent's: "training", "validation"
  std::filesystem::path config;     // run.cfg
  ExperimentRecording server;       // its data and every cycle, from outcome.json and server.csv
};

// Every recording under `dir` (set/name/), in order of set and name. Throws InputError naming the
// file for a recording that lacks a file or whose files do not read.
std::vector<ServerRecording> readServerRecordings(const std::filesystem::path& dir);

// One trace as `skillforge run --trace` wrote it: every cycle's joint angles and ground truth.
ExperimentRecording readTrace(const std::filesystem::path& csv);

// The experiments `skillforge run --json` printed to `json` (at least one). Throws InputError
// naming the file; `unreadable` ends the line when the file cannot be read (what writes it).
std::vector<ExperimentOutcome> readOutcomes(const std::filesystem::path& json, const std::string& unreadable);

}  // namespace skillforge::kernel
