// The logic of the node update by tiles (core/ibm/velocity_box.hpp, used by
// gpu/gpu_tiled_node_update.cu) run on the host: every bin has exactly one owning tile, and
// interpolating from a tile's velocity box (falling back to the field outside it) gives the
// field's interpolation bit for bit; an owned marker displaced by less than one lattice spacing
// (an RK4 stage at |u| dt < 1) never leaves the box. Grids with partial tiles, axes shorter than
// the box (13 nodes: the box wraps onto itself) and markers at and beyond both walls.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "core/ibm/interpolate_velocity.hpp"
#include "core/ibm/marker_bins.hpp"
#include "core/ibm/velocity_box.hpp"

using namespace rbc;
using namespace rbc::ibm;

namespace {

const Grid kGrids[] = {{17, 11, 13}, {5, 7, 3}, {33, 9, 6}, {4, 4, 4}, {20, 19, 23},
                       {2, 5, 1},    {1, 6, 2}, {12, 17, 12}, {30, 26, 14}};

// The tile owning bin (fx, fy, fz), found through own_segment.
std::vector<int> owners(const Grid& g) {
  const TileGrid t = tile_grid(g);
  std::vector<int> owner(bin_count(g), -1);
  for (int tile = 0; tile < t.count(); ++tile) {
    const TileBox b = tile_box(t, g, tile);
    for (int s = 0; s < own_segments(b); ++s) {
      std::size_t fb, lb;
      own_segment(b, g, s, fb, lb);
      for (std::size_t k = fb; k <= lb; ++k) {
        EXPECT_EQ(owner[k], -1) << "bin " << k << " owned twice";
        owner[k] = tile;
      }
    }
  }
  return owner;
}

// Counts reads from the box and from the field.
struct CountingBox {
  BoxVelocity at;
  int* fallback;
  Vec3 operator()(int x, int y, int z) const {
    const int lx = box_offset(x, at.x0, at.g.nx), ly = y - at.y0, lz = box_offset(z, at.z0, at.g.nz);
    if (!(lx < kBoxEdge && ly >= 0 && ly < kBoxEdge && lz < kBoxEdge)) ++*fallback;
    return at(x, y, z);
  }
};

}  // namespace

TEST(VelocityBox, EveryBinHasExactlyOneOwner) {
  for (const Grid& g : kGrids) {
    const std::vector<int> owner = owners(g);
    for (std::size_t k = 0; k < owner.size(); ++k) ASSERT_GE(owner[k], 0) << "bin " << k << " has no owner";
    EXPECT_LE(own_segments(tile_box(tile_grid(g), g, 0)), (kTileEdge - kBinRowLow) * kTileEdge);
  }
}

TEST(VelocityBox, BoxInterpolationEqualsFieldInterpolationBitForBit) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> U(0, 1);
  long long inside = 0, moved_out = 0;
  for (const Grid& g : kGrids) {
    std::vector<Vec3> u(g.nodes());
    for (Vec3& v : u) v = {U(rng) - 0.5, U(rng) - 0.5, U(rng) - 0.5};
    const std::vector<int> owner = owners(g);
    const TileGrid t = tile_grid(g);
    for (int m = 0; m < 400; ++m) {
      const double nx = g.nx, ny = g.ny, nz = g.nz;
      const double y = m % 3 == 0 ? -1 + 2.5 * U(rng) : (m % 3 == 1 ? ny + 1 - 2.5 * U(rng) : ny * U(rng));
      const Vec3 X{(3 * U(rng) - 1) * nx, y, (3 * U(rng) - 1) * nz};
      const int tile = owner[stencil_bin(marker_stencil(X), g)];
      const TileBox b = tile_box(t, g, tile);
      std::vector<Vec3> box(kBoxNodes, Vec3{1e300, 1e300, 1e300});  // unloaded cells poison the sum
      for (int l = 0; l < kBoxNodes; ++l) {
        bool y_in;
        const std::size_t n = box_node(b, g, l, &y_in);
        if (y_in) box[l] = u[n];
      }
      const BoxVelocity bv = box_velocity(box.data(), u.data(), g, b);
      for (const double step : {0.0, 0.99, 2.5}) {  // an RK4 stage's displacement, in lattice spacings
        const Vec3 d{step * (U(rng) - 0.5) * 2 / std::sqrt(3.0), step * (U(rng) - 0.5) * 2 / std::sqrt(3.0),
                     step * (U(rng) - 0.5) * 2 / std::sqrt(3.0)};
        const Vec3 Xs = X + d;
        int fallback = 0;
        const Vec3 vb = interpolate_velocity_at(CountingBox{bv, &fallback}, g, 0.3, -0.2, Xs);
        const Vec3 vf = interpolate_velocity_at(PackedVelocity{u.data(), g}, g, 0.3, -0.2, Xs);
        ASSERT_EQ(0, std::memcmp(&vb, &vf, sizeof(Vec3)))
            << g.nx << "x" << g.ny << "x" << g.nz << ", X " << Xs.x << " " << Xs.y << " " << Xs.z;
        if (step < 1.0) {
          EXPECT_EQ(fallback, 0) << "a stage within one spacing left the box";
          inside += 64;
        } else {
          moved_out += fallback;
        }
      }
    }
  }
  EXPECT_GT(moved_out, 0) << "the fallback to the field must be exercised";
  std::printf("[box] %lld reads inside the box for |dX| < 1; %lld fallback reads at |dX| = 2.5\n", inside, moved_out);
}
