// Icosahedral subdivision: start from the regular icosahedron, split every triangle into
// four through its edge midpoints, project the midpoints onto the sphere; repeat L times.
#include "core/membrane/icosphere.hpp"
#include "core/membrane/mesh_order.hpp"

#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "core/input_error.hpp"

namespace rbc::membrane {

namespace {

Vec3 unit(Vec3 a) { return (1.0 / norm(a)) * a; }

TriMesh icosahedron() {
  const double p = 0.5 * (1.0 + std::sqrt(5.0));  // golden ratio
  TriMesh m;
  const double v[12][3] = {{-1, p, 0}, {1, p, 0},  {-1, -p, 0}, {1, -p, 0},
                           {0, -1, p}, {0, 1, p},  {0, -1, -p}, {0, 1, -p},
                           {p, 0, -1}, {p, 0, 1},  {-p, 0, -1}, {-p, 0, 1}};
  for (const auto& a : v) m.x.push_back(unit({a[0], a[1], a[2]}));
  const int f[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                        {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                        {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                        {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (const auto& t : f) m.elements.push_back({{t[0], t[1], t[2]}});
  return m;
}

TriMesh subdivide(const TriMesh& in) {
  TriMesh out;
  out.x = in.x;
  std::map<std::pair<int, int>, int> midpoint;  // edge (lo, hi) -> new node
  auto mid = [&](int a, int b) {
    const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
    auto it = midpoint.find(key);
    if (it != midpoint.end()) return it->second;
    out.x.push_back(unit(0.5 * (in.x[a] + in.x[b])));
    const int id = static_cast<int>(out.x.size()) - 1;
    midpoint.emplace(key, id);
    return id;
  };
  for (const Tri& t : in.elements) {
    const int a = t.v[0], b = t.v[1], c = t.v[2];
    const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
    out.elements.push_back({{a, ab, ca}});
    out.elements.push_back({{b, bc, ab}});
    out.elements.push_back({{c, ca, bc}});
    out.elements.push_back({{ab, bc, ca}});
  }
  return out;
}

}  // namespace

TriMesh make_icosphere(int level, double radius) {
  if (level < 0 || level > kMaxIcosphereLevel)
    throw InputError("--level: value " + std::to_string(level) + " is out of range; allowed 0.." +
                     std::to_string(kMaxIcosphereLevel));
  TriMesh m = icosahedron();
  for (int l = 0; l < level; ++l) m = subdivide(m);
  for (Vec3& x : m.x) x = radius * x;
  return morton_ordered(m);  // spatially coherent numbering (mesh_order.hpp)
}

}  // namespace rbc::membrane
