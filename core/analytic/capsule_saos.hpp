#pragma once
// Small-deformation theory of a dilute suspension of initially spherical capsules in
// small-amplitude oscillatory shear (SAOS): the linear complex viscosity, first order in Ca.
//
// Quantities as the code defines them (docs/method/04-rheology-analysis.md, 05-cell-observables.md):
// mu_sp = Sigma^p_zy/(mu0 gd0) is the particle stress only, eta*/mu0 = |mu_sp|^amp e^{i delta}
// = eta'/mu0 - i eta''/mu0 (summary.json rheology.eta_prime, eta_double_prime). So eta' here is
// the particle part; the suspension's is mu0 (1 + eta'/mu0). The intrinsic quantities returned:
//   [eta'] = eta'/(mu0 phi),  [eta''] = eta''/(mu0 phi)   (phi -> 0; eta'' >= 0, delta in [-pi/2, 0]).
// Time in strain units gd0 t, f_in = f/gd0, omega = 2 pi f_in, Ca0 = mu0 gd0 a0/Gs (Gs-based; the
// E_s = 3 Gs literature, e.g. Ramanujan & Pozrikidis 1998, has Ca = Ca0/3).
//
// Assumptions: one capsule in unbounded Stokes flow (no walls, no inertia, omega a^2 rho/mu0 << 1),
// phi -> 0 (no interactions), stress-free spherical reference, no bending, no membrane viscosity,
// interior viscosity lambda mu0, first order in the deformation. Only the small-strain moduli enter:
// with e_i = lambda_i - 1, w_s = (K/2)(e1 + e2)^2 + (Gs/2)(e1 - e2)^2, i.e. area modulus K = k Gs,
//   neo-Hookean k = 3;  Skalak (paper eq. SK) k = 1 + 2C   (surface Poisson ratio (k-1)/(k+1)).
// So NH and Skalak C = 1 coincide at this order. The vorticity only rotates the membrane (no strain);
// its corotational terms are O(Ca^2), quadratic in the amplitude: 2nd harmonic and N1, not eta*.
// Valid for Ca0 << 1 at every f_in (the deformation is ~ Ca0 min(1, 1/(omega t1))).
//
// Derivation (ours, done in sympy: the first-order problem of Barthes-Biesel & Rallison 1981, J. Fluid
// Mech. 113, 251, solved afresh; their text and equation numbers were not available to compare).
// Lengths a, time mu0 a/Gs, E(t) = strain rate (dimensionless E mu0 a/Gs). Membrane displacement, l = 2:
// xi = a [ (x.S.x) n + grad_s(x.T.x) ] on the unit sphere x, S and T traceless symmetric tensors;
// linear strain eps = sym grad_s xi_t + (xi_r/a) I_s; T_m = K tr(eps) I_s + 2 Gs dev(eps); load on the
// fluid q = div_s T_m. Lamb's solution (l = 2) inside and outside, no slip u = d xi/dt at r = a,
// traction jump (sigma_out - sigma_in).n = -q. This gives, with P = (2 lambda + 3)(19 lambda + 16):
//   P dS/dt = -4k(lambda+4) S + 12[k(lambda+4) - (6 lambda+4)] T + 5(19 lambda+16) E
//   P dT/dt =  2k(7 lambda+8) S - 2[(26 lambda+24) + k(21 lambda+24)] T + (5/2)(19 lambda+16) E
// (two coupled modes: area dilatation tr eps ~ S - 3T and shear ~ T), and the stresslet (Batchelor
// 1970; the same as the code's Pozrikidis form, paper eq. stresslet)
//   Stresslet = (20 pi/3) mu0 a^3 [ 2(lambda-1)/(2 lambda+3) E + 4 (6T - k(S - 3T)) / (5(2 lambda+3)) ],
// Sigma^p = phi Stresslet/(4 pi a^3/3), so [eta*] = (5/2) Stresslet_12/((20 pi/3) mu0 a^3 E_12).
// With E ~ e^{i omega t} and W = omega mu0 a/Gs = 2 pi f_in Ca0, s = iW:
//   [eta*] = 5 N(s)/D(s),  N = 16k + A1 s + A2 s^2,  D = 32k + B1 s + B2 s^2 = 32k (1 + s tau1)(1 + s tau2),
//   A1 = 26 lambda + 16 + k(23 lambda - 16),  A2 = (lambda - 1)(19 lambda + 16),
//   B1 = 52 lambda + 48 + k(46 lambda + 64),  B2 = (2 lambda + 3)(19 lambda + 16),
// equivalently two Maxwell modes on a solvent-like part (a generalised Jeffreys model):
//   [eta*] = eta_inf + g1/(1 + i omega t1) + g2/(1 + i omega t2),   t_j = tau_j Ca0 (strain units),
//   eta_0 = 5/2 (Einstein 1906),  eta_inf = 5(lambda - 1)/(2 lambda + 3) (Oldroyd 1953's emulsion
//   high-frequency limit),  g1 + g2 = 25/(2(2 lambda + 3)),  g_j > 0 (scanned: 0.01 <= lambda <= 100,
//   1 <= k <= 1e6), so eta'' >= 0.
// NH, lambda = 1: tau1 = 4.026, tau2 = 0.453, g1 = 1.90, g2 = 0.60, eta_inf = 0; the eta'' peak is at
// omega t1 = 1.077. k -> inf (area-incompressible): tau2 -> 0 and a one-mode Jeffreys model,
// [eta*] = (5/2)(1 + i W (23 lambda - 16)/16)/(1 + i W (23 lambda + 32)/16).
// Limits: Gs -> inf or omega -> 0 gives 5/2: at first order a capsule at rest (in the rotating frame)
// is a rigid sphere, so the steady viscosity has no O(Ca) term; its first correction (shear thinning)
// is O(Ca^2), the order Barthes-Biesel & Chhim 1981 (Int. J. Multiphase Flow 7, 493) treat; their
// coefficient is not reproduced here (text not available).
// Checks of the derivation: (1) the same machinery with an isotropic tension Gamma instead of the
// membrane returns Oldroyd's (1953, Proc. R. Soc. A 218, 122) dilute emulsion (as usually quoted): eta_0 =
// (5 lambda + 2)/(2(lambda + 1)) (Taylor 1932), eta_inf as above, tau = (2 lambda+3)(19 lambda+16)
// mu0 a/(40 (lambda+1) Gamma); (2) the steady shape gives D = (5/4)(2 + nu_s)/(1 + nu_s) Ca0,
// independent of lambda, = 25/12 Ca0 for NH (= 25/4 Ca with E_s = 3 Gs; Barthes-Biesel 1980,
// Barthes-Biesel & Rallison 1981; docs/accuracy.md); (3) Einstein's 5/2 at Gs -> inf.
// Tests: verification/analytic/test_capsule_saos.cpp.
#include <cmath>
#include <complex>
#include <string>

#include "core/input_error.hpp"

namespace rbc::analytic {

// Small-strain area modulus over Gs of the code's membrane laws (docs/method/02-membrane.md).
inline double capsule_area_modulus(const std::string& law, double C) {
  if (law == "neo-hookean" || law == "neo_hookean") return 3.0;
  if (law == "skalak") {
    if (!(C > -0.5)) throw InputError("capsule_saos: Skalak C must be > -1/2 (area modulus (1 + 2C) Gs > 0)");
    return 1.0 + 2.0 * C;
  }
  throw InputError("capsule_saos: law '" + law + "' is unknown; allowed neo-hookean, skalak");
}

// [eta*] = [eta'] - i [eta''] at W = omega mu0 a/Gs, for viscosity ratio lambda and area modulus k Gs.
inline std::complex<double> capsule_intrinsic_viscosity(double W, double lambda, double k) {
  const double A1 = 26 * lambda + 16 + k * (23 * lambda - 16), A2 = (lambda - 1) * (19 * lambda + 16);
  const double B1 = 52 * lambda + 48 + k * (46 * lambda + 64), B2 = (2 * lambda + 3) * (19 * lambda + 16);
  const std::complex<double> s(0.0, W);
  return 5.0 * (16 * k + s * (A1 + s * A2)) / (32 * k + s * (B1 + s * B2));
}

// The two terms of the code's stresslet (core/cells/stresslet.hpp, Pozrikidis form) at first order,
// each as its share of [eta*]; membrane + contrast = capsule_intrinsic_viscosity. The membrane
// velocity is v = d xi/dt plus a rigid rotation (which adds nothing to int (v n + n v) dA), and on the
// sphere int sym(xi n) dA = a^3 (8 pi/15)(S + 3T) (radial part (8 pi/15) S, tangential (8 pi/5) T), so
//   contrast: -mu0 (1 - lambda) int (v n + n v) dA = (16 pi/15)(lambda - 1) mu0 a^3 d(S + 3T)/dt,
//   [eta*]_contrast = (2/5)(lambda - 1) s (S + 3T)   per unit E, s = iW,
// and the membrane's load -int sym(r q) dA is the rest. S and T solve the header's ODE at s = iW.
// D = Ca0 S/2 per unit gd0 (the shear plane's section of x.S.x): the shape's phasor beside them.
struct CapsuleStressletSplit {
  std::complex<double> membrane, contrast;  // [eta*] = [eta'] - i [eta''] of each term
  std::complex<double> D_over_Ca0;          // Taylor deformation's phasor against gamma_dot, over Ca0
};

inline CapsuleStressletSplit capsule_stresslet_split(double W, double lambda, double k) {
  using cd = std::complex<double>;
  const double P = (2 * lambda + 3) * (19 * lambda + 16), F1 = 5 * (19 * lambda + 16), F2 = 0.5 * F1;
  const cd s(0.0, W);
  const cd a = P * s + 4 * k * (lambda + 4), b = -12 * (k * (lambda + 4) - (6 * lambda + 4));
  const cd c = -2 * k * (7 * lambda + 8), d = P * s + 2 * ((26 * lambda + 24) + k * (21 * lambda + 24));
  const cd det = a * d - b * c, S = (d * F1 - b * F2) / det, T = (a * F2 - c * F1) / det;
  CapsuleStressletSplit r;
  r.contrast = 0.4 * (lambda - 1) * s * (S + 3.0 * T);
  r.membrane = capsule_intrinsic_viscosity(W, lambda, k) - r.contrast;
  r.D_over_Ca0 = 0.5 * S;
  return r;
}

// Relaxation times tau1 >= tau2 in units of mu0 a/Gs: the roots of D(s) = 32k (1 + s tau1)(1 + s tau2).
inline void capsule_relaxation_times(double lambda, double k, double& tau1, double& tau2) {
  const double b1 = (52 * lambda + 48 + k * (46 * lambda + 64)) / (32 * k);
  const double b2 = (2 * lambda + 3) * (19 * lambda + 16) / (32 * k);
  tau1 = 0.5 * (b1 + std::sqrt(b1 * b1 - 4 * b2));  // b1^2 > 4 b2: the modes of a dissipative system
  tau2 = b2 / tau1;                                  // (no cancellation at large k)
}

// Steady Taylor deformation over Ca0 at first order: (5/4)(2 + nu_s)/(1 + nu_s) = 5(3k + 1)/(8k).
inline double capsule_steady_taylor_D_over_Ca0(double k) { return 5.0 * (3 * k + 1) / (8 * k); }

struct CapsuleSaos {
  double W = 0;                 // omega mu0 a0/Gs = 2 pi f_in Ca0
  double eta_prime = 0;         // [eta'] = eta'/(mu0 phi), particle part (the code's eta_prime / phi)
  double eta_double_prime = 0;  // [eta''] = eta''/(mu0 phi) >= 0
  double delta = 0;             // phase of mu_sp against gamma_dot [rad], in [-pi/2, 0]
  double tau1 = 0, tau2 = 0;    // relaxation times [mu0 a0/Gs], tau1 >= tau2
  double t1 = 0, t2 = 0;        // the same in strain units: t_j = tau_j Ca0
  double g1 = 0, g2 = 0;        // mode strengths: [eta*] = eta_inf + sum g_j/(1 + i omega t_j)
  double eta_0 = 2.5;           // omega -> 0 (steady, first order in Ca): Einstein
  double eta_inf = 0;           // omega -> inf: 5(lambda - 1)/(2 lambda + 3)
  double k = 3;                 // area modulus over Gs used
};

// The theory at f_in = f/gd0 for capsules of capillary number Ca0 = mu0 gd0 a0/Gs, viscosity
// ratio lambda, membrane law "neo-hookean" or "skalak" (C: Skalak's area coefficient; ignored for NH).
inline CapsuleSaos capsule_saos(double f_in, double Ca0, double lambda, const std::string& law, double C = 1.0) {
  if (!(f_in >= 0) || !(Ca0 >= 0) || !(lambda > 0))
    throw InputError("capsule_saos: need f_in >= 0, Ca0 >= 0, lambda > 0");
  CapsuleSaos r;
  r.k = capsule_area_modulus(law, C);
  r.W = 2 * M_PI * f_in * Ca0;
  const std::complex<double> eta = capsule_intrinsic_viscosity(r.W, lambda, r.k);
  r.eta_prime = eta.real();
  r.eta_double_prime = -eta.imag();
  r.delta = std::arg(eta);
  capsule_relaxation_times(lambda, r.k, r.tau1, r.tau2);
  r.t1 = r.tau1 * Ca0;
  r.t2 = r.tau2 * Ca0;
  r.eta_inf = 5 * (lambda - 1) / (2 * lambda + 3);
  // Residues: g_j = 5 N(-1/tau_j) / (32k (1 - tau_other/tau_j)), N(s) = 16k + A1 s + A2 s^2.
  const double A1 = 26 * lambda + 16 + r.k * (23 * lambda - 16), A2 = (lambda - 1) * (19 * lambda + 16);
  auto N = [&](double s) { return 16 * r.k + s * (A1 + s * A2); };
  r.g1 = 5 * N(-1 / r.tau1) / (32 * r.k * (1 - r.tau2 / r.tau1));
  r.g2 = 5 * N(-1 / r.tau2) / (32 * r.k * (1 - r.tau1 / r.tau2));
  return r;
}

}  // namespace rbc::analytic
