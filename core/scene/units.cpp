#include "core/scene/units.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "core/cells/cell_placement.hpp"
#include "core/input_error.hpp"
#include "core/lbm/trt_collision.hpp"
#include "core/membrane/mesh_quality.hpp"

namespace rbc {

namespace {
int nodes_along(const char* key, double length_a0, int a0) {
  const double n = length_a0 * a0;
  const double r = std::round(n);
  if (std::fabs(n - r) > 1e-9 * std::max(1.0, n) || r < 1) {
    std::ostringstream o;
    o << "scene key domain." << key << " = " << length_a0 << ": gives " << n
      << " lattice nodes at domain.a0_nodes = " << a0 << "; allowed: a value that makes " << key
      << " * a0_nodes a whole number >= 1";
    throw InputError(o.str());
  }
  return static_cast<int>(r);
}
}  // namespace

LatticeUnits derive_units(const scene::Scene& s) {
  LatticeUnits u{};
  u.a0 = s.a0_nodes;
  u.grid.nx = nodes_along("Lx", s.Lx, s.a0_nodes);
  u.grid.ny = nodes_along("H", s.H, s.a0_nodes);
  u.grid.nz = nodes_along("Lz", s.Lz, s.a0_nodes);
  if (u.grid.ny < 2)
    throw InputError("scene key domain.H = " + std::to_string(s.H) + ": fewer than 2 lattice nodes across the gap");
  u.tau0 = s.tau0;
  u.nu0 = (s.tau0 - 0.5) / 3.0;
  u.mu0 = u.nu0;
  u.tau1 = 0.5 + s.lambda * (s.tau0 - 0.5);
  u.collision.model = s.collision == "trt" ? lbm::CollisionModel::trt : lbm::CollisionModel::bgk;
  u.collision.Lambda = s.Lambda;
  u.gamma_dot0 = s.Re * u.nu0 / (double(u.a0) * u.a0);
  u.U_wall = u.gamma_dot0 * u.grid.ny / 2.0;
  u.Ma_wall = u.U_wall * std::sqrt(3.0);
  u.steps_per_strain = 1.0 / u.gamma_dot0;
  u.f = s.oscillatory() ? s.f_in * u.gamma_dot0 : 0.0;
  u.steps_per_period = s.oscillatory() ? 1.0 / u.f : 0.0;
  u.pre_steps = static_cast<long long>(std::ceil(s.pre_shear * u.steps_per_strain - 1e-9));
  u.total_steps = u.pre_steps + static_cast<long long>(std::ceil(s.t_end * u.steps_per_strain - 1e-9));
  u.sample_every = s.oscillatory() ? u.steps_per_period / s.samples_per_period
                                   : s.sample_interval * u.steps_per_strain;
  u.stokes_layer_a0 = s.oscillatory() ? 1.0 / std::sqrt(M_PI * s.Re * s.f_in) : 0.0;
  u.Gs = u.mu0 * u.gamma_dot0 * u.a0 / s.Ca0;
  u.kb_star = s.kb / (s.Gs * s.a0 * s.a0);
  u.membrane_stiffness_per_step = u.Gs / u.nu0;
  if (s.has_cells()) {
    // Small-strain area modulus: Skalak K = Gs (1 + 2C); neo-Hookean K = 3 Gs (surface Poisson ratio 1/2).
    const double K = s.law == "skalak" ? u.Gs * (1 + 2 * s.C) : 3 * u.Gs;
    u.area_stiffness_per_step = K / u.nu0;
    u.mesh_spacing = u.a0 * membrane::mesh_quality(cells::reference_shape(s)).edge_mean;
    // Per membrane update: cells.update_every fluid steps (core/run/cell_update_cycle.hpp).
    u.membrane_stability_number = s.update_every * u.area_stiffness_per_step / u.mesh_spacing;
    u.coupling_number = u.membrane_stability_number * u.nu0;
  }

  std::ostringstream o;
  if (s.tau0 < kMinTau) {
    o << "scene key fluid.tau0 = " << s.tau0 << ": BGK is marginally stable this close to 1/2; allowed [" << kMinTau
      << ", 20]";
    throw InputError(o.str());
  }
  if (s.has_cells() && u.tau1 < kMinTau) {
    o << "scene key cells.lambda = " << s.lambda << ": inner relaxation time tau1 = " << u.tau1 << " < " << kMinTau
      << " (unstable); allowed lambda >= " << (kMinTau - 0.5) / (s.tau0 - 0.5) << " at tau0 = " << s.tau0;
    throw InputError(o.str());
  }
  if (u.collision.trt()) {  // tau- = 1/2 + Lambda/(tau+ - 1/2) is smallest where tau+ is largest
    const double tau_max = s.has_cells() ? std::max(u.tau0, u.tau1) : u.tau0;
    const double tm = lbm::trt_tau_minus(tau_max, s.Lambda);
    if (tm < kMinTau) {
      o << "scene key fluid.Lambda = " << s.Lambda << ": TRT tau- = " << tm << " < " << kMinTau << " at tau+ = " << tau_max
        << " (unstable); allowed Lambda >= " << (kMinTau - 0.5) * (tau_max - 0.5);
      throw InputError(o.str());
    }
  }
  if (u.Ma_wall > kMaxWallMach) {
    o << "wall Mach number " << u.Ma_wall << " exceeds " << kMaxWallMach
      << " (from fluid.Re = " << s.Re << ", fluid.tau0 = " << s.tau0 << ", domain.a0_nodes = " << s.a0_nodes
      << ", domain.H = " << s.H << "); allowed Ma <= " << kMaxWallMach
      << ": lower fluid.Re or fluid.tau0, or raise domain.a0_nodes";
    throw InputError(o.str());
  }
  if (u.Ma_wall > kWarnWallMach) {
    std::ostringstream w;
    w << "wall Mach number " << u.Ma_wall << " > " << kWarnWallMach << ": compressibility error ~ Ma^2";
    u.warnings.push_back(w.str());
  }
  if (s.has_cells() && u.membrane_stability_number > kStableMembraneNumber) {
    std::ostringstream w;
    w << "membrane stability number K dt/(mu0 h) = " << u.membrane_stability_number << " (from cells.Ca0 = " << s.Ca0
      << ", cells.law = " << s.law;
    if (s.law == "skalak") w << ", cells.C = " << s.C;
    w << ", cells.mesh_level = " << s.mesh_level;
    if (s.update_every > 1) w << ", cells.update_every = " << s.update_every;
    w << ") is above " << kStableMembraneNumber
      << ", the largest measured stable; runs diverged from " << kUnstableMembraneNumber
      << " (docs/stability.md): raise cells.Ca0 or domain.a0_nodes, lower fluid.Re, or coarsen the mesh";
    u.warnings.push_back(w.str());
  }
  const CouplingLimits limits = coupling_limits(s.delta_kernel);
  if (s.has_cells() && u.coupling_number > limits.stable) {
    std::ostringstream w;
    w << "coupling number K dt^2/(rho h dx^2) = Sigma nu0 = " << u.coupling_number << " (fluid.tau0 = " << s.tau0;
    if (s.update_every > 1) w << ", cells.update_every = " << s.update_every;
    if (s.delta_kernel == "roma3") w << ", cells.delta_kernel = \"roma3\"";
    w << ") is above " << limits.stable << ", the largest measured stable; runs stopped from " << limits.unstable
      << " (docs/stability.md, \"Stability at tau0 > 1\"): lower fluid.tau0, raise cells.Ca0 or coarsen the mesh";
    u.warnings.push_back(w.str());
  }
  const double Lambda_out = s.collision == "trt" ? s.Lambda : (s.tau0 - 0.5) * (s.tau0 - 0.5);
  if (s.has_cells() && s.lambda != 1.0 && Lambda_out > kLargestMeasuredContrastLambda) {
    std::ostringstream w;
    w << "cells.lambda = " << s.lambda << " with Lambda = " << Lambda_out << " outside ("
      << (s.collision == "trt" ? "fluid.Lambda" : "BGK: (fluid.tau0 - 1/2)^2") << ") above "
      << kLargestMeasuredContrastLambda
      << ": a capsule with a viscosity contrast then keeps only 7-18% of its SAOS phase lag (measured at"
         " lambda = 5, a0 = 4; docs/rheology-accuracy.md sec. 1); BGK at fluid.tau0 = 1 or TRT at fluid.Lambda = 0.1875 keeps it";
    u.warnings.push_back(w.str());
  }
  if (s.has_cells() && s.retraction > 0 && s.shape != "sphere") {
    // The biconcave cell's centre is 0.2072 a0 thick (core/membrane/evans_fung.hpp), rbc_thin's
    // 0.2072 x 0.5/0.656 a0: there both faces' coupling points move toward each other by r_d.
    const double centre = (s.shape == "rbc_thin" ? 0.2072 * 0.5 / 0.656 : 0.2072) * u.a0;
    if (2 * s.retraction >= centre) {
      std::ostringstream w;
      w << "cells.retraction = " << s.retraction << " dx: the two faces' coupling points cross at the cell's centre, "
        << "which is " << centre << " dx thick (cells.shape = \"" << s.shape << "\", domain.a0_nodes = " << u.a0
        << "); keep 2 r_d below it (decision 55)";
      u.warnings.push_back(w.str());
    }
  }
  if (u.sample_every < 1.0) {
    o << (s.oscillatory() ? "scene key shear.samples_per_period = " + std::to_string(s.samples_per_period)
                          : "scene key shear.sample_interval = " + std::to_string(s.sample_interval))
      << ": asks for more than one row per time step (" << u.sample_every << " steps apart); allowed: "
      << (s.oscillatory() ? "samples_per_period <= " + std::to_string(static_cast<long long>(u.steps_per_period))
                          : "sample_interval >= " + std::to_string(u.gamma_dot0));
    throw InputError(o.str());
  }
  // The first row is at step ceil(sample_every) and the loop's last sampled step is total_steps - 1
  // (core/run/run_driver.cpp): a shorter run is valid but writes no time-series row.
  if (std::ceil(u.sample_every - 1e-9) > static_cast<double>(u.total_steps - 1)) {
    std::ostringstream w;
    w << "shear.t_end = " << s.t_end << " ends before the first time-series row (rows every "
      << u.sample_every / u.steps_per_strain << " strain): timeseries.csv will hold only its header; "
      << "t_end > " << std::ceil(u.sample_every - 1e-9) / u.steps_per_strain << " gives a row";
    u.warnings.push_back(w.str());
  }
  if (s.vtk && s.vtk_interval > 0 && s.t_end / s.vtk_interval > 10000) {
    o << "scene key output.vtk_interval = " << s.vtk_interval << ": would write " << s.t_end / s.vtk_interval
      << " VTK snapshots; allowed: vtk_interval >= t_end/10000 = " << s.t_end / 10000;
    throw InputError(o.str());
  }
  if (s.checkpoint_interval > 0 && s.t_end / s.checkpoint_interval > 10000) {
    o << "scene key output.checkpoint_interval = " << s.checkpoint_interval << ": would write "
      << s.t_end / s.checkpoint_interval << " checkpoints; allowed: checkpoint_interval >= t_end/10000 = "
      << s.t_end / 10000 << " (or 0: none)";
    throw InputError(o.str());
  }
  if (s.update_every != 1 && !s.has_cells()) {
    o << "scene key cells.update_every = " << s.update_every << ": the scene has no cells (cells.count = 0, "
         "cells.phi = 0), so there is no cell stage to update; allowed: 1, or cells.count >= 1 or cells.phi > 0";
    throw InputError(o.str());
  }
  if (s.stresslet_split && !s.has_cells()) {
    o << "scene key output.stresslet_split = true: the scene has no cells (cells.count = 0, cells.phi = 0), so "
         "mu_sp has no terms to split; allowed: false, or cells.count >= 1 or cells.phi > 0";
    throw InputError(o.str());
  }
  if (s.count > 1 || s.phi > 0) {
    // Several cells (docs/scenes.md, "Several cells"): the same placement the solvers use, so a
    // scene whose cells do not fit fails here, before anything is written.
    const membrane::TriMesh ref = cells::reference_shape(s);
    const auto poses = cells::scene_cell_poses(s, u, ref);
    (void)poses;
  }
  if (s.count == 1) {
    // The cell (radius a0, plus the 2-node IBM support) must fit between the walls.
    const double reach = 1.0 + 2.0 / s.a0_nodes;
    if (reach > s.H / 2) {  // no y fits: the gap itself is too narrow
      o << "scene key domain.H = " << s.H << ": a cell of radius 1 a0 and its 2-node immersed-boundary support need "
        << 2 * reach << " a0 between the walls; allowed: domain.H >= " << 2 * reach << " (at domain.a0_nodes = "
        << s.a0_nodes << ")";
      throw InputError(o.str());
    }
    if (std::fabs(s.y) + reach > s.H / 2) {
      o << "scene key cells.y = " << s.y << ": the cell and its 2-node immersed-boundary support reach "
        << std::fabs(s.y) + reach << " a0 from the mid-plane, beyond the wall at H/2 = " << s.H / 2
        << "; allowed |y| <= " << s.H / 2 - reach;
      throw InputError(o.str());
    }
    if (s.Lx < 2 + 4.0 / s.a0_nodes || s.Lz < 2 + 4.0 / s.a0_nodes) {
      o << "scene keys domain.Lx = " << s.Lx << ", domain.Lz = " << s.Lz
        << ": a cell of diameter 2 a0 and its immersed-boundary support need at least " << 2 + 4.0 / s.a0_nodes
        << " a0 in x and z; allowed: domain.Lx, domain.Lz >= " << 2 + 4.0 / s.a0_nodes;
      throw InputError(o.str());
    }
  }
  return u;
}

std::string describe_units(const scene::Scene& s, const LatticeUnits& u) {
  std::ostringstream o;
  char line[256];
  auto row = [&](const char* name, double v, const char* note) {
    std::snprintf(line, sizeof line, "  %-28s %14.6g   %s\n", name, v, note);
    o << line;
  };
  o << "scene: " << s.name << "\n";
  std::snprintf(line, sizeof line, "  %-28s %5d x %d x %d = %zu nodes\n", "lattice (x, y, z)", u.grid.nx, u.grid.ny,
                u.grid.nz, u.grid.nodes());
  o << line;
  row("a0 [nodes]", u.a0, "lattice nodes per cell radius");
  row("tau0 (outside)", u.tau0, u.collision.trt() ? "TRT tau+, outer fluid" : "BGK relaxation time, outer fluid");
  row("tau1 (inside)", u.tau1, s.has_cells() ? "inner fluid, 1/2 + lambda (tau0 - 1/2)" : "(no cells: unused)");
  if (u.collision.trt()) {
    row("TRT Lambda", u.collision.Lambda, "(tau+ - 1/2)(tau- - 1/2), fixed");
    row("tau- (outside)", lbm::trt_tau_minus(u.tau0, u.collision.Lambda), "1/2 + Lambda/(tau0 - 1/2)");
    if (s.has_cells()) row("tau- (inside)", lbm::trt_tau_minus(u.tau1, u.collision.Lambda), "1/2 + Lambda/(tau1 - 1/2)");
  }
  row("nu0 [dx^2/dt]", u.nu0, "(tau0 - 1/2)/3");
  row("gamma_dot0 [1/dt]", u.gamma_dot0, "Re nu0 / a0^2");
  row("U_wall [dx/dt]", u.U_wall, "gamma_dot0 H/2");
  row("wall Mach number", u.Ma_wall, u.Ma_wall > kWarnWallMach ? "HIGH (> 0.1)" : "ok (<= 0.1)");
  row("steps per unit strain", u.steps_per_strain, "1/gamma_dot0");
  if (s.oscillatory()) {
    row("steps per period", u.steps_per_period, "1/(f_in gamma_dot0)");
    row("Stokes layer delta_S/a0", u.stokes_layer_a0, "1/sqrt(pi Re f_in), paper app. B");
    row("delta_S / (H/2)", u.stokes_layer_a0 / (s.H / 2), "< 1: profile far from linear");
  }
  if (u.pre_steps > 0) row("pre-shear steps", static_cast<double>(u.pre_steps), "pre_shear / gamma_dot0, steady, t < 0");
  row("total steps", static_cast<double>(u.total_steps), u.pre_steps > 0 ? "(pre_shear + t_end) / gamma_dot0"
                                                                          : "t_end / gamma_dot0");
  row("steps between samples", u.sample_every, s.oscillatory() ? "period / samples_per_period" : "sample_interval");
  if (s.has_cells()) {
    row("Gs [lattice]", u.Gs, "mu0 gamma_dot0 a0 / Ca0");
    row("kb / (Gs a0^2)", u.kb_star, "from kb, Gs, a0 [SI]");
    row("membrane stiffness / step", u.membrane_stiffness_per_step, "Gs dt / (mu0 dx)");
    row("area stiffness / step", u.area_stiffness_per_step, s.law == "skalak" ? "K dt/(mu0 dx), K = Gs (1 + 2C)"
                                                                               : "K dt/(mu0 dx), K = 3 Gs");
    row("mesh spacing h [dx]", u.mesh_spacing, "mean edge length of the membrane mesh");
    char note[96];
    std::snprintf(note, sizeof note, "K dt/(mu0 h); %s %.1f, the largest measured stable",
                  u.membrane_stability_number <= kStableMembraneNumber ? "ok, <=" : "ABOVE", kStableMembraneNumber);
    row("membrane stability number", u.membrane_stability_number, note);
    const double stable = coupling_limits(s.delta_kernel).stable;
    std::snprintf(note, sizeof note, "Sigma nu0 = K dt^2/(rho h dx^2); %s %.3g, the largest measured stable",
                  u.coupling_number <= stable ? "ok, <=" : "ABOVE", stable);
    row("coupling number", u.coupling_number, note);
    {
      const double e = predicted_D_error_percent(u.a0, s.tau0, s.collision, s.delta_kernel);
      if (std::isfinite(e))
        row("expected D error [%]", e,
            "a capsule's D against small-deformation theory at this a0 (C = 10, Ca0 = 0.01; the accuracy map, "
            "docs/stability.md)");
      else
        o << "  expected D error: not mapped for this fluid.collision, fluid.tau0 and cells.delta_kernel (the map has "
             "BGK at tau0 = 1 with the 4-point kernels; docs/stability.md)\n";
    }
    if (!s.oscillatory() && s.delta_kernel == "roma3")
      o << "  predicted D swing: not measured for the 3-point kernel (docs/stability.md)\n";
    else if (!s.oscillatory())
      row("predicted D swing [%]", predicted_steady_swing_percent(u.mesh_spacing, s.delta_kernel),
          s.delta_kernel == "peskin4"
              ? "steady shear, Peskin kernel: measured on a capsule at h = 0.60 dx (docs/stability.md)"
              : "steady shear, from h [dx]: measured on a capsule (docs/stability.md); h >= 1.2 dx or "
                "cells.delta_kernel = \"peskin4\" keeps it near 1%");
    if (s.count > 1 || s.phi > 0) {
      const membrane::TriMesh ref = cells::reference_shape(s);
      const double V = cells::reference_volume(ref);
      const int N = cells::requested_cells(s, u, cells::counting_volume(s, ref));
      const double a0 = u.a0;
      row("cells", N, s.shape == "rbc" ? "count, or round(phi V_box / V_cell), V_cell = 1.5625 a0^3 (paper)"
                                       : "count, or round(phi V_box / V_cell), V_cell of the mesh");
      row("volume fraction", N * V * a0 * a0 * a0 / double(u.grid.nodes()), "N V_mesh / V_box (the mesh's volume)");
      if (s.placement == "random")
        o << "  placement: random positions and orientations, seed " << s.seed
          << ", 2 dx between membranes (docs/method/08-dense-packing.md)\n";
      else
        o << "  arrangement: " << cells::plan_arrangement(s, u, cells::placed_half_extents(ref), N).describe() << "\n";
    }
  }
  for (const auto& w : u.warnings) o << "  warning: " << w << "\n";
  return o.str();
}

double predicted_D_error_percent(int a0, double tau0, const std::string& collision, const std::string& delta_kernel) {
  if (collision != "bgk" || tau0 != 1.0 || a0 <= 0) return std::numeric_limits<double>::quiet_NaN();
  const double inv = 1.0 / a0;
  if (delta_kernel == "peskin4") return 19.62 * 6.0 * inv;
  if (delta_kernel == "roma3") return std::numeric_limits<double>::quiet_NaN();  // not mapped
  static constexpr double kA0[] = {4, 6, 8}, kErr[] = {34.55, 24.10, 14.35};
  if (a0 <= kA0[0]) return kErr[0] * kA0[0] * inv;
  if (a0 >= kA0[2]) return kErr[2] * kA0[2] * inv;
  const int k = a0 < kA0[1] ? 1 : 2;  // linear in 1/a0 between the bracketing runs
  const double t = (inv - 1.0 / kA0[k - 1]) / (1.0 / kA0[k] - 1.0 / kA0[k - 1]);
  return kErr[k - 1] + t * (kErr[k] - kErr[k - 1]);
}

double predicted_steady_swing_percent(double h, const std::string& delta_kernel) {
  if (delta_kernel == "peskin4") return 0.46;
  if (delta_kernel == "roma3") return std::numeric_limits<double>::quiet_NaN();  // not measured
  static constexpr double kH[] = {0.453, 0.604, 0.904, 1.206}, kSwing[] = {9.78, 9.33, 7.10, 1.48};
  if (h <= kH[0]) return kSwing[0];
  for (int k = 1; k < 4; ++k)
    if (h <= kH[k]) return kSwing[k - 1] + (kSwing[k] - kSwing[k - 1]) * (h - kH[k - 1]) / (kH[k] - kH[k - 1]);
  return kSwing[3];
}

}  // namespace rbc
