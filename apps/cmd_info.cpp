// `rbcrheo info SCENE [--set k=v ...] [--backend cpu|reference|gpu]`: the derived lattice
// quantities, the stability numbers and the memory estimates (docs/memory.md; the host's for that
// backend). `rbcrheo info --keys` prints every scene key (the body of docs/scenes.md); `--json` one object.
#include <cstdio>
#include <iostream>

#include "apps/backend_factory.hpp"
#include "apps/commands.hpp"
#include "core/analysis/json_writer.hpp"
#include "core/cells/cell_placement.hpp"
#include "core/input_error.hpp"
#include "core/io/lattice_json.hpp"
#include "core/memory/gpu_time_estimate.hpp"
#include "core/memory/memory_model.hpp"
#include "core/run/run_driver.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/scene_schema.hpp"
#include "core/scene/units.hpp"

namespace rbc::app {

namespace {

// `rbcrheo info --json`: the scene's name, the lattice object of summary.json, the run length,
// the stability numbers, the cells, the memory estimates, the GPU time estimate, the stages and
// the warnings.
void print_info_json(const scene::Scene& s, const LatticeUnits& u, const run::StagePlan& plan,
                     const std::string& loops) {
  analysis::JsonWriter j(std::cout, /*pretty=*/false);
  j.begin_object();
  j.field("scene", s.name);
  io::write_lattice_json(j, u);
  j.field("total_steps", static_cast<long long>(u.total_steps));
  if (s.has_cells()) {
    const membrane::TriMesh ref = cells::reference_shape(s);
    const double V = cells::reference_volume(ref);
    const int N = cells::requested_cells(s, u, cells::counting_volume(s, ref));
    j.field("cells", N).field("nodes_per_cell", ref.num_nodes());
    j.field("volume_fraction", N * V * u.a0 * u.a0 * u.a0 / static_cast<double>(u.grid.nodes()));
    j.field("membrane_stability_number", u.membrane_stability_number);
    j.field("coupling_number", u.coupling_number);
    j.field("predicted_D_error_percent", predicted_D_error_percent(u.a0, s.tau0, s.collision, s.delta_kernel));
    if (!s.oscillatory()) j.field("predicted_D_swing_percent", predicted_steady_swing_percent(u.mesh_spacing, s.delta_kernel));
  } else {
    j.field("cells", 0);
  }
  j.field("gpu_memory_gb", memory::device_memory_estimate(s, u).total * 1e-9);
  j.field("gpu_minutes_estimate", memory::gpu_minutes_estimate(s, u));
  j.field("host_memory_gb", memory::host_memory_estimate(s, u, loops).total * 1e-9);
  j.field("host_memory_backend", loops);
  std::vector<std::string> run, out;
  for (const auto& st : plan.run) run.push_back(st.name);
  for (const auto& st : plan.left_out) out.push_back(st.name);
  j.field("stages", run).field("stages_left_out", out).field("warnings", u.warnings);
  j.end_object();
  std::cout << "\n";
}

}  // namespace

Command add_info_command(CLI::App& root) {
  auto* app = root.add_subcommand("info", "print the lattice quantities and stability numbers of a scene");
  struct Opts {
    std::string scene;
    std::vector<std::string> sets;
    std::string backend = "cpu";
    bool keys = false, json = false;
  };
  auto o = std::make_shared<Opts>();
  app->add_option("scene", o->scene, "scene TOML file, or 'default' for the built-in scene");
  app->add_option("--set", o->sets, "override a scene key: section.key=value (repeatable)");
  app->add_flag("--keys", o->keys, "list every scene key with unit, default and range (markdown)");
  app->add_option("--backend", o->backend, "the backend whose host memory the estimate counts: cpu (the default), "
                  "reference or gpu (docs/memory.md)");
  app->add_flag("--json", o->json, "print one JSON object (lattice quantities, stability numbers, stages)");
  return {app, [o]() {
            if (o->keys) {
              std::cout << scene::schema_markdown();
              return 0;
            }
            if (o->scene.empty()) throw InputError("info: missing SCENE (a TOML file, or 'default')");
            const auto s = scene::load_scene(o->scene, o->sets);
            const auto u = derive_units(s);
            const auto plan = run::assemble_stages(s, u);
            const std::string loops = host_loops(o->backend, /*estimate_only=*/true);
            if (o->json) {
              print_info_json(s, u, plan, loops);
              return 0;
            }
            std::cout << describe_units(s, u) << memory::describe_memory(s, u, loops);
            char line[320];
            std::snprintf(line, sizeof line, "  %-28s %14.6g   --backend gpu, gpu.precision = %s: t_0 + t_node N + "
                          "t_marker M a step, measured on an H100 (docs/gpu-performance.md, \"Time to solution\")\n",
                          "GPU time estimate [min]", memory::gpu_minutes_estimate(s, u), s.precision.c_str());
            std::cout << line;
            std::cout << "  stages:";
            for (const auto& st : plan.run) std::cout << " " << st.name;
            std::cout << "\n  left out:";
            for (const auto& st : plan.left_out) std::cout << " " << st.name;
            std::cout << "\n";
            return 0;
          }};
}

}  // namespace rbc::app
