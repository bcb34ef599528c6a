// The stages a scene assembles and those it leaves out, with the reason (principle 4, docs/decisions.md):
// printed at the start of a run and listed in summary.json (core/run/run_driver.hpp).
#include <cstdio>
#include <ostream>
#include <string>

#include "core/run/run_driver.hpp"

namespace rbc::run {

StagePlan assemble_stages(const scene::Scene& s, const LatticeUnits& u) {
  StagePlan p;
  const bool cells = s.has_cells(), contrast = cells && s.lambda != 1.0;
  char lam[64] = "";
  if (u.collision.trt()) std::snprintf(lam, sizeof lam, " (Lambda = %g)", u.collision.Lambda);
  p.run.push_back({"collide-stream", std::string("D3Q19 ") + (u.collision.trt() ? "TRT" : "BGK") + lam +
                                         ", pull streaming, two lattices, " +
                                         (contrast ? "per-node tau (viscosity contrast)" : "uniform tau0") +
                                         (s.precision == "fp32" ? ", FP32 storage of f_i - w_i (gpu.precision)"
                                          : s.precision == "fp32-arithmetic"
                                              ? ", FP32 storage and FP32 arithmetic on f_i - w_i (gpu.precision)"
                                              : "")});
  p.run.push_back({"moving-walls", std::string("half-way bounce-back, ") +
                                       (s.oscillatory() ? "oscillatory gamma_dot0 cos(2 pi f t)" : "steady")});
  p.run.push_back({"wall-stress", "Ladd momentum exchange at the walls"});
  if (cells) {
    char b[160];
    p.run.push_back({"guo-forcing", "membrane forces spread onto the lattice"});
    std::snprintf(b, sizeof b, "%s law, C = %g, %s mesh level %d", s.law.c_str(), s.C, s.shape.c_str(), s.mesh_level);
    p.run.push_back({"membrane", b});
    if (s.kb > 0) {
      std::snprintf(b, sizeof b, "Li et al. 2005, kb/(Gs a0^2) = %g", u.kb_star);
      p.run.push_back({"bending", b});
    } else {
      p.left_out.push_back({"bending", "cells.kb = 0"});
    }
    if (s.volume_constraint)
      p.run.push_back({"volume-constraint", "projection to V0 every step (Freund 2007)"});
    else
      p.left_out.push_back({"volume-constraint", "cells.volume_constraint = false"});
    const char* delta = s.delta_kernel == "peskin4"  ? "Peskin 4-point delta"
                        : s.delta_kernel == "roma3" ? "Roma 3-point delta"
                                                    : "cosine 4-point delta";
    std::string every = "";
    if (s.update_every > 1)
      every = ", cells updated every " + std::to_string(s.update_every) + " fluid steps (and at every sample)";
    std::string at = "";
    if (s.retraction > 0) {
      std::snprintf(b, sizeof b, ", at coupling points retracted %g dx inward", s.retraction);
      at = b;
    }
    p.run.push_back({"immersed-boundary", std::string(delta) + at + ", fixed-point spreading (" + s.wall_spreading +
                                              " at the walls), " + s.integrator + " node update" + every});
    if (contrast) {
      std::snprintf(b, sizeof b, "lambda = %g, tau1 = %g, indicator rebuilt every %g dx of motion", s.lambda, u.tau1,
                    s.indicator_bound);
      p.run.push_back({"viscosity-field", b});
    } else {
      p.left_out.push_back({"viscosity-field", "cells.lambda = 1"});
    }
    p.run.push_back({"cell-observables", s.stresslet_split
                                             ? "stresslet -> mu_sp (and its membrane and contrast terms), N1, N2; "
                                               "equivalent ellipsoid; tensions"
                                             : "stresslet -> mu_sp, N1, N2; equivalent ellipsoid; tensions"});
    p.run.push_back({"wall-layer", "phi_y profile and cell-depleted layer over rows with t >= t_end/2 -> phi_y.csv"});
  }
  char b[96];
  std::snprintf(b, sizeof b, "every %.4g steps", u.sample_every);
  p.run.push_back({"timeseries", b});
  if (s.oscillatory())
    p.run.push_back({"velocity-profile", cells ? "row-mean u_z(y) over the last whole periods -> profile.csv, "
                                                 "the shear rate the cells see and the inertial lag"
                                               : "row-mean u_z(y) over the last whole periods -> profile.csv"});
  if (s.vtk) p.run.push_back({"vtk", s.vtk_interval > 0 ? "every output.vtk_interval strain" : "final state"});
  if (!cells) {
    p.left_out.push_back({"guo-forcing", "no cells and no body force"});
    p.left_out.push_back({"viscosity-field", "no cells"});
    p.left_out.push_back({"membrane", "no cells (cells.count = 0)"});
    p.left_out.push_back({"immersed-boundary", "no cells"});
    p.left_out.push_back({"wall-layer", "no cells"});
  }
  if (!s.vtk) p.left_out.push_back({"vtk", "output.vtk = false"});
  return p;
}

void print_stage_plan(const StagePlan& plan, std::ostream& o) {
  o << "stages:";
  for (const auto& st : plan.run) o << " " << st.name;
  o << "\n";
  for (const auto& st : plan.run) o << "  + " << st.name << ": " << st.detail << "\n";
  for (const auto& st : plan.left_out) o << "  - " << st.name << " (left out: " << st.detail << ")\n";
}

}  // namespace rbc::run
