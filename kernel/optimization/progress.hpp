// How a long run shows it is alive: on a terminal, one line redrawn in place with a bar, the
// iteration, the best fitness and the time left; otherwise (a log file, CI) a plain line every
// 5% of the budget.
#pragma once

#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

namespace skillforge::kernel {

class Progress {
 public:
  // `total` iterations or evaluations (0: unknown), `unit` names them.
  Progress(std::ostream& out, bool terminal, std::uint64_t total, std::string unit);
  void update(std::uint64_t done, std::uint64_t evaluations, bool any_best, double best, const std::string& status);
  // Ends the redrawn line.
  void finish();

 private:
  std::ostream& out_;
  bool terminal_;
  std::uint64_t total_, next_report_ = 0;
  std::string unit_;
  std::chrono::steady_clock::time_point started_;
  bool drawn_ = false;
};

}  // namespace skillforge::kernel
