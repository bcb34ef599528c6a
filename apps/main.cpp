// rbcrheo: RBC-suspension rheology in oscillatory shear (LBM + IBM + FEM membranes).
#include <iostream>
#include <new>
#include <vector>

#include "apps/commands.hpp"
#include "core/build_info.hpp"
#include "core/run/provenance.hpp"
#include "core/input_error.hpp"

int main(int argc, char** argv) {
  CLI::App root{"rbcrheo: red-blood-cell suspensions in oscillatory shear (reference OpenMP + CUDA solvers)"};
  rbc::run::set_command_line(argc, argv);
  root.set_version_flag("--version", rbc::version_text(), "print the version, the build and the compilers, and exit");
  root.require_subcommand(1);
  std::vector<rbc::app::Command> commands;
  commands.push_back(rbc::app::add_run_command(root));
  commands.push_back(rbc::app::add_resume_command(root));
  commands.push_back(rbc::app::add_info_command(root));
#ifdef RBC_HAS_MESH_COMMAND
  commands.push_back(rbc::app::add_mesh_command(root));
#endif
#ifdef RBC_HAS_ANALYZE_COMMAND
  commands.push_back(rbc::app::add_analyze_command(root));
#endif
  commands.push_back(rbc::app::add_compare_command(root));
  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = root.exit(e);
    return code == 0 ? 0 : 2;  // bad command line is bad input
  }
  try {
    for (auto& c : commands)
      if (c.app && c.app->parsed()) return c.run();
  } catch (const rbc::InputError& e) {
    std::cerr << "rbcrheo: error: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc& e) {  // run and resume say more, with the figures (docs/memory.md)
    std::cerr << "rbcrheo: failure: out of memory: an allocation failed (" << e.what() << "); docs/memory.md\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "rbcrheo: failure: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
