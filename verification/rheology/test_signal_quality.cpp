// The run's quality indicator (core/analysis/signal_quality.hpp, docs/stability.md "Quality"):
// each fluctuation is checked against a signal whose value is known in closed form, and the
// warning is checked on a swinging series and on a settled one. The swing is the one a stable
// but noisy capsule shows (C = 10, Ca0 = 0.01, a0 = 8: D between 0.0205 and 0.0246 with a period
// of about 2.5 strain, docs/stability.md); the settled series is the same mean with 0.1% noise.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/analysis/signal_quality.hpp"

using namespace rbc;

namespace {
std::vector<double> times(int n, double dt) {
  std::vector<double> t(n);
  for (int k = 0; k < n; ++k) t[k] = k * dt;
  return t;
}
}  // namespace

// A sine of amplitude a about m: sigma = a / sqrt(2) (over whole periods), so sigma/|m| = a/(m sqrt 2).
TEST(SignalQuality, SteadyFluctuationIsSigmaOverTheMean) {
  const auto t = times(1000, 0.01);  // 4 whole periods of 2.5
  std::vector<double> x;
  for (double s : t) x.push_back(0.0225 + 0.00205 * std::sin(2 * M_PI * s / 2.5));
  // The sample standard deviation over 1000 samples of whole periods: a/sqrt(2) (1 + O(1/n)).
  EXPECT_NEAR(analysis::steady_fluctuation(x), 0.00205 / (0.0225 * std::sqrt(2.0)), 1e-3 * 0.0644);
  EXPECT_TRUE(std::isnan(analysis::steady_fluctuation(std::vector<double>(10, 0.0))));
}

// Harmonics 1 to 3 are the periodic part: a signal made of them fluctuates by 0 (round-off); a
// 4th harmonic of RMS r on top of a first harmonic of RMS s gives r/s exactly.
TEST(SignalQuality, PeriodicFluctuationIsWhatThreeHarmonicsLeave) {
  const double f = 0.5;
  const auto t = times(800, 0.01);  // 4 periods
  std::vector<double> x, y;
  for (double s : t) {
    const double w = 2 * M_PI * f * s;
    x.push_back(1.0 + 0.3 * std::cos(w + 0.4) + 0.1 * std::sin(2 * w) + 0.02 * std::cos(3 * w));
    y.push_back(0.3 * std::cos(w) + 0.006 * std::cos(4 * w));
  }
  EXPECT_LT(analysis::periodic_fluctuation(t, x, f), 1e-12);
  // RMS of 0.006 cos 4w over RMS of 0.3 cos w: 0.02, up to the 4th harmonic's leakage into the
  // least-squares fit over whole periods (zero).
  EXPECT_NEAR(analysis::periodic_fluctuation(t, y, f), 0.02, 1e-9);
}

TEST(SignalQuality, WarnsOnTheSwingNotOnTheSettledRun) {
  const auto t = times(1500, 0.01);
  std::mt19937_64 rng(1);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> swing, settled, mu;
  for (double s : t) {
    swing.push_back(0.0225 + 0.00205 * std::sin(2 * M_PI * s / 2.5));
    settled.push_back(0.0225 * (1 + 0.001 * noise(rng)));
    mu.push_back(0.04);
  }
  const std::vector<std::string> names = {"t", "gamma_dot", "wall_stress", "mu_sp", "taylor_D"};
  const auto bad = analysis::assess_quality(names, {t, std::vector<double>(t.size(), 1.0), mu, mu, swing}, false, 0,
                                            7.5);
  ASSERT_EQ(bad.warnings.size(), 1u);
  EXPECT_NE(bad.warnings[0].find("taylor_D fluctuates by 6."), std::string::npos) << bad.warnings[0];
  EXPECT_NE(bad.warnings[0].find("over t >= 7.5"), std::string::npos) << bad.warnings[0];
  const auto good = analysis::assess_quality(names, {t, std::vector<double>(t.size(), 1.0), mu, mu, settled}, false,
                                             0, 7.5);
  EXPECT_TRUE(good.warnings.empty());
  ASSERT_EQ(good.fluctuation.size(), 3u);  // gamma_dot, the input, is left out
  EXPECT_EQ(good.fluctuation[2].first, "taylor_D");
  EXPECT_NEAR(good.fluctuation[2].second, 0.001, 0.0002);  // the noise's 0.1%, within its sampling error
}

// In steady shear the dominant period is found to within the grid's refinement: a sinusoid of
// period 2.5 (the capsule's swing) in 0.1% noise over 6 periods; the periodic residual at that
// period is the noise over the sinusoid's RMS (0.001 x 0.0225 / (0.00205 / sqrt 2) = 1.6%), within
// its sampling error. Pure noise has no period that explains it: its residual stays near 1.
TEST(SignalQuality, DominantPeriodAndItsResidual) {
  const auto t = times(1500, 0.01);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> x, n;
  for (double s : t) {
    x.push_back(0.0225 + 0.00205 * std::sin(2 * M_PI * s / 2.5) + 0.0225 * 0.001 * noise(rng));
    n.push_back(1.0 + 0.05 * noise(rng));
  }
  const auto r = analysis::periodic_reading(t, x);
  EXPECT_NEAR(r.period, 2.5, 1e-3 * 2.5);  // the noise moves the best-fit period by ~1e-4 here
  EXPECT_NEAR(r.residual, 0.0225 * 0.001 / (0.00205 / std::sqrt(2.0)), 0.003);
  EXPECT_GT(analysis::periodic_reading(t, n).residual, 0.8);  // 7 fitted terms of 1500 noisy samples
}

// A tumbling cell's mu_sp (period 11.5 strain, +-28% with a second harmonic, as the paper's RBC in
// steady shear, docs/stability.md) is warned about as periodic, with its period; 5% white noise
// is warned about as not settled.
TEST(SignalQuality, WarnsThatATumblingSignalIsPeriodicAndNoiseIsNot) {
  std::vector<double> t;
  for (int k = 0; k <= 600; ++k) t.push_back(30.0 + 0.05 * k);  // t >= 30 over 30 strain units
  std::mt19937_64 rng(4);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> tumbling, noisy, one(t.size(), 1.0), d(t.size(), 0.02);
  for (double s : t) {
    const double w = 2 * M_PI * s / 11.5;
    tumbling.push_back(0.05 * (1 + 0.28 * std::cos(w) + 0.08 * std::cos(2 * w + 0.3)));
    noisy.push_back(0.05 * (1 + 0.05 * noise(rng)));
  }
  const std::vector<std::string> names = {"t", "gamma_dot", "wall_stress", "mu_sp", "taylor_D"};
  const auto a = analysis::assess_quality(names, {t, one, one, tumbling, d}, false, 0, 30);
  ASSERT_EQ(a.warnings.size(), 1u);
  EXPECT_NE(a.warnings[0].find("mu_sp fluctuates by 20."), std::string::npos) << a.warnings[0];
  EXPECT_NE(a.warnings[0].find("but periodically: period 11.5"), std::string::npos) << a.warnings[0];
  ASSERT_EQ(a.readings.size(), 3u);
  EXPECT_EQ(a.readings[1].first, "mu_sp");
  EXPECT_LT(a.readings[1].second.residual, 1e-6);  // two harmonics of the found period: explained
  const auto b = analysis::assess_quality(names, {t, one, one, noisy, d}, false, 0, 30);
  ASSERT_EQ(b.warnings.size(), 1u);
  EXPECT_NE(b.warnings[0].find("has not settled to a steady state"), std::string::npos) << b.warnings[0];
}

// A tumbling-like column whose shape changes from one period to the next (a third harmonic that
// comes and goes, as the paper's RBC does in steady shear) is not periodic enough for the
// harmonics, but its means over whole periods agree: the warning says so and gives the spread.
TEST(SignalQuality, MeansOverWholePeriodsOfAnIrregularTumble) {
  std::vector<double> t;
  for (int k = 0; k <= 600; ++k) t.push_back(30.0 + 0.05 * k);
  std::vector<double> mu, one(t.size(), 1.0), d(t.size(), 0.02);
  for (double s : t) {
    const double w = 2 * M_PI * s / 9.32;
    mu.push_back(0.0686 * (1 + 0.2 * std::cos(w) + 0.12 * std::sin(0.37 * w) * std::cos(5 * w)));
  }
  const std::vector<std::string> names = {"t", "gamma_dot", "wall_stress", "mu_sp", "taylor_D"};
  const auto q = analysis::assess_quality(names, {t, one, one, mu, d}, false, 0, 30);
  ASSERT_EQ(q.warnings.size(), 1u);
  const analysis::PeriodicReading& p = q.readings[1].second;
  EXPECT_NEAR(p.period, 9.32, 0.05);
  EXPECT_GT(p.residual, 0.02);  // the changing fifth harmonic is not explained by three
  EXPECT_EQ(p.periods, 3);      // 30 strain units hold 3 whole periods of 9.32
  EXPECT_LT(p.period_means, 0.02);
  EXPECT_NE(q.warnings[0].find("its means over the 3 whole periods differ by"), std::string::npos) << q.warnings[0];
}
