// Records a replay from the cycles of one or more experiments (`skillforge run --record`, and the
// initial and best behaviour of an optimization). A new experiment starts a new segment: the
// simulator's clock going back to the start marks it.
#pragma once

#include <filesystem>
#include <string>

#include "experiment/experiment.hpp"
#include "report/replay.hpp"

namespace skillforge::kernel {

class ReplayRecorder {
 public:
  explicit ReplayRecorder(std::string title);
  CycleObserver observer();
  const Replay& replay() const { return replay_; }
  void write(const std::filesystem::path& file) const { writeReplay(replay_, file); }

 private:
  void record(const Simulator& simulator, const Perception& perception, const GroundTruth& truth);
  Replay replay_;
  double last_time_s_ = -1;
};

}  // namespace skillforge::kernel
