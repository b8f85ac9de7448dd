// Runs of one experiment drawn over each other, seen from above (x-y): each run's torso, both
// feet and the ball, in a colour family of its own, so where two simulators part is seen at a
// glance (skillforge compare --out).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "skillforge/world.hpp"

namespace skillforge::kernel {

struct OverlaidRun {
  std::string tag;    // a short name for the legend: "A"
  std::string label;  // what the run is: "simspark (configs/simulation/simspark.cfg)"
  const std::vector<GroundTruth>* cycles;  // every cycle of the run
};

// Throws InputError when the file cannot be written.
void writePathOverlay(const std::filesystem::path& file, const std::string& title, const std::vector<OverlaidRun>& runs);

}  // namespace skillforge::kernel
