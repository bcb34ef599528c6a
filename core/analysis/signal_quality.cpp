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

// Least squares x ~ m + sum_{h=1..3} (a_h cos h w t + b_h sin h w t), w = 2 pi f.
double periodic_fluctuation(const std::vector<double>& t, const std::vector<double>& x, double f) {
  constexpr int H = 3;
  const Eigen::Index n = static_cast<Eigen::Index>(t.size());
  if (n < 2 * H + 2) return std::numeric_limits<double>::quiet_NaN();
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
  return harmonics > 0 ? rms / std::sqrt(harmonics) : std::numeric_limits<double>::quiet_NaN();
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
    if (std::find(headline.begin(), headline.end(), names[c]) != headline.end() && v > kFluctuationWarning) {
      char b[256];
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
