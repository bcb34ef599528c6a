#pragma once
// The run's progress line on stderr, every scene.progress_seconds: strain reached, steps per
// second, MLUPS and the time left. On a terminal it rewrites one line; otherwise one per report.
#include <chrono>
#include <string>

namespace rbc::run {

std::string hms(double seconds);  // "1h05m", "3m07s", "42s"; "?" when not finite

class ProgressLine {
 public:
  ProgressLine(bool on, double every_seconds, double t_end, long long total_steps, long long first_step,
               double lattice_updates_per_step);
  bool due();  // a report is due now (and is then counted as made)
  void print(long long steps_done, double strain) const;
  void finish() const;  // ends a rewritten line

 private:
  bool on_, tty_;
  double every_, t_end_, lups_;
  long long total_, first_;
  std::chrono::steady_clock::time_point t0_, last_;
};

}  // namespace rbc::run
