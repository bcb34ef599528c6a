#include "core/scene/scene_schema.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

namespace rbc::scene {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

KeySpec real(const char* s, const char* k, double Scene::*m, const char* unit, const char* def, double lo,
             bool lo_open, double hi, bool hi_open, const char* doc) {
  KeySpec r{s, k, KeyType::real, unit, def, lo, hi, lo_open, hi_open, {}, doc, m};
  return r;
}
KeySpec integer(const char* s, const char* k, int Scene::*m, const char* unit, const char* def, double lo, double hi,
                const char* doc) {
  KeySpec r{s, k, KeyType::integer, unit, def, lo, hi, false, false, {}, doc, m};
  return r;
}
KeySpec text(const char* s, const char* k, std::string Scene::*m, const char* def, std::vector<std::string> choices,
             const char* doc) {
  KeySpec r{s, k, KeyType::text, "-", def, 0, 0, false, false, std::move(choices), doc, m};
  return r;
}
KeySpec boolean(const char* s, const char* k, bool Scene::*m, const char* def, const char* doc) {
  KeySpec r{s, k, KeyType::boolean, "-", def, 0, 0, false, false, {}, doc, m};
  return r;
}

std::vector<KeySpec> build() {
  return {
      // [domain] geometry in units of the cell radius a0 (paper II.A: 16 x 10 x 16 a0, 16 nodes/a0)
      integer("domain", "a0_nodes", &Scene::a0_nodes, "nodes", "8", 2, 64, "lattice nodes per cell radius a0 (resolution)"),
      real("domain", "H", &Scene::H, "a0", "10.0", 0, true, 200, false, "wall-to-wall distance (walls at y = +-H/2)"),
      real("domain", "Lx", &Scene::Lx, "a0", "16.0", 0, true, 200, false, "span-wise (x, periodic) box length"),
      real("domain", "Lz", &Scene::Lz, "a0", "16.0", 0, true, 200, false, "stream-wise (z, periodic) box length"),
      // [fluid]
      real("fluid", "Re", &Scene::Re, "-", "0.2", 0, true, 100, false, "Reynolds number rho gamma_dot0 a0^2 / mu0"),
      real("fluid", "tau0", &Scene::tau0, "-", "1.0", 0.505, false, 20, false,
           "relaxation time of the outer fluid (lattice units; tau+ with TRT); nu0 = (tau0 - 1/2)/3"),
      text("fluid", "collision", &Scene::collision, "\"bgk\"", {"bgk", "trt"},
           "collision operator: BGK (the paper's) or two-relaxation-time TRT (docs/method/01-lattice-boltzmann.md)"),
      real("fluid", "Lambda", &Scene::Lambda, "-", "0.1875", 0, true, 100, false,
           "TRT magic parameter (tau+ - 1/2)(tau- - 1/2), held fixed under viscosity contrast; 3/16 puts bounce-back "
           "walls half-way at every tau (trt only)"),
      // [shear]
      text("shear", "mode", &Scene::mode, "\"oscillatory\"", {"oscillatory", "steady"},
           "wall motion: gamma_dot(t) = gamma_dot0 cos(2 pi f t), or constant gamma_dot0"),
      real("shear", "f_in", &Scene::f_in, "-", "0.1", 0, true, 100, false, "input frequency f / gamma_dot0 (oscillatory)"),
      real("shear", "t_end", &Scene::t_end, "strain", "100.0", 0, true, 1e7, false, "run length in strain gamma_dot0 t"),
      integer("shear", "samples_per_period", &Scene::samples_per_period, "-", "100", 4, 100000,
              "time-series rows per oscillation period (oscillatory)"),
      real("shear", "sample_interval", &Scene::sample_interval, "strain", "0.1", 0, true, 1e6, false,
           "strain between time-series rows (steady)"),
      real("shear", "pre_shear", &Scene::pre_shear, "strain", "0.0", 0, false, 1e7, false,
           "steady shear at gamma_dot0 before the oscillation (paper II.C: gamma_dot0 t >= 40); time is reset to 0 "
           "where the oscillation starts, its rows have t < 0 (oscillatory)"),
      // [cells] (paper II.A; stages land with the membrane and coupling issues)
      integer("cells", "count", &Scene::count, "-", "0", 0, 100000,
              "number of cells; 0 = cell-free, 1: placed at x, y, z, > 1: on a lattice (not with phi)"),
      real("cells", "phi", &Scene::phi, "-", "0.0", 0, false, 0.6, false,
           "volume fraction; > 0 places round(phi V_box / V_cell) cells on a lattice (not with count)"),
      text("cells", "wall_spreading", &Scene::wall_spreading, "\"adjoint\"", {"adjoint", "mirror"},
           "spreading within 2 spacings of a wall: the transpose of the interpolation (force and torque of fluid "
           "plus walls exact), or the older mirror rule (docs/method/03-immersed-boundary.md)"),
      text("cells", "delta_kernel", &Scene::delta_kernel, "\"cosine4\"", {"cosine4", "peskin4", "roma3"},
           "immersed-boundary delta function: the paper's cosine kernel, Peskin's 4-point kernel of zero first "
           "moment, which stops a fine membrane's swing in steady shear (docs/stability.md, decision 49), or Roma's "
           "3-point kernel, one spacing narrower (docs/method/03-immersed-boundary.md, decision 54)"),
      real("cells", "retraction", &Scene::retraction, "dx", "0.0", 0, false, 1, false,
           "immersed boundary at points retracted by this distance along the inward normal, against the "
           "kernel's effective size (Breugem 2012; docs/method/03-immersed-boundary.md, decision 55); 0 = at "
           "the membrane nodes, the paper's method"),
      text("cells", "placement", &Scene::placement, "\"lattice\"", {"lattice", "random"},
           "several cells: parallel cells on a regular lattice, or random positions and orientations packed by "
           "Monte-Carlo compression (docs/method/08-dense-packing.md); both keep 2 dx between membranes"),
      integer("cells", "seed", &Scene::seed, "-", "1", 0, 2147483647, "seed of the random placement (same seed, same placement)"),
      real("cells", "packing_seconds", &Scene::packing_seconds, "s", "60.0", 0, true, 86400, false,
           "CPU seconds the random placement may take before it gives up (exit 2 with the largest phi reached)"),
      real("cells", "x", &Scene::x, "a0", "0.0", -100, false, 100, false,
           "centre of a single cell (count = 1), span-wise, from the box centre"),
      real("cells", "y", &Scene::y, "a0", "0.0", -100, false, 100, false,
           "centre of a single cell (count = 1), wall-normal, from the mid-plane"),
      real("cells", "z", &Scene::z, "a0", "0.0", -100, false, 100, false,
           "centre of a single cell (count = 1), stream-wise, from the box centre"),
      real("cells", "tilt", &Scene::tilt, "deg", "0.0", -180, false, 180, false,
           "rotation of every cell about x through its centre (shear plane); RBC axis starts along y"),
      text("cells", "integrator", &Scene::integrator, "\"rk4\"", {"rk4", "euler"}, "membrane node update (paper: explicit RK4)"),
      integer("cells", "update_every", &Scene::update_every, "steps", "1", 1, 1000,
              "fluid steps per update of the cell stages (forces, spreading, node update of that many steps; "
              "HemoCell's time-scale separation); 1 = every step, the paper's scheme; above 1 changes the "
              "results (docs/method/09-multirate.md)"),
      boolean("cells", "volume_constraint", &Scene::volume_constraint, "true", "restore each cell's volume every step (Freund 2007)"),
      real("cells", "indicator_bound", &Scene::indicator_bound, "dx", "0.1", 0, true, 1, false,
           "largest membrane displacement between viscosity-indicator updates"),
      text("cells", "shape", &Scene::shape, "\"rbc\"", {"rbc", "rbc_thin", "sphere"},
           "reference shape: rbc = classical Evans-Fung biconcave cell (max thickness 0.656 a0, the "
           "volume the paper's cell counts imply), rbc_thin = the same scaled to the printed a0/2, or sphere"),
      integer("cells", "mesh_level", &Scene::mesh_level, "-", "4", 0, 5, "icosahedral subdivision level (4: 5,120 elements)"),
      text("cells", "law", &Scene::law, "\"skalak\"", {"skalak", "neo-hookean"}, "membrane constitutive law"),
      real("cells", "C", &Scene::C, "-", "100.0", 0, false, 1e4, false, "Skalak area-dilation coefficient"),
      real("cells", "Ca0", &Scene::Ca0, "-", "0.05", 0, true, 10, false, "capillary number mu0 gamma_dot0 a0 / Gs"),
      real("cells", "lambda", &Scene::lambda, "-", "5.0", 0.01, false, 100, false, "viscosity ratio mu1 / mu0"),
      real("cells", "kb", &Scene::kb, "J", "5e-19", 0, false, 1e-15, false, "bending modulus (Li et al. 2005)"),
      real("cells", "Gs", &Scene::Gs, "N/m", "4e-6", 0, true, 1, false, "surface shear modulus (converts kb)"),
      real("cells", "a0", &Scene::a0, "m", "4e-6", 0, true, 1, false, "cell radius (converts kb)"),
      // [gpu] implementation choices of the CUDA backend (spreading: no effect on the physics)
      text("gpu", "spreading", &Scene::spreading, "\"tiled\"", {"gather", "atomic", "tiled"},
           "--backend gpu: shared-memory tiles (fastest), sorted gather, or integer atomics; all three add "
           "in fixed point and give the reference's field bit for bit (no effect on the reference backend)"),
      text("gpu", "precision", &Scene::precision, "\"fp64\"", {"fp64", "fp32", "fp32-arithmetic"},
           "--backend gpu: storage of the populations; fp32 keeps f_i - w_i in floats (152 instead of 304 B per "
           "node, FP64 arithmetic; not bit for bit with the reference: docs/gpu.md, FP32 storage); "
           "fp32-arithmetic also collides in float on f_i - w_i (BGK only; decision 56); the host "
           "backends store FP64 and refuse both"),
      // [output]
      boolean("output", "vtk", &Scene::vtk, "true", "write VTK XML snapshots for ParaView: the fluid fields and, with cells, the membranes (fields.pvd)"),
      boolean("output", "vtk_force", &Scene::vtk_force, "false",
              "with cells: also the force density spread onto the lattice (Guo's F, lattice units) in each "
              "fields_N.vti, 24 B per node; with lambda != 1 the viscosity indicator I is always there"),
      boolean("output", "stresslet_split", &Scene::stresslet_split, "false",
              "with cells: timeseries.csv also gets mu_sp_membrane and mu_sp_contrast, the two terms of "
              "mu_sp (paper eq. stresslet: the membranes' load, and the viscosity contrast's (1 - lambda) term)"),
      real("output", "vtk_interval", &Scene::vtk_interval, "strain", "0.0", 0, false, 1e7, false,
           "strain between VTK snapshots; 0 = final snapshot only"),
      real("output", "progress_seconds", &Scene::progress_seconds, "s", "2.0", 0, true, 3600, false,
           "wall-clock seconds between progress lines"),
      real("output", "checkpoint_interval", &Scene::checkpoint_interval, "strain", "0.0", 0, false, 1e7, false,
           "strain between checkpoints (checkpoint.bin; rbcrheo resume DIR continues bit for bit); 0 = none"),
  };
}

int edit_distance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int sub = prev[j - 1] + (std::tolower(a[i - 1]) == std::tolower(b[j - 1]) ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string number(double v) {
  if (v == kInf) return "inf";
  std::ostringstream o;
  o << v;
  return o.str();
}
}  // namespace

std::string KeySpec::range_text() const {
  switch (type) {
    case KeyType::text: {
      std::string s = "one of: ";
      for (std::size_t i = 0; i < choices.size(); ++i) s += (i ? ", " : "") + choices[i];
      return s;
    }
    case KeyType::boolean:
      return "true or false";
    case KeyType::integer:
      return "integer in [" + number(min) + ", " + number(max) + "]";
    case KeyType::real:
      return std::string(min_open ? "(" : "[") + number(min) + ", " + number(max) + (max_open ? ")" : "]");
  }
  return "";
}

const std::vector<KeySpec>& schema() {
  static const std::vector<KeySpec> s = build();
  return s;
}

const KeySpec* find_key(const std::string& section, const std::string& key) {
  for (const auto& k : schema())
    if (k.section == section && k.key == key) return &k;
  return nullptr;
}

std::string nearest_key(const std::string& name) {
  std::string best;
  int best_d = 1 << 30;
  for (const auto& k : schema()) {
    // Compare with the full name and with the bare key (a key put in the wrong section).
    const int d = std::min(edit_distance(name, k.full()),
                           edit_distance(name.substr(name.find('.') + 1), k.key));
    if (d < best_d) best_d = d, best = k.full();
  }
  return best;
}

std::string schema_markdown() {
  std::ostringstream o;
  std::string section;
  for (const auto& k : schema()) {
    if (k.section != section) {
      section = k.section;
      o << "\n### [" << section << "]\n\n| key | unit | default | allowed | meaning |\n|---|---|---|---|---|\n";
    }
    o << "| `" << k.key << "` | " << k.unit << " | `" << k.def << "` | " << k.range_text() << " | " << k.doc
      << " |\n";
  }
  return o.str();
}

}  // namespace rbc::scene
