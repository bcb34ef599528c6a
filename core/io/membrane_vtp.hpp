#pragma once
// The membranes of all cells at one snapshot as one VTK XML PolyData file (cells_NNNNNN.vtp),
// beside the fluid's .vti (core/io/vtk_writer.hpp); docs/run-directory.md, "VTK snapshots".
//
// Layout: one Piece per cell. Every piece names the same connectivity and offsets arrays (one
// copy in the file: all cells share the reference mesh), 82 kB instead of 72 MB at 877 cells of
// 5,120 triangles. Point data cell_id (Int32), velocity (Float32 x 3, over
// U_wall like the fluid's u_over_Uwall); cell data J_s, T_iso, T1 (Float32); points Float32 in
// the .vti's frame [a0]. Appended binary, zlib-compressed in 32 KiB blocks (VTK's
// vtkZLibDataCompressor, UInt64 headers, little-endian). Written whole or not at all
// (core/io/atomic_file.hpp); a failed write throws io::WriteError naming the file.
#include <cstdint>
#include <string>
#include <vector>

#include "core/membrane/membrane_snapshot.hpp"
#include "core/membrane/tri_mesh.hpp"

namespace rbc::io {

// The frame of the fluid's .vti: x = X/a0, y = (Y - ny/2)/a0, z = Z/a0 for lattice coordinates
// (X, Y, Z); each cell is shifted by whole periods nx, nz so that its node mean lies in the box.
struct MembraneFrame {
  double a0;       // lattice nodes per a0
  int nx, ny, nz;  // the lattice
  double U_wall;   // velocities are written over this [lattice units]
};

void write_membrane_vtp(const std::string& path, const std::vector<membrane::Tri>& triangles,
                        const membrane::MembraneSnapshot& s, const MembraneFrame& frame);

// What write_membrane_vtp wrote, its pieces joined as ParaView joins them: connectivity and
// offsets refer to the joined points. Reads only this writer's format (tests); throws
// std::runtime_error on anything else.
struct MembraneVtpData {
  int pieces = 0;
  std::vector<float> points, velocity;  // 3 per point
  std::vector<std::int32_t> cell_id;    // per point
  std::vector<std::int32_t> connectivity, offsets;
  std::vector<float> J_s, T_iso, T1;    // per triangle
};
MembraneVtpData read_membrane_vtp(const std::string& path);

}  // namespace rbc::io
