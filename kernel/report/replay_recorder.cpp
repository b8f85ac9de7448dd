#include "report/replay_recorder.hpp"

namespace skillforge::kernel {

ReplayRecorder::ReplayRecorder(std::string title) { replay_.title = std::move(title); }

CycleObserver ReplayRecorder::observer() {
  return [this](const Simulator& s, const Perception& p, const GroundTruth& g, const JointVelocities&) {
    record(s, p, g);
  };
}

void ReplayRecorder::record(const Simulator& simulator, const Perception& perception, const GroundTruth& truth) {
  if (replay_.frames.empty()) {
    replay_.bodies = simulator.bodyModels();
    replay_.cycle_s = simulator.cycle_s();
  }
  if (replay_.frames.empty() || perception.time_s < last_time_s_)
    replay_.segments.push_back({replay_.frames.size(), "experiment " + std::to_string(replay_.segments.size() + 1)});
  last_time_s_ = perception.time_s;
  ReplayFrame frame{perception.time_s, truth.ball_position_m, simulator.bodyPoses()};
  if (frame.bodies.size() != replay_.bodies.size()) frame.bodies.clear();  // a simulator that cannot tell
  replay_.frames.push_back(std::move(frame));
}

}  // namespace skillforge::kernel
