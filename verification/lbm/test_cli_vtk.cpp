// The VTK snapshots of a run with cells (docs/run-directory.md, "VTK snapshots"): every snapshot
// writes fields_N.vti and cells_N.vtp, fields.pvd lists both per time step, the .vtp holds every
// membrane node and triangle, its tensions give the time series' T_iso and T1, and
// scripts/plot_run.py draws snapshot.png from it.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/cells/cell_placement.hpp"
#include "core/io/membrane_vtp.hpp"
#include "core/membrane/membrane_reference.hpp"
#include "core/scene/scene.hpp"

namespace fs = std::filesystem;
using namespace rbc;

namespace {

int run_cmd(const std::string& cmd, std::string* out = nullptr) {
  const std::string log = (fs::temp_directory_path() / ("rbcrheo_vtk_" + std::to_string(getpid()) + "_" +
                                                        ::testing::UnitTest::GetInstance()->current_test_info()->name() +
                                                        ".log")).string();
  const int st = std::system((cmd + " > " + log + " 2>&1").c_str());
  if (out) {
    std::ifstream in(log);
    std::stringstream b;
    b << in.rdbuf();
    *out = b.str();
  }
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

// Three RBCs of the default scene side by side (mesh level 2: 162 nodes, 320 triangles each), a
// snapshot every 0.25 strain to t_end = 0.5: 240 steps, snapshots at t = 0.25 (with a row of the
// time series) and 0.5 (the final state; rows are for t < t_end).
const std::string kThreeCellRun =
    "run default --set cells.count=3 --set domain.Lx=7.5 --set domain.Lz=2.5 --set cells.tilt=0 "
    "--set shear.t_end=0.5 --set output.vtk=true --set output.vtk_interval=0.25 --threads 1 --quiet --out ";

fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("rbcrheo_vtk_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  return d;
}

std::string attribute(const std::string& line, const std::string& name) {
  const auto at = line.find(" " + name + "=\"");
  if (at == std::string::npos) return {};
  const auto start = at + name.size() + 3;
  return line.substr(start, line.find('"', start) - start);
}

// fields.pvd: timestep -> {part -> file}.
std::map<double, std::map<int, std::string>> pvd_sets(const fs::path& pvd) {
  std::map<double, std::map<int, std::string>> sets;
  std::ifstream in(pvd);
  for (std::string line; std::getline(in, line);)
    if (line.find("<DataSet ") != std::string::npos)
      sets[std::stod(attribute(line, "timestep"))][std::stoi(attribute(line, "part"))] = attribute(line, "file");
  return sets;
}

membrane::MembraneReference reference_of(const fs::path& dir) {
  return membrane::make_membrane_reference(cells::reference_shape(scene::load_scene((dir / "scene.toml").string())));
}

// The row of timeseries.csv at strain t (to the pvd's 6 digits): column name -> value.
std::map<std::string, double> row_at(const fs::path& csv, double t) {
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> names;
  std::stringstream hs(header);
  for (std::string c; std::getline(hs, c, ',');) names.push_back(c);
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::map<std::string, double> row;
    std::size_t k = 0;
    for (std::string c; std::getline(ls, c, ',') && k < names.size(); ++k) row[names[k]] = std::stod(c);
    if (std::fabs(row["t"] - t) < 1e-6) return row;
  }
  return {};
}

// One array of a .vti as core/io/vtk_writer.cpp writes it (raw appended Float64, UInt64 byte
// counts, vectors interleaved): name -> values, in the file's order.
std::map<std::string, std::vector<double>> read_vti(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream b;
  b << in.rdbuf();
  const std::string text = b.str();
  const std::size_t data = text.find("<AppendedData encoding=\"raw\">\n_");
  std::map<std::string, std::vector<double>> out;
  if (data == std::string::npos) return out;
  const std::size_t base = text.find('_', data) + 1;
  for (std::size_t at = text.find("<DataArray "); at < data; at = text.find("<DataArray ", at + 1)) {
    const std::string line = text.substr(at, text.find('>', at) - at);
    const std::size_t off = base + std::stoull(attribute(line, "offset"));
    std::uint64_t bytes = 0;
    std::memcpy(&bytes, text.data() + off, sizeof bytes);
    std::vector<double> v(bytes / sizeof(double));
    std::memcpy(v.data(), text.data() + off + sizeof bytes, bytes);
    out[attribute(line, "Name")] = std::move(v);
  }
  return out;
}

}  // namespace

// The fluid's snapshot with cells (docs/run-directory.md, "VTK snapshots"): the default scene's
// lambda = 5 puts the interior indicator I in every .vti, output.vtk_force the spread force.
// I is in [0, 1], and its sum is the cells' volume: each column adds the exact length of its
// line inside a cell (decision 22), so the sum is the midpoint rule in x and z over the cells'
// cross-section, second order in dx/a0: measured +4.2% at the default a0 = 4 (level-2 RBC) and
// +1.0% at a0 = 8 (level 3), a ratio of 4.1; the bound is 6% at a0 = 4. The
// membrane force of a closed cell sums to zero (its energy is translation invariant), and the
// spreading moves the sum only by the fixed-point rounding, ~1e-17 of the largest force per
// contribution (docs/method/03-immersed-boundary.md, 3.4): |sum F| <= 1e-12 sum |F|.
TEST(Cli, VtkFluidSnapshotHoldsTheIndicatorAndTheSpreadForce) {
  const fs::path dir = fresh("fields"), plain = fresh("fields_plain");
  std::string out;
  ASSERT_EQ(run_cmd(std::string(RBCRHEO_EXE) + " " + kThreeCellRun + dir.string() + " --set output.vtk_force=true",
                    &out), 0) << out;
  const auto f = read_vti(dir / "fields_000000.vti");
  ASSERT_TRUE(f.count("rho") && f.count("u_over_Uwall") && f.count("indicator") && f.count("force")) << out;
  const std::size_t N = f.at("rho").size();
  ASSERT_EQ(f.at("indicator").size(), N);
  ASSERT_EQ(f.at("force").size(), 3 * N);
  double volume = 0;
  for (double I : f.at("indicator")) {
    ASSERT_TRUE(I >= 0.0 && I <= 1.0) << I;
    volume += I;
  }
  const auto ref = reference_of(dir);
  const double a0 = scene::load_scene((dir / "scene.toml").string()).a0_nodes;
  const double want = 3 * ref.volume0 * a0 * a0 * a0;
  std::printf("[vtk] sum of I %.6g, 3 V0 a0^3 %.6g (%.2f%%)\n", volume, want, 100 * (volume / want - 1));
  EXPECT_NEAR(volume / want, 1.0, 0.06);
  double sum[3] = {0, 0, 0}, total = 0;
  for (std::size_t n = 0; n < N; ++n)
    for (int c = 0; c < 3; ++c) sum[c] += f.at("force")[3 * n + c], total += std::fabs(f.at("force")[3 * n + c]);
  EXPECT_GT(total, 0.0);
  for (double s : sum) EXPECT_LE(std::fabs(s), 1e-12 * total) << s << " of " << total;
  ASSERT_EQ(run_cmd(std::string(RBCRHEO_EXE) + " " + kThreeCellRun + plain.string(), &out), 0) << out;
  const auto g = read_vti(plain / "fields_000000.vti");
  EXPECT_TRUE(g.count("indicator"));
  EXPECT_FALSE(g.count("force")) << "the force density only with output.vtk_force";
  EXPECT_EQ(g.at("indicator"), f.at("indicator"));
  fs::remove_all(dir);
  fs::remove_all(plain);
}

// Every snapshot: fields_N.vti and cells_N.vtp, both in fields.pvd at its time step (parts 0 and
// 1); the .vtp has one piece per cell, cells x mesh nodes points with their cell_id, and triangles
// whose three points are valid and of one cell.
TEST(Cli, VtkSnapshotsHoldEveryMembrane) {
  const fs::path dir = fresh("pieces");
  std::string out;
  ASSERT_EQ(run_cmd(std::string(RBCRHEO_EXE) + " " + kThreeCellRun + dir.string(), &out), 0) << out;
  const auto sets = pvd_sets(dir / "fields.pvd");
  ASSERT_EQ(sets.size(), 2u) << "time steps 0.25 and 0.5, the final one written once";
  EXPECT_EQ(sets.begin()->first, 0.25);
  const auto ref = reference_of(dir);
  const int nn = ref.topology.num_nodes, ne = ref.topology.num_elements, nc = 3;
  int index = 0;
  for (const auto& [t, parts] : sets) {
    char vti[32], vtp[32];
    std::snprintf(vti, sizeof vti, "fields_%06d.vti", index);
    std::snprintf(vtp, sizeof vtp, "cells_%06d.vtp", index++);
    ASSERT_EQ(parts.size(), 2u) << "t = " << t;
    EXPECT_EQ(parts.at(0), vti);
    EXPECT_EQ(parts.at(1), vtp);
    EXPECT_TRUE(fs::exists(dir / vti));
    const io::MembraneVtpData d = io::read_membrane_vtp((dir / vtp).string());
    EXPECT_EQ(d.pieces, nc);
    ASSERT_EQ(d.cell_id.size(), static_cast<std::size_t>(nc) * nn);
    ASSERT_EQ(d.points.size(), 3 * d.cell_id.size());
    ASSERT_EQ(d.velocity.size(), d.points.size());
    ASSERT_EQ(d.offsets.size(), static_cast<std::size_t>(nc) * ne);
    ASSERT_EQ(d.connectivity.size(), 3 * d.offsets.size());
    ASSERT_EQ(d.J_s.size(), d.offsets.size());
    ASSERT_EQ(d.T_iso.size(), d.offsets.size());
    ASSERT_EQ(d.T1.size(), d.offsets.size());
    for (std::size_t i = 0; i < d.cell_id.size(); ++i) ASSERT_EQ(d.cell_id[i], static_cast<int>(i / nn)) << i;
    for (std::size_t e = 0; e < d.offsets.size(); ++e) {
      ASSERT_EQ(d.offsets[e], static_cast<std::int32_t>(3 * (e + 1))) << e;
      for (int k = 0; k < 3; ++k) {
        const std::int32_t p = d.connectivity[3 * e + k];
        ASSERT_TRUE(p >= 0 && p < static_cast<std::int32_t>(d.cell_id.size())) << e;
        ASSERT_EQ(d.cell_id[p], static_cast<int>(e / ne)) << "triangle " << e << " spans two cells";
      }
      ASSERT_TRUE(d.J_s[e] > 0.9f && d.J_s[e] < 1.1f) << e << ": " << d.J_s[e];
      ASSERT_TRUE(std::isfinite(d.T_iso[e]) && d.T1[e] >= d.T_iso[e]) << e;
    }
    // The .vti's frame [a0]: x in the periodic box (each cell's node mean in it), y across the gap.
    for (std::size_t i = 0; i < d.cell_id.size(); ++i) {
      ASSERT_TRUE(std::fabs(d.points[3 * i + 1]) < 2.0f) << i;  // H = 4 a0
      ASSERT_TRUE(d.points[3 * i] > -1.5f && d.points[3 * i] < 9.0f) << i;  // Lx = 7.5 a0
    }
  }
  fs::remove_all(dir);
}

// timeseries.csv's T_iso and T1 at t are the means over the cells of sum_e A_e T_e / sum_e A_e
// (docs/method/05-cell-observables.md, 5.3), A_e the current element area. The file holds J_s
// = A_e/A0_e and T_e as Float32 (to keep 877 level-4 cells near 60 MB), so the mean rebuilt
// with A_e = J_s A0_e (A0 from the scene's reference mesh) is not the row's to its 12 printed
// digits. With u = 2^-24, each weight and tension off by at most u relative:
//   |mean_file - mean| <= u max|T| + 2u/(1-u) max|T - mean| <= 5u max_e|T_e|,
// plus the row's own rounding, 1e-11 relative. That bound is what is tested.
TEST(Cli, VtkMembraneTensionsGiveTheTimeSeriesMeans) {
  const fs::path dir = fresh("tension");
  std::string out;
  ASSERT_EQ(run_cmd(std::string(RBCRHEO_EXE) + " " + kThreeCellRun + dir.string(), &out), 0) << out;
  const auto ref = reference_of(dir);
  const int ne = ref.topology.num_elements;
  const io::MembraneVtpData d = io::read_membrane_vtp((dir / "cells_000000.vtp").string());
  const auto row = row_at(dir / "timeseries.csv", 0.25);
  ASSERT_FALSE(row.empty()) << "no row at t = 0.25";
  const int nc = d.pieces;
  ASSERT_EQ(d.J_s.size(), static_cast<std::size_t>(nc) * ne);
  const double u = std::ldexp(1.0, -24);
  for (const char* col : {"T_iso", "T1"}) {
    const std::vector<float>& T = std::string(col) == "T_iso" ? d.T_iso : d.T1;
    double mean = 0, tmax = 0;
    for (int c = 0; c < nc; ++c) {
      double a = 0, at = 0;
      for (int e = 0; e < ne; ++e) {
        const double w = static_cast<double>(d.J_s[c * ne + e]) * ref.elements[e].A0;
        a += w;
        at += w * T[c * ne + e];
        tmax = std::max(tmax, std::fabs(static_cast<double>(T[c * ne + e])));
      }
      mean += at / a;
    }
    mean /= nc;
    const double want = row.at(col), diff = std::fabs(mean - want);
    const double bound = 5 * u * tmax * (1 + 1e-6) + 1e-11 * std::fabs(want) + 1e-300;
    std::printf("[vtk] %s at t = 0.25: from the .vtp %.12g, timeseries.csv %.12g, |diff| %.2e, bound %.2e\n", col,
                mean, want, diff, bound);
    EXPECT_LE(diff, bound) << col;
  }
  fs::remove_all(dir);
}

// scripts/plot_run.py writes snapshot.png from the last .vtp, and its Python reader
// (scripts/membrane_vtp.py: xml, numpy, zlib) decodes the same arrays as the C++ one. Skips
// without /usr/bin/python3 and matplotlib (scripts/install-deps installs them).
TEST(Cli, VtkPlotRunDrawsTheSnapshot) {
  if (run_cmd("/usr/bin/python3 -c 'import matplotlib, numpy'") != 0)
    GTEST_SKIP() << "no /usr/bin/python3 with matplotlib and numpy";
  const fs::path dir = fresh("plot");
  std::string out;
  ASSERT_EQ(run_cmd(std::string(RBCRHEO_EXE) + " " + kThreeCellRun + dir.string(), &out), 0) << out;
  const std::string scripts = std::string(RBC_SOURCE_DIR) + "/scripts";
  ASSERT_EQ(run_cmd("/usr/bin/python3 " + scripts + "/plot_run.py " + dir.string(), &out), 0) << out;
  EXPECT_GT(fs::file_size(dir / "snapshot.png"), 10000u) << out;
  const std::string py = "/usr/bin/python3 -c 'import sys; sys.path.insert(0, \"" + scripts +
                         "\"); import membrane_vtp as m; d = m.read_vtp(\"" + (dir / "cells_000001.vtp").string() +
                         "\"); print(len(d[\"points\"]), len(d[\"triangles\"]), int(d[\"triangles\"].max()), "
                         "repr(float(d[\"T_iso\"].astype(float).sum())), repr(float(d[\"velocity\"].astype(float)"
                         ".sum())))'";
  ASSERT_EQ(run_cmd(py, &out), 0) << out;
  const io::MembraneVtpData d = io::read_membrane_vtp((dir / "cells_000001.vtp").string());
  double t = 0, v = 0;
  for (float x : d.T_iso) t += x;
  for (float x : d.velocity) v += x;
  std::istringstream in(out);
  std::size_t points = 0, triangles = 0;
  long top = 0;
  double pt = 0, pv = 0;
  in >> points >> triangles >> top >> pt >> pv;
  EXPECT_EQ(points, d.cell_id.size()) << out;
  EXPECT_EQ(triangles, d.J_s.size()) << out;
  EXPECT_EQ(top, *std::max_element(d.connectivity.begin(), d.connectivity.end())) << out;
  EXPECT_NEAR(pt, t, 1e-9 * (1 + std::fabs(t))) << out;  // the same floats, summed in other orders
  EXPECT_NEAR(pv, v, 1e-9 * (1 + std::fabs(v))) << out;
  fs::remove_all(dir);
}
