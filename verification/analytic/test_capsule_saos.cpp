// Small-deformation SAOS theory of a dilute capsule suspension (core/analytic/capsule_saos.hpp):
// its limits (Einstein, Oldroyd's emulsion high-frequency limit, rigid interior), the low-frequency
// expansion against the steady first-order viscosity, the mode form against the closed form, the ODE
// and stresslet printed in the header against the closed form, eta'' >= 0 and its peak near omega t1 = 1,
// and the Kramers-Kronig relations. Every tolerance says where it comes from.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "core/analytic/capsule_saos.hpp"

using namespace rbc;
using analytic::capsule_saos;
using cd = std::complex<double>;

namespace {

struct Law {
  std::string name;
  double C;
};
const std::vector<Law> kLaws = {{"neo-hookean", 1.0}, {"skalak", 1.0}, {"skalak", 10.0}, {"skalak", 100.0}};
const std::vector<double> kLambdas = {0.2, 1.0, 5.0};

cd eta_star(const analytic::CapsuleSaos& r) { return {r.eta_prime, -r.eta_double_prime}; }

// Trapezoid rule in u = ln(x/x0) over [-L, L] on points offset by h/2 (never x = x0 itself).
double log_integral(const std::function<double(double)>& f, double x0, double h, double L = 40.0) {
  double sum = 0;
  for (double u = -L + h / 2; u < L; u += h) {
    const double x = x0 * std::exp(u);
    sum += f(x) * x;
  }
  return sum * h;
}

}  // namespace

// (a) Gs -> inf (Ca0 -> 0): eta' -> mu0 (1 + 5 phi/2), eta'' -> 0, for every f_in, lambda and law.
TEST(CapsuleSaos, RigidLimitIsEinstein) {
  for (const auto& law : kLaws)
    for (double lam : kLambdas)
      for (double f : {0.01, 1.0, 100.0}) {
        const auto r = capsule_saos(f, 1e-10, lam, law.name, law.C);
        // [eta'] = 5/2 + O(W^2) with W <= 6.3e-8 and coefficients O(100): 1e-12 covers it and rounding.
        EXPECT_NEAR(r.eta_prime, 2.5, 1e-12) << law.name << " C=" << law.C << " lambda=" << lam << " f=" << f;
        // [eta''] = W sum g_j tau_j + O(W^3): positive, below that bound (1e-9 relative slack for rounding).
        EXPECT_GT(r.eta_double_prime, 0.0);
        EXPECT_LE(r.eta_double_prime, r.W * (r.g1 * r.tau1 + r.g2 * r.tau2) * (1 + 1e-9));
      }
}

// (b) omega -> inf: the membrane cannot follow, its tensions vanish and the capsule acts as a drop
// without interfacial tension: Oldroyd (1953)'s eta_inf = 5(lambda - 1)/(2 lambda + 3); 0 at lambda = 1.
TEST(CapsuleSaos, HighFrequencyIsOldroydEmulsionLimit) {
  for (const auto& law : kLaws)
    for (double lam : {0.2, 1.0, 5.0, 20.0}) {
      const auto r = capsule_saos(1e9, 0.05, lam, law.name, law.C);  // W = 3.1e8
      const double einf = 5 * (lam - 1) / (2 * lam + 3);
      EXPECT_DOUBLE_EQ(r.eta_inf, einf);
      // remainder sum g_j/(W tau_j)^2 <= 2.5/(W tau2)^2; tau2 >= 0.0079 here: < 1e-9
      EXPECT_NEAR(r.eta_prime, einf, 1e-9) << law.name << " C=" << law.C << " lambda=" << lam;
      // eta'' = sum g_j/(W tau_j) + O(W^-3): below 2.5/(W tau2) = 1e-6
      EXPECT_GT(r.eta_double_prime, 0.0);
      EXPECT_LT(r.eta_double_prime, 2.5 / (r.W * r.tau2));
    }
  EXPECT_DOUBLE_EQ(capsule_saos(1.0, 0.05, 1.0, "neo-hookean").eta_inf, 0.0);
}

// (c) lambda -> inf: a rigid interior, Einstein at every frequency (the lambda^2 terms of N and D, 19/38).
TEST(CapsuleSaos, RigidInteriorIsEinsteinAtEveryFrequency) {
  for (double f : {0.1, 1.0, 10.0}) {
    const auto r = capsule_saos(f, 0.05, 1e7, "neo-hookean");
    // corrections O(1/(lambda W)) with W >= 0.031: 1e7 -> < 1e-4
    EXPECT_NEAR(r.eta_prime, 2.5, 1e-4) << f;
    EXPECT_LT(r.eta_double_prime, 1e-4) << f;
  }
}

// (b) omega -> 0 is steady shear at first order in Ca: the membrane is at rest in the frame that
// rotates with the vorticity, so the capsule is a rigid sphere and [eta'](0) = 5/2, for every
// lambda and law (Barthes-Biesel & Chhim 1981's correction starts at O(Ca^2)). The low-frequency
// expansion: [eta''] = (5/2)(b1 - a1) W + O(W^3) with a1 = A1/(16k), b1 = B1/(32k) (coefficients
// rewritten here from the header's comment), which must equal sum g_j tau_j (the mode form).
TEST(CapsuleSaos, LowFrequencyExpansionMatchesSteadyViscosity) {
  for (const auto& law : kLaws)
    for (double lam : kLambdas) {
      const double k = analytic::capsule_area_modulus(law.name, law.C);
      const double a1 = (26 * lam + 16 + k * (23 * lam - 16)) / (16 * k);
      const double b1 = (52 * lam + 48 + k * (46 * lam + 64)) / (32 * k);
      const auto r0 = capsule_saos(0.0, 0.05, lam, law.name, law.C);
      EXPECT_DOUBLE_EQ(r0.eta_prime, 2.5);
      EXPECT_DOUBLE_EQ(r0.eta_double_prime, 0.0);
      EXPECT_NEAR(r0.eta_0, 2.5, 0);
      const auto r = capsule_saos(1e-6, 0.05, lam, law.name, law.C);  // W = 3.1e-7
      const double slope = 2.5 * (b1 - a1);
      // O(W^2) relative (W tau1 <= 5e-6 -> 2.5e-11) plus rounding of the difference 2.5 - eta' ~ 1e-16/1e-13
      EXPECT_NEAR(r.eta_double_prime / r.W, slope, 1e-8 * slope) << law.name << " lambda=" << lam;
      EXPECT_NEAR(r.g1 * r.tau1 + r.g2 * r.tau2, slope, 1e-12 * slope);
      // eta' = 5/2 - O(W^2): below 5/2, by less than W^2 sum g tau^2
      EXPECT_LE(r.eta_prime, 2.5);
      EXPECT_GE(r.eta_prime, 2.5 - r.W * r.W * (r.g1 * r.tau1 * r.tau1 + r.g2 * r.tau2 * r.tau2) - 1e-15);
    }
}

// The two-mode form eta_inf + sum g_j/(1 + i W tau_j) is the closed form; g_j > 0 (so eta'' >= 0) and
// g1 + g2 = eta_0 - eta_inf = 25/(2(2 lambda + 3)).
TEST(CapsuleSaos, ModesReproduceClosedForm) {
  for (const auto& law : kLaws)
    for (double lam : kLambdas) {
      const auto r = capsule_saos(1.0, 0.05, lam, law.name, law.C);
      EXPECT_GT(r.g1, 0.0);
      EXPECT_GT(r.g2, 0.0);
      EXPECT_GE(r.tau1, r.tau2);
      EXPECT_NEAR(r.g1 + r.g2, 25 / (2 * (2 * lam + 3)), 1e-12);  // rounding of the residues
      EXPECT_DOUBLE_EQ(r.t1, r.tau1 * 0.05);
      for (double W : {1e-3, 0.03, 0.3, 1.0, 3.0, 30.0}) {
        const cd modes = r.eta_inf + r.g1 / cd(1, W * r.tau1) + r.g2 / cd(1, W * r.tau2);
        const cd closed = analytic::capsule_intrinsic_viscosity(W, lam, r.k);
        EXPECT_LT(std::abs(modes - closed), 1e-12 * std::abs(closed)) << law.name << " lambda=" << lam << " W=" << W;
      }
    }
}

// The ODE and the stresslet written in the header's comment, solved here in the frequency domain,
// give the closed form; their steady state gives the rigid sphere's stresslet and the steady Taylor
// deformation D = (5/4)(2 + nu_s)/(1 + nu_s) Ca0 (Barthes-Biesel 1980; 25/12 Ca0 for NH, docs/accuracy.md).
TEST(CapsuleSaos, HeaderOdeAndStressletGiveClosedFormAndSteadyD) {
  for (const auto& law : kLaws)
    for (double lam : kLambdas) {
      const double k = analytic::capsule_area_modulus(law.name, law.C), P = (2 * lam + 3) * (19 * lam + 16);
      const double M11 = -4 * k * (lam + 4), M12 = 12 * (k * (lam + 4) - (6 * lam + 4));
      const double M21 = 2 * k * (7 * lam + 8), M22 = -2 * ((26 * lam + 24) + k * (21 * lam + 24));
      const double F1 = 5 * (19 * lam + 16), F2 = 2.5 * (19 * lam + 16);
      auto response = [&](double W) {  // (i W P - M) X = F, E = 1; Stresslet / ((20 pi/3) mu0 a^3 E)
        const cd a = cd(0, W * P) - M11, b = -M12, c = -M21, d = cd(0, W * P) - M22, det = a * d - b * c;
        const cd S = (d * F1 - b * F2) / det, T = (a * F2 - c * F1) / det;
        return 2 * (lam - 1) / (2 * lam + 3) + 4.0 * (6.0 * T - k * (S - 3.0 * T)) / (5 * (2 * lam + 3));
      };
      for (double W : {0.0, 0.01, 0.1, 0.3, 1.0, 10.0}) {
        const cd closed = analytic::capsule_intrinsic_viscosity(W, lam, k);
        EXPECT_LT(std::abs(2.5 * response(W) - closed), 1e-12 * std::abs(closed)) << law.name << " W=" << W;
      }
      // steady: S = -(M^-1 F); D = S/2 per unit gd0 (section of x.S.x by the shear plane), in Ca0
      const double det = M11 * M22 - M12 * M21;
      const double S0 = -(M22 * F1 - M12 * F2) / det;
      const double nu = (k - 1) / (k + 1);
      EXPECT_NEAR(S0 / 2, 1.25 * (2 + nu) / (1 + nu), 1e-12) << law.name << " lambda=" << lam;
      EXPECT_NEAR(analytic::capsule_steady_taylor_D_over_Ca0(k), S0 / 2, 1e-12);
    }
  EXPECT_NEAR(analytic::capsule_steady_taylor_D_over_Ca0(3.0), 25.0 / 12.0, 1e-15);
}

// The small-strain moduli: NH and Skalak C = 1 coincide (both K = 3 Gs); C -> inf is a one-mode
// Jeffreys model with t1 = (23 lambda + 32)/16 Ca0 and retardation (23 lambda - 16)/16 Ca0.
TEST(CapsuleSaos, MembraneLawsAndAreaIncompressibleLimit) {
  for (double f : {0.1, 1.0, 10.0}) {
    const auto nh = capsule_saos(f, 0.05, 5.0, "neo-hookean"), sk = capsule_saos(f, 0.05, 5.0, "skalak", 1.0);
    EXPECT_EQ(nh.eta_prime, sk.eta_prime);
    EXPECT_EQ(nh.eta_double_prime, sk.eta_double_prime);
    for (double lam : kLambdas) {
      const auto r = capsule_saos(f, 0.05, lam, "skalak", 1e8);
      const double W = 2 * M_PI * f * 0.05;
      const cd jeffreys = 2.5 * cd(1, W * (23 * lam - 16) / 16) / cd(1, W * (23 * lam + 32) / 16);
      // corrections O(1/k) = O(1/C) = 1e-8, times coefficients O(W^2 B2) <= 1e3: 1e-5
      EXPECT_LT(std::abs(eta_star(r) - jeffreys), 1e-5) << "lambda=" << lam << " f=" << f;
    }
  }
  EXPECT_NEAR(capsule_saos(1.0, 0.05, 1.0, "skalak", 1e8).tau1, 55.0 / 16, 1e-6);
}

// eta'' >= 0 everywhere and, the slow mode carrying most of the strength (g2/g1 <= 0.41 here), it
// peaks near omega t1 = 1 (exactly 1 for one Maxwell mode). Exact bounds on the peak value: at least
// g1/2 (eta'' at omega t1 = 1 is g1/2 plus the fast mode's positive part) and at most (g1 + g2)/2 (each
// mode's maximum is g_j/2). Its position: within [0.9, 1.25]/t1 (observed 1.00-1.12, printed), a
// band that a mistaken t1 (e.g. the fast time, or tau instead of tau Ca0) misses by far.
TEST(CapsuleSaos, EtaDoublePrimeNonNegativeAndPeaksNearOmegaT1) {
  for (const auto& law : kLaws)
    for (double lam : {1.0, 5.0}) {
      double best = -1, f_best = 0;
      const double Ca0 = 0.05;
      for (int i = -4000; i <= 4000; ++i) {
        const double f = std::pow(10.0, i / 1000.0);
        const auto r = capsule_saos(f, Ca0, lam, law.name, law.C);
        ASSERT_GE(r.eta_double_prime, 0.0) << f;
        ASSERT_LE(r.delta, 0.0);
        ASSERT_GE(r.delta, -M_PI / 2);
        if (r.eta_double_prime > best) best = r.eta_double_prime, f_best = f;
      }
      const auto r = capsule_saos(f_best, Ca0, lam, law.name, law.C);
      const double x = 2 * M_PI * f_best * r.t1;
      std::printf("  %-11s C=%-5g lambda=%g: t1=%.5f t2=%.5f g1=%.4f g2=%.4f  eta'' peak %.5f at f_in=%.4f (omega t1=%.3f)\n",
                  law.name.c_str(), law.C, lam, r.t1, r.t2, r.g1, r.g2, best, f_best, x);
      EXPECT_GT(x, 0.9) << law.name << " C=" << law.C << " lambda=" << lam;
      EXPECT_LT(x, 1.25) << law.name << " C=" << law.C << " lambda=" << lam;
      EXPECT_GE(best, r.g1 / 2);
      EXPECT_LE(best, (r.g1 + r.g2) / 2);
    }
}

// Kramers-Kronig. Sum rule: (2/pi) int_0^inf eta''(w)/w dw = eta_0 - eta_inf. Relation:
// eta''(w) = -(2w/pi) P int_0^inf (eta'(x) - eta'(w))/(x^2 - w^2) dx (the subtraction makes the
// integrand regular: P int dx/(x^2 - w^2) = 0). Trapezoid rule in ln x, which converges exponentially
// for these analytic integrands; the tolerance is 1e-9, above the measured difference between
// steps h and h/2 (printed) and the tails e^-40.
TEST(CapsuleSaos, KramersKronig) {
  double worst_sum = 0, worst_kk = 0, worst_h = 0;
  for (const auto& law : kLaws)
    for (double lam : kLambdas) {
      const double k = analytic::capsule_area_modulus(law.name, law.C);
      auto eta = [&](double W) { return analytic::capsule_intrinsic_viscosity(W, lam, k); };
      const auto r = capsule_saos(1.0, 0.05, lam, law.name, law.C);
      const double sum = 2 / M_PI * log_integral([&](double W) { return -eta(W).imag() / W; }, 1.0 / r.tau1, 0.01);
      const double sum2 = 2 / M_PI * log_integral([&](double W) { return -eta(W).imag() / W; }, 1.0 / r.tau1, 0.005);
      EXPECT_LT(std::abs(sum - sum2), 1e-10);
      EXPECT_NEAR(sum, r.eta_0 - r.eta_inf, 1e-9) << law.name << " C=" << law.C << " lambda=" << lam;
      worst_h = std::max(worst_h, std::abs(sum - sum2));
      worst_sum = std::max(worst_sum, std::abs(sum - (r.eta_0 - r.eta_inf)));
      for (double w : {0.1 / r.tau1, 1.0 / r.tau1, 1.0 / r.tau2, 10.0 / r.tau2}) {
        const double e_w = eta(w).real();
        auto g = [&](double x) { return (eta(x).real() - e_w) / (x * x - w * w); };
        const double kk = -2 * w / M_PI * log_integral(g, w, 0.01);
        EXPECT_NEAR(kk, -eta(w).imag(), 1e-9) << law.name << " lambda=" << lam << " W=" << w;
        worst_kk = std::max(worst_kk, std::abs(kk + eta(w).imag()));
      }
    }
  std::printf("  sum rule error %.2e (h vs h/2: %.2e), KK relation error %.2e\n", worst_sum, worst_h, worst_kk);
}

// The theory depends on f_in and Ca0 only through W = 2 pi f_in Ca0 (the membrane time mu0 a0/Gs is
// Ca0 in strain units); and bad input is refused.
TEST(CapsuleSaos, ScalingAndBadInput) {
  const auto a = capsule_saos(0.8, 0.05, 5.0, "neo-hookean"), b = capsule_saos(2.0, 0.02, 5.0, "neo-hookean");
  EXPECT_NEAR(a.eta_prime, b.eta_prime, 1e-14);
  EXPECT_NEAR(a.eta_double_prime, b.eta_double_prime, 1e-14);
  EXPECT_NEAR(a.t1 / 0.05, b.t1 / 0.02, 1e-14);
  EXPECT_THROW(capsule_saos(1.0, 0.05, 1.0, "hooke"), InputError);
  EXPECT_THROW(capsule_saos(1.0, 0.05, 0.0, "skalak"), InputError);
  EXPECT_THROW(capsule_saos(-1.0, 0.05, 1.0, "skalak"), InputError);
  EXPECT_THROW(capsule_saos(1.0, 0.05, 1.0, "skalak", -1.0), InputError);
}

// The table of the validation cases (data/validation/capsule_saos.cases; scripts/capsule_saos_theory.py
// prints the same numbers): neo-Hookean, Ca0 = 0.05.
TEST(CapsuleSaos, TableOfTheValidationCases) {
  const std::vector<std::pair<double, std::vector<double>>> sets = {
      {1.0, {0.2, 0.4, 0.8, 1.6, 3.2, 6.4}}, {5.0, {0.08, 0.16, 0.32, 0.64, 1.28}}};
  for (const auto& [lam, fs] : sets) {
    std::printf("  lambda = %g          f_in   omega t1     [eta']    [eta'']   delta/pi\n", lam);
    double prev = 1e300;
    for (double f : fs) {
      const auto r = capsule_saos(f, 0.05, lam, "neo-hookean");
      std::printf("  %22.3f %10.4f %10.5f %10.5f %10.5f\n", f, 2 * M_PI * f * r.t1, r.eta_prime, r.eta_double_prime,
                  r.delta / M_PI);
      EXPECT_LT(r.eta_prime, prev);  // eta' falls monotonically with f_in (every mode does)
      prev = r.eta_prime;
    }
  }
}

// The stresslet's two terms (capsule_stresslet_split): at omega -> inf the membrane carries no load
// and the viscous-contrast term is Oldroyd's eta_inf alone; at omega -> 0 (a capsule at rest in the
// rotating frame) the membrane moves rigidly, the contrast term vanishes and the load is Einstein's
// 5/2; at lambda = 1 there is no contrast term. The shape's phasor at omega -> 0 is the steady D.
// The high-frequency limit checks the contrast term's coefficient (2/5)(lambda - 1) on its own.
TEST(CapsuleSaos, StressletSplitLimits) {
  for (const auto& law : kLaws)
    for (double lam : {0.2, 1.0, 5.0, 20.0}) {
      const double k = analytic::capsule_area_modulus(law.name, law.C);
      const double einf = 5 * (lam - 1) / (2 * lam + 3);
      const auto hi = analytic::capsule_stresslet_split(3e8, lam, k);
      // remainders O(1/(W tau2)) with tau2 >= 0.0079 (as above): below 1e-6
      EXPECT_NEAR(hi.contrast.real(), einf, 1e-6) << law.name << " C=" << law.C << " lambda=" << lam;
      EXPECT_LT(std::abs(hi.membrane), 1e-6) << law.name << " C=" << law.C << " lambda=" << lam;
      const auto lo = analytic::capsule_stresslet_split(0.0, lam, k);
      EXPECT_EQ(std::abs(lo.contrast), 0.0);
      EXPECT_NEAR(lo.membrane.real(), 2.5, 1e-13);  // the closed form's 5 (16k)/(32k): round-off
      EXPECT_NEAR(lo.D_over_Ca0.real(), analytic::capsule_steady_taylor_D_over_Ca0(k), 1e-12);
      for (double W : {0.01, 0.1, 1.0}) {
        const auto r = analytic::capsule_stresslet_split(W, lam, k);
        if (lam == 1.0) EXPECT_EQ(std::abs(r.contrast), 0.0);
        // The shape lags the rate by less than a quarter period (a dissipative relaxation).
        EXPECT_LT(std::arg(r.D_over_Ca0), 0.0);
        EXPECT_GT(std::arg(r.D_over_Ca0), -M_PI / 2);
      }
    }
}
