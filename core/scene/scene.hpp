#pragma once
// A scene: the non-dimensional inputs of one run (principle 5, docs/decisions.md). Loaded from TOML,
// overridden by `--set section.key=value`, validated against scene_schema.hpp. Any bad key
// throws rbc::InputError naming the key, the value and the allowed range.
#include <string>
#include <vector>

namespace rbc::scene {

struct Scene {
  std::string name = "default";
  // [domain]
  int a0_nodes = 8;
  double H = 10, Lx = 16, Lz = 16;
  // [fluid]
  double Re = 0.2, tau0 = 1.0;
  std::string collision = "bgk";  // "bgk" or "trt" (core/lbm/collision_model.hpp)
  double Lambda = 3.0 / 16.0;     // TRT magic parameter
  // [shear]
  std::string mode = "oscillatory";
  double f_in = 0.1, t_end = 100;
  int samples_per_period = 100;
  double sample_interval = 0.1;
  double pre_shear = 0;  // strain of steady shear before the oscillation; t = 0 at its end
  // [cells]
  int count = 0;
  double phi = 0;
  std::string wall_spreading = "adjoint";  // "adjoint" or "mirror" (core/ibm/marker_stencil.hpp)
  double retraction = 0.0;                 // coupling points X - r_d n [dx] (core/ibm/coupling_point.hpp)
  std::string delta_kernel = "cosine4";    // "cosine4", "peskin4" or "roma3" (core/ibm/delta_kernel.hpp)
  std::string placement = "lattice";  // several cells: "lattice" or "random" (core/cells/random_packing.hpp)
  int seed = 1;                      // the random placement's seed
  double packing_seconds = 60;       // its CPU time limit
  double x = 0, y = 0, z = 0, tilt = 0;
  std::string integrator = "rk4";
  int update_every = 1;  // fluid steps per cell-stage update (core/run/cell_update_cycle.hpp)
  bool volume_constraint = true;
  double indicator_bound = 0.1;
  std::string shape = "rbc";
  int mesh_level = 4;
  std::string law = "skalak";
  double C = 100, Ca0 = 0.05, lambda = 5, kb = 5e-19, Gs = 4e-6, a0 = 4e-6;
  // [gpu]
  std::string spreading = "tiled";
  std::string precision = "fp64";  // population storage of --backend gpu (core/lbm/population_storage.hpp)
  // [output]
  bool vtk = true;
  bool vtk_force = false;  // the spread force density in each .vti (24 B per node)
  bool stresslet_split = false;  // timeseries.csv: mu_sp's membrane and viscosity-contrast terms
  double vtk_interval = 0, progress_seconds = 2;
  double checkpoint_interval = 0;  // strain between checkpoints; 0: none (core/run/checkpoint.hpp)

  bool oscillatory() const { return mode == "oscillatory"; }
  bool has_cells() const { return count > 0 || phi > 0; }
  // Resolved scene as TOML text (every key, defaults filled in).
  std::string to_toml() const;
};

// The built-in default scene (scripts/demo): cell-free SAOS, small enough for 2 cores.
std::string default_scene_toml();

// Parse TOML text (source_name for messages) and apply overrides "section.key=value".
Scene load_scene_text(const std::string& toml_text, const std::string& source_name,
                      const std::vector<std::string>& overrides = {});
// Load a file; "default" (or "builtin:default") selects the built-in default scene.
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace rbc::scene
