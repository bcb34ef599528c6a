#include "core/analysis/signal_quality.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/Dense>

namespace rbc::analysis {

double steady_fluctuation(const std::vector<double>& x) {
  if (x.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  double mean = 0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double var = 0;
  for (double v : x) var += (v - mean) * (v - mean);
  const double sigma = std::sqrt(var / static_cast<double>(x.size() - 1));
  return mean != 0 ? sigma / std::fabs(mean) : std::numeric_limits<double>::quiet_NaN();
}

// Least squares x ~ m + sum_{h=1..3} (a_h cos h w t + b_h sin h w t), w = 2 pi f: the RMS of the
// residual and the RMS of the fitted oscillation.
struct HarmonicFit {
  double residual, harmonics;
};
static HarmonicFit harmonic_fit(const std::vector<double>& t, const std::vector<double>& x, double f) {
  constexpr int H = 3;
  const Eigen::Index n = static_cast<Eigen::Index>(t.size());
  Eigen::MatrixXd A(n, 2 * H + 1);
  Eigen::VectorXd b(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    A(j, 0) = 1.0;
    for (int h = 1; h <= H; ++h) {
      A(j, 2 * h - 1) = std::cos(2.0 * M_PI * h * f * t[j]);
      A(j, 2 * h) = std::sin(2.0 * M_PI * h * f * t[j]);
    }
    b(j) = x[j];
  }
  const Eigen::VectorXd p = A.colPivHouseholderQr().solve(b);
  const double rms = std::sqrt((A * p - b).squaredNorm() / static_cast<double>(n));
  double harmonics = 0;  // RMS of the fitted oscillation: sum over h of (a_h^2 + b_h^2)/2
  for (int k = 1; k <= 2 * H; ++k) harmonics += 0.5 * p(k) * p(k);
  return {rms, std::sqrt(harmonics)};
}

double periodic_fluctuation(const std::vector<double>& t, const std::vector<double>& x, double f) {
  if (t.size() < 8) return std::numeric_limits<double>::quiet_NaN();
  const HarmonicFit h = harmonic_fit(t, x, f);
  return h.harmonics > 0 ? h.residual / h.harmonics : std::numeric_limits<double>::quiet_NaN();
}

// What the least-squares fit x ~ m + a cos wt + b sin wt explains: |x|^2 - |x - fit|^2 = p . (A^T x).
// (Its amplitude is not the criterion: over a window that is not a whole number of periods the
// amplitude peaks off the true period, while the explained part is largest at it.)
static double sinusoid_explained(const std::vector<double>& t, const std::vector<double>& x, double w) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (std::size_t j = 0; j < t.size(); ++j) {
    const Eigen::Vector3d r(1.0, std::cos(w * t[j]), std::sin(w * t[j]));
    A += r * r.transpose();
    b += x[j] * r;
  }
  return A.ldlt().solve(b).dot(b);
}

double dominant_period(const std::vector<double>& t, const std::vector<double>& x, double p_min, double p_max) {
  constexpr int K = 400;
  if (t.size() < 8 || !(p_min > 0) || !(p_max > p_min)) return std::numeric_limits<double>::quiet_NaN();
  const double l0 = std::log(p_min), dl = (std::log(p_max) - l0) / (K - 1);
  std::vector<double> amp(K);
  int best = 0;
  for (int k = 0; k < K; ++k) {
    amp[k] = sinusoid_explained(t, x, 2.0 * M_PI / std::exp(l0 + k * dl));
    if (amp[k] > amp[best]) best = k;
  }
  // Golden-section search, within 3 grid steps of the best one (in log P), for the period whose
  // mean and three harmonics leave the least residual (a second harmonic moves the single
  // sinusoid's optimum a little): 60 steps shrink the bracket by 0.618^60 ~ 3e-13.
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = l0 + std::max(best - 3, 0) * dl, b = l0 + std::min(best + 3, K - 1) * dl;
  auto A = [&](double l) { return -harmonic_fit(t, x, std::exp(-l)).residual; };
  double c = b - g * (b - a), d = a + g * (b - a), fc = A(c), fd = A(d);
  for (int it = 0; it < 60; ++it) {
    if (fc > fd) b = d, d = c, fd = fc, c = b - g * (b - a), fc = A(c);
    else a = c, c = d, fc = fd, d = a + g * (b - a), fd = A(d);
  }
  return std::exp(0.5 * (a + b));
}

PeriodicReading periodic_reading(const std::vector<double>& t, const std::vector<double>& x) {
  PeriodicReading r{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  if (t.size() < 8) return r;
  const double span = t.back() - t.front(), dt = span / static_cast<double>(t.size() - 1);
  r.period = dominant_period(t, x, 4 * dt, span / 1.5);
  if (!std::isfinite(r.period)) return r;
  r.residual = periodic_fluctuation(t, x, 1.0 / r.period);
  std::vector<double> means;  // whole periods [end - (k+1) P, end - k P)
  for (int k = 0; t.back() - (k + 1) * r.period >= t.front() - 0.5 * dt; ++k) {
    const double hi = t.back() - k * r.period, lo = hi - r.period;
    double s = 0;
    int n = 0;
    for (std::size_t j = 0; j < t.size(); ++j)
      if (t[j] > lo && t[j] <= hi) s += x[j], ++n;
    if (n > 0) means.push_back(s / n);
  }
  r.periods = static_cast<int>(means.size());
  if (r.periods >= 2) r.period_means = steady_fluctuation(means);
  else r.period_means = std::numeric_limits<double>::quiet_NaN();
  return r;
}

QualityReport assess_quality(const std::vector<std::string>& names, const std::vector<std::vector<double>>& columns,
                             bool periodic, double f, double t_from) {
  QualityReport q;
  q.periodic = periodic;
  q.t_from = t_from;
  const std::vector<double>& t = columns.front();  // column 0 is t
  std::vector<std::size_t> rows;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t_from) rows.push_back(k);
  // The observables a reader quotes (timeseries.csv, docs/run-directory.md).
  const std::vector<std::string> headline = periodic ? std::vector<std::string>{"wall_stress", "mu_sp"}
                                                     : std::vector<std::string>{"wall_stress", "mu_sp", "taylor_D"};
  for (std::size_t c = 1; c < names.size(); ++c) {
    if (names[c] == "gamma_dot") continue;  // the input
    std::vector<double> tt, xx;
    for (std::size_t k : rows) tt.push_back(t[k]), xx.push_back(columns[c][k]);
    const double v = periodic ? periodic_fluctuation(tt, xx, f) : steady_fluctuation(xx);
    q.fluctuation.emplace_back(names[c], v);
    PeriodicReading p;
    if (!periodic) q.readings.emplace_back(names[c], p = periodic_reading(tt, xx));
    if (std::find(headline.begin(), headline.end(), names[c]) != headline.end() && v > kFluctuationWarning) {
      char b[400];
      // Means over whole periods are quoted only for a column the oscillation dominates (what its
      // mean and harmonics leave is at most half their RMS): for white noise over n samples the
      // residual is about sqrt(n/7), and averages over short "periods" of noise agree by chance.
      if (!periodic && p.residual > kFluctuationWarning && p.residual <= 0.5 &&
          p.period_means <= kFluctuationWarning)
        std::snprintf(b, sizeof b,
                      "%s fluctuates by %.1f%% of its mean over t >= %g (bound %.0f%%), with a period of %.3g strain "
                      "units; its means over the %d whole periods differ by %.2f%%: quote the mean over whole "
                      "periods (a tumbling or swinging cell; docs/stability.md, \"Quality\")",
                      names[c].c_str(), 100 * v, t_from, 100 * kFluctuationWarning, p.period, p.periods,
                      100 * p.period_means);
      else if (!periodic && p.residual <= kFluctuationWarning)  // a periodic state, not noise
        std::snprintf(b, sizeof b,
                      "%s fluctuates by %.1f%% of its mean over t >= %g (bound %.0f%%), but periodically: period "
                      "%.3g strain units, %.1f%% left by its mean and three harmonics (a tumbling or swinging "
                      "cell, or a membrane pattern carried round by tank-treading; docs/stability.md, \"Quality\")",
                      names[c].c_str(), 100 * v, t_from, 100 * kFluctuationWarning, p.period, 100 * p.residual);
      else
        std::snprintf(b, sizeof b,
                      "%s fluctuates by %.1f%% %s over t >= %g (bound %.0f%%): the run has not settled to %s "
                      "(docs/stability.md, \"Quality\")",
                      names[c].c_str(), 100 * v, periodic ? "of its periodic part" : "of its mean", t_from,
                      100 * kFluctuationWarning, periodic ? "a periodic state" : "a steady state");
      q.warnings.push_back(b);
    }
  }
  return q;
}

}  // namespace rbc::analysis
