#pragma once
// How steady or how periodic a sampled observable is over the part of a run that should be
// (docs/stability.md, "Quality"): a stable run can still swing, and this says by how much.
//   steady:   fluctuation = sigma / |mean| over the window;
//   periodic: fluctuation = RMS of what the mean and the first three harmonics of f leave over
//             the window, over the RMS of those harmonics (what a periodic response does not
//             explain; D and N1 oscillate at 2f, so the second harmonic counts as signal).
// Both are 0 for a signal that has settled exactly, and NaN where the scale is 0 (a column
// that is identically 0).
// In steady shear a column can be periodic by physics (a tumbling or swinging cell, Keller &
// Skalak 1982) or by a mesh pattern carried round by tank-treading: dominant_period finds the
// period of the largest sinusoid in the window, and the periodic fluctuation at that period says
// how much a periodic state leaves unexplained.
#include <string>
#include <utility>
#include <vector>

namespace rbc::analysis {

double steady_fluctuation(const std::vector<double>& x);
double periodic_fluctuation(const std::vector<double>& t, const std::vector<double>& x, double f);

// The period P in [p_min, p_max] whose least-squares sinusoid (with a mean) explains the most of
// the signal (leaves the least residual), on a grid of 400 log-spaced periods (1.2% apart at p_max/p_min = 100), refined by a
// golden-section search between the best grid point's neighbours. NaN for fewer than 8 samples.
double dominant_period(const std::vector<double>& t, const std::vector<double>& x, double p_min, double p_max);

// A steady-shear column's periodic reading: the dominant period over the window (at least 1.5
// cycles in it, at least 4 samples per period), the periodic fluctuation at 1/period, and the
// spread of the column's means over the whole periods in the window, counted back from its end
// (sigma/|mean| of those means; NaN for fewer than 2 whole periods): what a mean over whole
// periods, the value to quote for a tumbling cell, still varies by.
struct PeriodicReading {
  double period = 0, residual = 0, period_means = 0;
  int periods = 0;
};
PeriodicReading periodic_reading(const std::vector<double>& t, const std::vector<double>& x);

// The fluctuation of each column of a time series over t >= t_from (steady, or periodic at f),
// and a warning for each headline column above the bound.
struct QualityReport {
  bool periodic = false;
  double t_from = 0;
  std::vector<std::pair<std::string, double>> fluctuation;  // in the columns' order
  std::vector<std::pair<std::string, PeriodicReading>> readings;  // steady shear only, same order
  std::vector<std::string> warnings;
};
inline constexpr double kFluctuationWarning = 0.02;  // 2%: the bound docs/stability.md sets for mu_sp and D
QualityReport assess_quality(const std::vector<std::string>& names, const std::vector<std::vector<double>>& columns,
                             bool periodic, double f, double t_from);

}  // namespace rbc::analysis
