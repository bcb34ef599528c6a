#include "core/run/progress_line.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace rbc::run {

std::string hms(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  char b[32];
  const long long t = static_cast<long long>(s + 0.5);
  if (t >= 3600)
    std::snprintf(b, sizeof b, "%lldh%02lldm", t / 3600, (t / 60) % 60);
  else if (t >= 60)
    std::snprintf(b, sizeof b, "%lldm%02llds", t / 60, t % 60);
  else
    std::snprintf(b, sizeof b, "%llds", t);
  return b;
}

ProgressLine::ProgressLine(bool on, double every_seconds, double t_end, long long total_steps, long long first_step,
                           double lattice_updates_per_step)
    : on_(on), tty_(isatty(2)), every_(every_seconds), t_end_(t_end), lups_(lattice_updates_per_step),
      total_(total_steps), first_(first_step), t0_(std::chrono::steady_clock::now()), last_(t0_) {}

bool ProgressLine::due() {
  if (!on_) return false;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < every_) return false;
  last_ = now;
  return true;
}

void ProgressLine::print(long long done, double strain) const {
  const double el = std::chrono::duration<double>(last_ - t0_).count();
  const double sps = (done - first_) / el;
  std::fprintf(stderr, "%sstrain %9.3f / %.3f (%5.1f%%)  %9.1f steps/s  %8.2f MLUPS  ETA %s%s", tty_ ? "\r" : "",
               strain, t_end_, 100.0 * done / total_, sps, sps * lups_ * 1e-6, hms((total_ - done) / sps).c_str(),
               tty_ ? "  " : "\n");
}

void ProgressLine::finish() const {
  if (on_ && tty_) std::fprintf(stderr, "\n");
}

}  // namespace rbc::run
