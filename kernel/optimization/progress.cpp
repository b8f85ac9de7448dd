#include "optimization/progress.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace skillforge::kernel {
namespace {

std::string duration(double seconds) {
  std::ostringstream out;
  const long s = std::lround(seconds);
  if (s >= 3600) out << s / 3600 << "h" << (s % 3600) / 60 << "m";
  else if (s >= 60) out << s / 60 << "m" << s % 60 << "s";
  else out << s << "s";
  return out.str();
}

}  // namespace

Progress::Progress(std::ostream& out, bool terminal, std::uint64_t total, std::string unit)
    : out_(out), terminal_(terminal), total_(total), unit_(std::move(unit)), started_(std::chrono::steady_clock::now()) {}

void Progress::update(std::uint64_t done, std::uint64_t evaluations, bool any_best, double best,
                      const std::string& status) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  std::ostringstream line;
  if (terminal_ && total_ > 0) {
    const double fraction = std::min(1.0, double(done) / double(total_));
    const int filled = static_cast<int>(fraction * 30);
    line << '[' << std::string(std::size_t(filled), '#') << std::string(std::size_t(30 - filled), '.') << "] ";
  }
  line << unit_ << ' ' << done;
  if (total_) line << '/' << total_;
  line << "  evaluations " << evaluations;
  if (any_best) line << "  best " << best;
  if (total_ && done > 0 && done < total_) line << "  ETA " << duration(elapsed * double(total_ - done) / double(done));
  if (!terminal_ && !status.empty()) line << "  " << status;
  if (terminal_) {
    out_ << '\r' << line.str() << "\x1b[K" << std::flush;
    drawn_ = true;
  } else if (done >= next_report_ || (total_ && done >= total_)) {
    out_ << line.str() << '\n';
    next_report_ = done + std::max<std::uint64_t>(1, total_ / 20);
  }
}

void Progress::finish() {
  if (drawn_) out_ << '\n';
  drawn_ = false;
}

}  // namespace skillforge::kernel
