#pragma once
// VTK XML ImageData (.vti) writer for lattice fields, raw appended binary (little-endian,
// UInt64 headers), readable by ParaView. Origin and spacing in units of a0, centred in y.
// Both files are written whole or not at all (core/io/atomic_file.hpp; io::WriteError).
#include <string>
#include <utility>
#include <vector>

#include "core/lbm/grid.hpp"

namespace rbc::io {

struct VtkField {
  std::string name;
  int components;                  // 1 (scalar) or 3 (vector, SoA input)
  const std::vector<double>* data;  // nodes() or 3*nodes() values
};

void write_vti(const std::string& path, const Grid& g, double a0_nodes, const std::vector<VtkField>& fields);

// The collection (.pvd) of the snapshots so far. A time step may hold several files, each its own
// part (ParaView shows the parts of one time step together: the fluid's .vti and the cells' .vtp).
struct PvdDataSet {
  double time;       // strain
  int part;          // 0: fluid, 1: membranes
  std::string file;  // relative to the .pvd
};
void write_pvd(const std::string& path, const std::vector<PvdDataSet>& sets);

}  // namespace rbc::io
