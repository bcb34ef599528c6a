#include "core/run/checkpoint.hpp"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <stdexcept>
#include <streambuf>

#include "core/io/atomic_file.hpp"
#include "core/io/binary_io.hpp"
#include "core/io/crc32c.hpp"

namespace rbc::run {

namespace {

namespace fs = std::filesystem;

constexpr char kMagic[8] = {'R', 'B', 'C', 'C', 'K', 'P', 'T', '\0'};
constexpr std::size_t kHeader = sizeof kMagic + 2 * sizeof(std::uint32_t);
struct BlockName {
  char tag[4];
  const char* what;
};
constexpr BlockName kBlocks[] = {{{'S', 'C', 'E', 'N'}, "scene"},
                                 {{'L', 'O', 'O', 'P'}, "loop state"},
                                 {{'F', 'L', 'U', 'I'}, "fluid populations"},
                                 {{'C', 'E', 'L', 'L'}, "cells"},
                                 {{'W', 'A', 'L', 'L'}, "wall layer"}};

// One block being written: the payload streams into the file and into its CRC; the length is
// filled in at the end (it precedes the payload).
class BlockWriter : std::streambuf {
 public:
  BlockWriter(io::AtomicFile& f, const BlockName& b) : f_(f), at_(f.written()), out_(this) {
    out_.exceptions(std::ios::badbit);
    const std::uint64_t zero = 0;
    f_.write(&zero, sizeof zero);
    f_.write(b.tag, sizeof b.tag);
    crc_ = io::crc32c_update(io::crc32c_init(), b.tag, sizeof b.tag);
  }
  std::ostream& out() { return out_; }
  void finish() {
    const std::uint64_t length = f_.written() - at_ - sizeof(std::uint64_t) - 4;
    const std::uint32_t crc = io::crc32c_final(crc_);
    f_.write(&crc, sizeof crc);
    f_.write_at(at_, &length, sizeof length);
  }

 private:
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    crc_ = io::crc32c_update(crc_, s, static_cast<std::size_t>(n));
    f_.write(s, static_cast<std::size_t>(n));
    return n;
  }
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    const char ch = traits_type::to_char_type(c);
    xsputn(&ch, 1);
    return c;
  }
  io::AtomicFile& f_;
  std::uint64_t at_;
  std::uint32_t crc_;
  std::ostream out_;
};

void write_loop_state(std::ostream& o, const LoopState& st) {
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
  io::write_pod(o, st.cell_cycle_start);
}

LoopState read_loop_state(std::istream& in) {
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
  st.cell_cycle_start = io::read_pod<long long>(in, "cell update cycle");
  return st;
}

[[noreturn]] void damaged(const std::string& path, const std::string& what) {
  throw CheckpointDamaged(path + ": " + what);
}

}  // namespace

void write_checkpoint(const std::string& dir, const std::string& scene_toml, const LoopState& st,
                      FluidSolver& fluid, CellStages* cells, const cells::WallLayer* layer) {
  io::AtomicFile f((fs::path(dir) / kCheckpointFile).string());
  char header[kHeader];
  std::memcpy(header, kMagic, sizeof kMagic);
  std::memcpy(header + sizeof kMagic, &kCheckpointVersion, sizeof kCheckpointVersion);
  const std::uint32_t hcrc = io::crc32c(header, sizeof kMagic + sizeof kCheckpointVersion);
  std::memcpy(header + sizeof kMagic + sizeof kCheckpointVersion, &hcrc, sizeof hcrc);
  f.write(header, sizeof header);
  {
    BlockWriter b(f, kBlocks[0]);
    io::write_string(b.out(), scene_toml);
    b.finish();
  }
  {
    BlockWriter b(f, kBlocks[1]);
    write_loop_state(b.out(), st);
    b.finish();
  }
  {
    BlockWriter b(f, kBlocks[2]);
    std::vector<double> pop;
    fluid.get_populations(pop);
    io::write_vector(b.out(), pop);
    b.finish();
  }
  {
    BlockWriter b(f, kBlocks[3]);
    io::write_pod(b.out(), static_cast<std::uint8_t>(cells != nullptr));
    if (cells) cells->save_state(fluid, b.out());
    b.finish();
  }
  {
    BlockWriter b(f, kBlocks[4]);
    io::write_pod(b.out(), static_cast<std::uint8_t>(layer != nullptr));
    if (layer) layer->save(b.out());
    b.finish();
  }
  f.commit((fs::path(dir) / kPreviousCheckpointFile).string());
}

VerifiedCheckpoint verify_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) damaged(path, "cannot be opened");
  in.seekg(0, std::ios::end);
  const std::uint64_t size = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0);
  char header[kHeader];
  if (size < kHeader || !in.read(header, kHeader)) damaged(path, "cut short in its header");
  if (std::memcmp(header, kMagic, sizeof kMagic) != 0) damaged(path, "not an rbcrheo checkpoint");
  std::uint32_t version, hcrc;
  std::memcpy(&version, header + sizeof kMagic, sizeof version);
  std::memcpy(&hcrc, header + sizeof kMagic + sizeof version, sizeof hcrc);
  const bool header_ok = hcrc == io::crc32c(header, sizeof kMagic + sizeof version);
  // Version 1 had no checksums: its header is told by the version alone.
  if (version != kCheckpointVersion && (header_ok || version == 1))
    damaged(path, "format version " + std::to_string(version) + ", this rbcrheo reads version " +
                      std::to_string(kCheckpointVersion) + " only (resume with the rbcrheo that wrote it)");
  if (!header_ok) damaged(path, "checksum of the header does not match (the file is damaged)");
  VerifiedCheckpoint v{path, {}};
  std::uint64_t at = kHeader;
  std::vector<char> buf(std::size_t{1} << 20);
  for (const BlockName& b : kBlocks) {
    const std::string name = std::string("block ") + std::string(b.tag, 4) + " (" + b.what + ")";
    std::uint64_t length;
    char tag[4];
    if (size - at < sizeof length + sizeof tag || !in.read(reinterpret_cast<char*>(&length), sizeof length) ||
        !in.read(tag, sizeof tag))
      damaged(path, name + " missing: the file ends at byte " + std::to_string(size) + " (cut short)");
    if (std::memcmp(tag, b.tag, sizeof tag) != 0)
      damaged(path, name + " expected at byte " + std::to_string(at) + ", found another tag (the file is damaged)");
    at += sizeof length + sizeof tag;
    if (length > size - at || size - at - length < sizeof(std::uint32_t))
      damaged(path, name + " cut short: its length " + std::to_string(length) + " runs past the end of the file");
    std::uint32_t crc = io::crc32c_update(io::crc32c_init(), tag, sizeof tag);
    for (std::uint64_t left = length; left > 0;) {
      const std::size_t k = static_cast<std::size_t>(std::min<std::uint64_t>(left, buf.size()));
      if (!in.read(buf.data(), static_cast<std::streamsize>(k))) damaged(path, name + ": read failed");
      crc = io::crc32c_update(crc, buf.data(), k);
      left -= k;
    }
    std::uint32_t stored;
    if (!in.read(reinterpret_cast<char*>(&stored), sizeof stored)) damaged(path, name + ": read failed");
    if (stored != io::crc32c_final(crc)) damaged(path, "checksum of " + name + " does not match (the file is damaged)");
    v.blocks.emplace_back(at, length);
    at += length + sizeof stored;
  }
  if (at != size) damaged(path, std::to_string(size - at) + " bytes after the last block (the file is damaged)");
  return v;
}

ResumePoint choose_checkpoint(const std::string& dir) {
  const std::string newer = (fs::path(dir) / kCheckpointFile).string(),
                    older = (fs::path(dir) / kPreviousCheckpointFile).string();
  if (!fs::exists(newer) && !fs::exists(older))
    throw InputError("resume: no checkpoint " + newer + " (the scene needs output.checkpoint_interval > 0, or a "
                     "run stopped by SIGTERM/SIGINT)");
  std::string why;
  if (fs::exists(newer)) {
    try {
      return {verify_checkpoint(newer), {}};
    } catch (const CheckpointDamaged& e) {
      why = e.what();
    }
  } else {
    why = newer + ": missing";
  }
  if (!fs::exists(older)) throw CheckpointDamaged("resume: " + why + "; no " + older + " to fall back on");
  try {
    return {verify_checkpoint(older), why};
  } catch (const CheckpointDamaged& e) {
    throw CheckpointDamaged("resume: no usable checkpoint: " + why + "; " + e.what());
  }
}

LoopState read_checkpoint(const VerifiedCheckpoint& file, const std::string& scene_toml, FluidSolver& fluid,
                          CellStages* cells, cells::WallLayer* layer) {
  std::ifstream in(file.path, std::ios::binary);
  if (!in) throw std::runtime_error("resume: cannot open " + file.path);
  auto block = [&](int k) -> std::istream& {
    in.seekg(static_cast<std::streamoff>(file.blocks.at(k).first));
    return in;
  };
  auto end_of = [&](int k) {  // the payload read exactly: a checked block of another layout
    const auto [at, length] = file.blocks.at(k);
    if (static_cast<std::uint64_t>(in.tellg()) != at + length)
      throw CheckpointDamaged("resume: " + file.path + ": block " + std::string(kBlocks[k].tag, 4) +
                              " does not hold what this rbcrheo expects");
  };
  if (io::read_string(block(0), "scene") != scene_toml)
    throw InputError("resume: " + file.path + " belongs to another scene than the run directory's scene.toml");
  end_of(0);
  LoopState st = read_loop_state(block(1));
  end_of(1);
  fluid.set_populations(io::read_vector<double>(block(2), "populations"));
  end_of(2);
  const bool has_cells = io::read_pod<std::uint8_t>(block(3), "cells flag") != 0;
  if (has_cells != (cells != nullptr)) throw InputError("resume: " + file.path + ": cells do not match the scene");
  if (cells) cells->restore_state(fluid, in);
  end_of(3);
  const bool has_layer = io::read_pod<std::uint8_t>(block(4), "layer flag") != 0;
  if (has_layer != (layer != nullptr))
    throw InputError("resume: " + file.path + ": wall layer does not match the scene");
  if (layer) layer->restore(in);
  end_of(4);
  return st;
}

}  // namespace rbc::run
