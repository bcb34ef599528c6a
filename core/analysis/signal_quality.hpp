#pragma once
// How steady or how periodic a sampled observable is over the part of a run that should be
// (docs/stability.md, "Quality"): a stable run can still swing, and this says by how much.
//   steady:   fluctuation = sigma / |mean| over the window;
//   periodic: fluctuation = RMS of what the mean and the first three harmonics of f leave over
//             the window, over the RMS of those harmonics (what a periodic response does not
//             explain; D and N1 oscillate at 2f, so the second harmonic counts as signal).
// Both are 0 for a signal that has settled exactly, and NaN where the scale is 0 (a column
// that is identically 0).
#include <string>
#include <utility>
#include <vector>

namespace rbc::analysis {

double steady_fluctuation(const std::vector<double>& x);
double periodic_fluctuation(const std::vector<double>& t, const std::vector<double>& x, double f);

// The fluctuation of each column of a time series over t >= t_from (steady, or periodic at f),
// and a warning for each headline column above the bound.
struct QualityReport {
  bool periodic = false;
  double t_from = 0;
  std::vector<std::pair<std::string, double>> fluctuation;  // in the columns' order
  std::vector<std::string> warnings;
};
inline constexpr double kFluctuationWarning = 0.02;  // 2%: the bound docs/stability.md sets for mu_sp and D
QualityReport assess_quality(const std::vector<std::string>& names, const std::vector<std::vector<double>>& columns,
                             bool periodic, double f, double t_from);

}  // namespace rbc::analysis
