// Every cycle of an experiment as a CSV row: time, the torso's pose, the ball, what the agent
// perceived and the speed commands, for plots and for checking a behaviour by eye.
#pragma once

#include <filesystem>
#include <fstream>

#include "experiment/experiment.hpp"

namespace skillforge::kernel {

class TraceWriter {
 public:
  // Throws InputError when the file cannot be written.
  explicit TraceWriter(const std::filesystem::path& file);
  CycleObserver observer();

 private:
  void write(const Perception& p, const GroundTruth& g, const JointVelocities& command);
  std::filesystem::path file_;
  std::ofstream out_;
};

}  // namespace skillforge::kernel
