#pragma once
// The `lattice` object of summary.json and of `rbcrheo info --json` (docs/run-directory.md):
// the derived lattice quantities, in lattice units.
#include <string>

#include "core/analysis/json_writer.hpp"
#include "core/lbm/trt_collision.hpp"
#include "core/scene/units.hpp"

namespace rbc::io {

inline void write_lattice_json(analysis::JsonWriter& j, const LatticeUnits& u) {
  const Grid& g = u.grid;
  j.key("lattice").begin_object();
  j.field("nx", g.nx).field("ny", g.ny).field("nz", g.nz).field("nodes", static_cast<long long>(g.nodes()));
  j.field("a0_nodes", u.a0).field("tau0", u.tau0).field("tau1", u.tau1).field("nu0", u.nu0);
  j.field("collision", std::string(u.collision.trt() ? "trt" : "bgk"));
  if (u.collision.trt())  // TRT: Lambda and tau- outside and inside (core/lbm/trt_collision.hpp)
    j.field("Lambda", u.collision.Lambda)
        .field("tau0_minus", lbm::trt_tau_minus(u.tau0, u.collision.Lambda))
        .field("tau1_minus", lbm::trt_tau_minus(u.tau1, u.collision.Lambda));
  j.field("gamma_dot0", u.gamma_dot0).field("U_wall", u.U_wall).field("Ma_wall", u.Ma_wall);
  j.field("f", u.f).field("steps_per_period", u.steps_per_period).field("steps_per_strain", u.steps_per_strain);
  j.field("sample_every_steps", u.sample_every).field("stokes_layer_a0", u.stokes_layer_a0);
  j.end_object();
}

}  // namespace rbc::io
