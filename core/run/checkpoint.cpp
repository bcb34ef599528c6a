#include "core/run/checkpoint.hpp"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/input_error.hpp"
#include "core/io/binary_io.hpp"

namespace rbc::run {

namespace {
constexpr char kMagic[8] = {'R', 'B', 'C', 'C', 'K', 'P', 'T', '\0'};
constexpr std::uint32_t kVersion = 1;
}  // namespace

void write_checkpoint(const std::string& dir, const std::string& scene_toml, const LoopState& st,
                      FluidSolver& fluid, CellStages* cells, const cells::WallLayer* layer) {
  namespace fs = std::filesystem;
  const fs::path tmp = fs::path(dir) / (std::string(kCheckpointFile) + ".tmp");
  {
    std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
    o.write(kMagic, sizeof kMagic);
    io::write_pod(o, kVersion);
    io::write_string(o, scene_toml);
    io::write_pod(o, st.n);
    for (double v : {st.next_sample, st.next_vtk, st.next_checkpoint}) io::write_pod(o, v);
    io::write_pod(o, st.vtk_index);
    io::write_pod(o, static_cast<std::uint64_t>(st.snapshots.size()));
    for (const auto& [t, f] : st.snapshots) {
      io::write_pod(o, t);
      io::write_string(o, f);
    }
    io::write_pod(o, st.previous);
    for (const auto* v : {&st.t_s, &st.gd_s, &st.tw_s, &st.mu_s, &st.t_prof}) io::write_vector(o, *v);
    io::write_pod(o, static_cast<std::uint64_t>(st.u_prof.size()));
    for (const auto& v : st.u_prof) io::write_vector(o, v);
    io::write_pod(o, st.last);
    io::write_pod(o, st.ts_bytes);
    io::write_pod(o, st.wall_seconds);
    io::write_pod(o, st.phase_seconds);
    std::vector<double> f;
    fluid.get_populations(f);
    io::write_vector(o, f);
    io::write_pod(o, static_cast<std::uint8_t>(cells != nullptr));
    if (cells) cells->save_state(fluid, o);
    io::write_pod(o, static_cast<std::uint8_t>(layer != nullptr));
    if (layer) layer->save(o);
    o.flush();
    if (!o) throw std::runtime_error("checkpoint: cannot write " + tmp.string());
  }
  fs::rename(tmp, fs::path(dir) / kCheckpointFile);
}

LoopState read_checkpoint(const std::string& dir, const std::string& scene_toml, FluidSolver& fluid,
                          CellStages* cells, cells::WallLayer* layer) {
  const std::string path = (std::filesystem::path(dir) / kCheckpointFile).string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("resume: no checkpoint " + path + " (the scene needs output.checkpoint_interval > 0)");
  char magic[sizeof kMagic];
  if (!in.read(magic, sizeof magic) || !std::equal(magic, magic + sizeof magic, kMagic))
    throw InputError("resume: " + path + " is not an rbcrheo checkpoint");
  if (io::read_pod<std::uint32_t>(in, "version") != kVersion)
    throw InputError("resume: " + path + " was written by another version of rbcrheo");
  if (io::read_string(in, "scene") != scene_toml)
    throw InputError("resume: " + path + " belongs to another scene than " + dir + "/scene.toml");
  LoopState st;
  st.n = io::read_pod<long long>(in, "step");
  st.next_sample = io::read_pod<double>(in, "sampling");
  st.next_vtk = io::read_pod<double>(in, "vtk cadence");
  st.next_checkpoint = io::read_pod<double>(in, "checkpoint cadence");
  st.vtk_index = io::read_pod<int>(in, "vtk index");
  const auto snaps = io::read_pod<std::uint64_t>(in, "snapshots");
  for (std::uint64_t k = 0; k < snaps; ++k) {
    const double t = io::read_pod<double>(in, "snapshot time");
    st.snapshots.emplace_back(t, io::read_string(in, "snapshot file"));
  }
  st.previous = io::read_pod<WallExchange>(in, "wall exchange");
  for (auto* v : {&st.t_s, &st.gd_s, &st.tw_s, &st.mu_s, &st.t_prof}) *v = io::read_vector<double>(in, "rows");
  st.u_prof.resize(io::read_pod<std::uint64_t>(in, "profile rows"));
  for (auto& v : st.u_prof) v = io::read_vector<double>(in, "profile");
  st.last = io::read_pod<CellObservables>(in, "observables");
  st.ts_bytes = io::read_pod<long long>(in, "timeseries length");
  st.wall_seconds = io::read_pod<double>(in, "wall time");
  st.phase_seconds = io::read_pod<decltype(st.phase_seconds)>(in, "phase times");
  fluid.set_populations(io::read_vector<double>(in, "populations"));
  const bool has_cells = io::read_pod<std::uint8_t>(in, "cells flag") != 0;
  if (has_cells != (cells != nullptr)) throw std::runtime_error("checkpoint: cells do not match the scene");
  if (cells) cells->restore_state(fluid, in);
  const bool has_layer = io::read_pod<std::uint8_t>(in, "layer flag") != 0;
  if (has_layer != (layer != nullptr)) throw std::runtime_error("checkpoint: wall layer does not match the scene");
  if (layer) layer->restore(in);
  return st;
}

}  // namespace rbc::run
