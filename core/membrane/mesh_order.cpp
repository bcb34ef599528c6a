#include "core/membrane/mesh_order.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace rbc::membrane {

namespace {

// Spread the low 10 bits of v to every third bit (bit i -> bit 3i).
std::uint32_t spread_bits(std::uint32_t v) {
  v &= 0x3ffu;
  v = (v | (v << 16)) & 0x030000ffu;
  v = (v | (v << 8)) & 0x0300f00fu;
  v = (v | (v << 4)) & 0x030c30c3u;
  v = (v | (v << 2)) & 0x09249249u;
  return v;
}

struct MortonBox {
  Vec3 lo;
  double scale[3];
  std::uint32_t code(Vec3 p) const {
    auto q = [](double t) { return static_cast<std::uint32_t>(std::clamp(t, 0.0, 1023.0)); };
    return spread_bits(q((p.x - lo.x) * scale[0])) | (spread_bits(q((p.y - lo.y) * scale[1])) << 1) |
           (spread_bits(q((p.z - lo.z) * scale[2])) << 2);
  }
};

MortonBox box_of(const std::vector<Vec3>& x) {
  Vec3 lo = x.empty() ? Vec3{} : x[0], hi = lo;
  for (const Vec3& p : x) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  auto s = [](double a, double b) { return b > a ? 1023.0 / (b - a) : 0.0; };
  return {lo, {s(lo.x, hi.x), s(lo.y, hi.y), s(lo.z, hi.z)}};
}

std::vector<int> order_by(const std::vector<std::uint32_t>& key) {
  std::vector<int> p(key.size());
  std::iota(p.begin(), p.end(), 0);
  std::stable_sort(p.begin(), p.end(), [&key](int a, int b) { return key[a] < key[b]; });
  return p;
}

}  // namespace

TriMesh morton_ordered(const TriMesh& m) {
  const MortonBox box = box_of(m.x);
  std::vector<std::uint32_t> key(m.x.size());
  for (std::size_t i = 0; i < m.x.size(); ++i) key[i] = box.code(m.x[i]);
  const std::vector<int> node_order = order_by(key);  // new -> old
  std::vector<int> new_of(m.x.size());
  TriMesh out;
  out.x.resize(m.x.size());
  for (std::size_t n = 0; n < node_order.size(); ++n) {
    out.x[n] = m.x[node_order[n]];
    new_of[node_order[n]] = static_cast<int>(n);
  }
  key.resize(m.elements.size());
  for (std::size_t e = 0; e < m.elements.size(); ++e) {
    const Tri& t = m.elements[e];
    key[e] = box.code((1.0 / 3.0) * (m.x[t.v[0]] + m.x[t.v[1]] + m.x[t.v[2]]));
  }
  for (int e : order_by(key)) {
    const Tri& t = m.elements[e];
    out.elements.push_back(Tri{{new_of[t.v[0]], new_of[t.v[1]], new_of[t.v[2]]}});
  }
  return out;
}

}  // namespace rbc::membrane
