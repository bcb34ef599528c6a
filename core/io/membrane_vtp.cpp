#include "core/io/membrane_vtp.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "core/io/atomic_file.hpp"

namespace rbc::io {

namespace {

constexpr std::size_t kBlock = 32768;  // uncompressed bytes per zlib block (VTK's default)

// One appended array: VTK's compression header [blocks, block size, size of a partial last
// block (0: none), compressed size of each block] (UInt64), then the compressed blocks.
struct Encoded {
  std::vector<std::uint64_t> header;
  std::vector<unsigned char> data;
  std::uint64_t bytes() const { return header.size() * sizeof(std::uint64_t) + data.size(); }
};

Encoded encode(const void* p, std::size_t n) {
  Encoded e;
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  e.header = {blocks, kBlock, n % kBlock};
  const auto* src = static_cast<const unsigned char*>(p);
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t len = std::min(kBlock, n - b * kBlock);
    uLongf out = compressBound(len);
    const std::size_t at = e.data.size();
    e.data.resize(at + out);
    if (compress2(e.data.data() + at, &out, src + b * kBlock, len, Z_BEST_SPEED) != Z_OK)
      throw std::runtime_error("zlib: compress2 failed");
    e.data.resize(at + out);
    e.header.push_back(out);
  }
  return e;
}

template <class T>
Encoded encode(const std::vector<T>& v) {
  return encode(v.data(), v.size() * sizeof(T));
}

// The six arrays of one cell's piece, in the order the XML names them.
constexpr const char* kPieceArrays[] = {"cell_id", "velocity", "J_s", "T_iso", "T1", "Points"};
constexpr int kPerPiece = 6;

void encode_piece(int c, const membrane::MembraneSnapshot& s, const MembraneFrame& f, Encoded* out) {
  const int nn = s.nodes_per_cell, ne = s.elements_per_cell;
  const Vec3* X = s.X.data() + static_cast<std::size_t>(c) * nn;
  const Vec3* v = s.v.data() + static_cast<std::size_t>(c) * nn;
  Vec3 m{};
  for (int i = 0; i < nn; ++i) m += X[i];
  m = (1.0 / nn) * m;  // the node mean picks the periodic image (x, z) shown
  const double sx = std::floor(m.x / f.nx) * f.nx, sz = std::floor(m.z / f.nz) * f.nz;
  std::vector<float> p(3 * nn), u(3 * nn), t(ne);
  for (int i = 0; i < nn; ++i) {
    p[3 * i] = static_cast<float>((X[i].x - sx) / f.a0);
    p[3 * i + 1] = static_cast<float>((X[i].y - 0.5 * f.ny) / f.a0);
    p[3 * i + 2] = static_cast<float>((X[i].z - sz) / f.a0);
    u[3 * i] = static_cast<float>(v[i].x / f.U_wall);
    u[3 * i + 1] = static_cast<float>(v[i].y / f.U_wall);
    u[3 * i + 2] = static_cast<float>(v[i].z / f.U_wall);
  }
  out[0] = encode(std::vector<std::int32_t>(nn, c));
  out[1] = encode(u);
  const std::vector<double>* cell_data[] = {&s.J_s, &s.T_iso, &s.T1};
  for (int k = 0; k < 3; ++k) {
    const double* d = cell_data[k]->data() + static_cast<std::size_t>(c) * ne;
    for (int e = 0; e < ne; ++e) t[e] = static_cast<float>(d[e]);
    out[2 + k] = encode(t);
  }
  out[5] = encode(p);
}

void array_tag(std::ostream& o, const char* type, const char* name, int components, std::uint64_t offset) {
  o << "<DataArray type=\"" << type << "\" Name=\"" << name << "\"";
  if (components > 1) o << " NumberOfComponents=\"" << components << "\"";
  o << " format=\"appended\" offset=\"" << offset << "\"/>\n";
}

}  // namespace

void write_membrane_vtp(const std::string& path, const std::vector<membrane::Tri>& triangles,
                        const membrane::MembraneSnapshot& s, const MembraneFrame& f) {
  const int nn = s.nodes_per_cell, ne = s.elements_per_cell, nc = s.num_cells();
  if (static_cast<int>(triangles.size()) != ne || s.v.size() != s.X.size() ||
      s.J_s.size() != static_cast<std::size_t>(nc) * ne || s.T_iso.size() != s.J_s.size() ||
      s.T1.size() != s.J_s.size())
    throw std::invalid_argument("write_membrane_vtp: the snapshot does not match the mesh");
  // The shared topology, then each piece's arrays: compressed in parallel (one piece per
  // iteration, each block by itself), so the bytes do not depend on the thread count.
  std::vector<std::int32_t> conn(3 * static_cast<std::size_t>(ne)), offsets(ne);
  for (int e = 0; e < ne; ++e) {
    for (int k = 0; k < 3; ++k) conn[3 * e + k] = triangles[e].v[k];
    offsets[e] = 3 * (e + 1);
  }
  const Encoded topo[2] = {encode(conn), encode(offsets)};
  std::vector<Encoded> pieces(static_cast<std::size_t>(nc) * kPerPiece);
  bool failed = false;  // no exception may leave the parallel loop
#pragma omp parallel for schedule(dynamic, 4)
  for (int c = 0; c < nc; ++c) {
    try {
      encode_piece(c, s, f, pieces.data() + static_cast<std::size_t>(c) * kPerPiece);
    } catch (...) {
#pragma omp atomic write
      failed = true;
    }
  }
  if (failed) throw std::runtime_error("cannot write " + path + ": compressing the membranes failed");

  std::ostringstream x;
  x << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\">\n<PolyData>\n";
  const std::uint64_t conn_at = 0, offsets_at = topo[0].bytes();
  std::uint64_t at = offsets_at + topo[1].bytes();
  for (int c = 0; c < nc; ++c) {
    std::uint64_t o[kPerPiece];
    for (int k = 0; k < kPerPiece; ++k) o[k] = at, at += pieces[static_cast<std::size_t>(c) * kPerPiece + k].bytes();
    x << "<Piece NumberOfPoints=\"" << nn << "\" NumberOfPolys=\"" << ne << "\">\n"
      << "<PointData Scalars=\"cell_id\" Vectors=\"velocity\">\n";
    array_tag(x, "Int32", kPieceArrays[0], 1, o[0]);
    array_tag(x, "Float32", kPieceArrays[1], 3, o[1]);
    x << "</PointData>\n<CellData Scalars=\"T_iso\">\n";
    for (int k = 2; k < 5; ++k) array_tag(x, "Float32", kPieceArrays[k], 1, o[k]);
    x << "</CellData>\n<Points>\n";
    array_tag(x, "Float32", kPieceArrays[5], 3, o[5]);
    x << "</Points>\n<Polys>\n";
    array_tag(x, "Int32", "connectivity", 1, conn_at);
    array_tag(x, "Int32", "offsets", 1, offsets_at);
    x << "</Polys>\n</Piece>\n";
  }
  x << "</PolyData>\n<AppendedData encoding=\"raw\">\n_";

  AtomicFile file(path);
  file.write(x.str());
  auto put = [&](const Encoded& e) {
    file.write(e.header.data(), e.header.size() * sizeof(std::uint64_t));
    file.write(e.data.data(), e.data.size());
  };
  for (const Encoded& e : topo) put(e);
  for (const Encoded& e : pieces) put(e);
  file.write("\n</AppendedData>\n</VTKFile>\n");
  file.commit();
}

// ---- reader of the format above (tests) ----------------------------------------------------

namespace {

std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto at = tag.find(key);
  if (at == std::string::npos) return {};
  const auto start = at + key.size();
  return tag.substr(start, tag.find('"', start) - start);
}

[[noreturn]] void bad(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": not a membrane .vtp of rbcrheo (" + what + ")");
}

// The uncompressed bytes of the array at offset (from the first byte after '_').
std::vector<unsigned char> decode(const std::string& file, std::size_t base, std::uint64_t offset,
                                  const std::string& path) {
  auto u64 = [&](std::size_t at) {
    if (at + 8 > file.size()) bad(path, "array header past the end");
    std::uint64_t v;
    std::memcpy(&v, file.data() + at, 8);
    return v;
  };
  std::size_t at = base + offset;
  const std::uint64_t blocks = u64(at), block = u64(at + 8), last = u64(at + 16);
  std::size_t data = at + 24 + 8 * blocks;
  std::vector<unsigned char> out;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t csize = u64(at + 24 + 8 * b);
    uLongf len = (b + 1 == blocks && last != 0) ? last : block;
    const std::size_t o = out.size();
    out.resize(o + len);
    if (data + csize > file.size() ||
        uncompress(out.data() + o, &len, reinterpret_cast<const Bytef*>(file.data() + data), csize) != Z_OK)
      bad(path, "a zlib block does not decompress");
    out.resize(o + len);
    data += csize;
  }
  return out;
}

template <class T>
void append(std::vector<T>& to, const std::vector<unsigned char>& bytes, std::size_t count, const std::string& path) {
  if (bytes.size() != count * sizeof(T)) bad(path, "an array has the wrong length");
  const std::size_t o = to.size();
  to.resize(o + count);
  std::memcpy(to.data() + o, bytes.data(), bytes.size());
}

}  // namespace

MembraneVtpData read_membrane_vtp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string mark = "<AppendedData encoding=\"raw\">\n_";
  const auto app = file.find(mark);
  if (app == std::string::npos) bad(path, "no raw AppendedData");
  const std::string head = file.substr(0, app);
  const std::size_t base = app + mark.size();
  const auto root = head.substr(head.find("<VTKFile"), head.find('>', head.find("<VTKFile")) - head.find("<VTKFile"));
  if (attribute(root, "type") != "PolyData" || attribute(root, "header_type") != "UInt64" ||
      attribute(root, "compressor") != "vtkZLibDataCompressor" || attribute(root, "byte_order") != "LittleEndian")
    bad(path, "VTKFile attributes");
  MembraneVtpData d;
  for (auto p = head.find("<Piece "); p != std::string::npos; p = head.find("<Piece ", p + 1)) {
    const std::string piece = head.substr(p, head.find("</Piece>", p) - p);
    const std::size_t np = std::stoul(attribute(piece.substr(0, piece.find('>')), "NumberOfPoints"));
    const std::size_t nt = std::stoul(attribute(piece.substr(0, piece.find('>')), "NumberOfPolys"));
    const auto first_point = static_cast<std::int32_t>(d.cell_id.size());
    const auto first_index = static_cast<std::int32_t>(d.connectivity.size());
    for (auto a = piece.find("<DataArray"); a != std::string::npos; a = piece.find("<DataArray", a + 1)) {
      const std::string tag = piece.substr(a, piece.find('>', a) - a);
      const std::string name = attribute(tag, "Name");
      const auto bytes = decode(file, base, std::stoull(attribute(tag, "offset")), path);
      if (name == "cell_id") append(d.cell_id, bytes, np, path);
      else if (name == "velocity") append(d.velocity, bytes, 3 * np, path);
      else if (name == "Points") append(d.points, bytes, 3 * np, path);
      else if (name == "J_s") append(d.J_s, bytes, nt, path);
      else if (name == "T_iso") append(d.T_iso, bytes, nt, path);
      else if (name == "T1") append(d.T1, bytes, nt, path);
      else if (name == "connectivity" || name == "offsets") {
        std::vector<std::int32_t> v;
        append(v, bytes, name == "offsets" ? nt : 3 * nt, path);
        auto& to = name == "offsets" ? d.offsets : d.connectivity;
        for (std::int32_t i : v) to.push_back(i + (name == "offsets" ? first_index : first_point));
      } else {
        bad(path, "unknown array " + name);
      }
    }
    ++d.pieces;
  }
  return d;
}

}  // namespace rbc::io
