#include "core/cells/wall_layer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "core/cells/cross_section.hpp"
#include "core/io/binary_io.hpp"

namespace rbc::cells {

namespace {

// First row j whose plane Y_j = j + 1/2 lies strictly above y, clamped to [0, ny].
int first_row_above(double y, int ny) {
  const double j = std::floor(y - 0.5) + 1.0;
  return static_cast<int>(std::clamp(j, 0.0, static_cast<double>(ny)));
}

}  // namespace

std::vector<double> phi_profile(const std::vector<Vec3>& X, const std::vector<membrane::Tri>& tri, int n,
                                const Grid& g) {
  if (n <= 0 || X.size() % static_cast<std::size_t>(n) != 0)
    throw std::invalid_argument("phi_profile: node count is not a multiple of the nodes per cell");
  // A(Y_j) = -Σ_T (n_y dS)(T ∩ {y < Y_j}) (cross_section.hpp): triangles cut by the plane are
  // clipped; triangles wholly below add their whole projected area, kept as a running sum over
  // the rows the cell spans only (above its top the closed surface adds exactly zero). Each
  // cell's rows are summed on their own (in parallel), then added to the profile in cell order,
  // so the result does not depend on the thread count.
  const long cells = static_cast<long>(X.size() / n);
  std::vector<int> first(cells);
  std::vector<std::vector<double>> own(cells);  // A of cell c on rows first[c], first[c] + 1, ...
#pragma omp parallel for schedule(dynamic, 4)
  for (long c = 0; c < cells; ++c) {
    const Vec3* x = X.data() + static_cast<std::size_t>(c) * n;
    const Vec3 shift{x[0].x, 0.0, x[0].z};  // A is shift-invariant in x, z; keeps products small
    double cell_lo = x[0].y, cell_hi = x[0].y;
    for (int i = 1; i < n; ++i) cell_lo = std::min(cell_lo, x[i].y), cell_hi = std::max(cell_hi, x[i].y);
    const int r0 = first_row_above(cell_lo, g.ny), r1 = first_row_above(cell_hi, g.ny);
    std::vector<double> area(r1 - r0, 0.0), whole(r1 - r0 + 1, 0.0);
    for (const auto& t : tri) {
      const Vec3 a = x[t.v[0]] - shift, b = x[t.v[1]] - shift, d = x[t.v[2]] - shift;
      const double lo = std::min({a.y, b.y, d.y}), hi = std::max({a.y, b.y, d.y});
      const int j_cut = first_row_above(lo, g.ny), j_whole = first_row_above(hi, g.ny);
      for (int j = j_cut; j < j_whole; ++j) area[j - r0] -= clipped_projected_area(a, b, d, j + 0.5);
      whole[j_whole - r0] += clipped_projected_area(a, b, d, std::numeric_limits<double>::infinity());
    }
    double below = 0.0;
    for (int j = r0; j < r1; ++j) {
      below += whole[j - r0];
      area[j - r0] -= below;
    }
    first[c] = r0;
    own[c] = std::move(area);
  }
  std::vector<double> area(g.ny, 0.0);
  for (long c = 0; c < cells; ++c)
    for (std::size_t k = 0; k < own[c].size(); ++k) area[first[c] + k] += own[c][k];
  const double plane = static_cast<double>(g.nx) * g.nz;
  std::vector<double> phi(g.ny);
  for (int j = 0; j < g.ny; ++j) phi[j] = area[j] / plane;
  return phi;
}

DepletedLayer depleted_layer(const std::vector<Vec3>& X, const Grid& g, double a0, int bins_x, int bins_z) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> lo(static_cast<std::size_t>(bins_x) * bins_z, inf), hi(lo.size(), -inf);
  for (const Vec3& p : X) {
    const double xw = p.x - g.nx * std::floor(p.x / g.nx), zw = p.z - g.nz * std::floor(p.z / g.nz);
    const int bx = std::min(bins_x - 1, static_cast<int>(xw * bins_x / g.nx));
    const int bz = std::min(bins_z - 1, static_cast<int>(zw * bins_z / g.nz));
    const std::size_t b = static_cast<std::size_t>(bx) + static_cast<std::size_t>(bins_x) * bz;
    lo[b] = std::min(lo[b], p.y);
    hi[b] = std::max(hi[b], p.y);
  }
  DepletedLayer d{0.0, 0.0, 0, 0};
  for (std::size_t b = 0; b < lo.size(); ++b) {
    if (!(lo[b] <= hi[b])) continue;  // no node in this bin
    d.bottom += lo[b] / a0;           // bottom wall at Y = 0
    d.top += (g.ny - hi[b]) / a0;     // top wall at Y = ny
    ++d.bins_bottom;
    ++d.bins_top;
  }
  if (d.bins_bottom > 0) d.bottom /= d.bins_bottom;
  if (d.bins_top > 0) d.top /= d.bins_top;
  return d;
}

WallLayer::WallLayer(const Grid& g, double a0, double Lx, double Lz, std::vector<membrane::Tri> tri,
                     int nodes_per_cell)
    : g_(g),
      a0_(a0),
      bins_x_(std::max(1, static_cast<int>(std::lround(Lx)))),
      bins_z_(std::max(1, static_cast<int>(std::lround(Lz)))),
      n_(nodes_per_cell),
      tri_(std::move(tri)),
      sum_(g.ny, 0.0),
      sum2_(g.ny, 0.0) {}

void WallLayer::add_sample(const std::vector<Vec3>& X) {
  const auto phi = phi_profile(X, tri_, n_, g_);
  for (int j = 0; j < g_.ny; ++j) {
    sum_[j] += phi[j];
    sum2_[j] += phi[j] * phi[j];
  }
  const DepletedLayer d = depleted_layer(X, g_, a0_, bins_x_, bins_z_);
  sum_bottom_ += d.bottom;
  sum_top_ += d.top;
  const double m = 0.5 * (d.bottom + d.top);
  sum_cdpl2_ += m * m;
  ++samples_;
}

void WallLayer::save(std::ostream& out) const {
  io::write_pod(out, samples_);
  io::write_vector(out, sum_);
  io::write_vector(out, sum2_);
  for (double v : {sum_bottom_, sum_top_, sum_cdpl2_}) io::write_pod(out, v);
}

void WallLayer::restore(std::istream& in) {
  samples_ = io::read_pod<int>(in, "wall layer samples");
  sum_ = io::read_vector<double>(in, "wall layer phi sums");
  sum2_ = io::read_vector<double>(in, "wall layer phi squares");
  if (sum_.size() != static_cast<std::size_t>(g_.ny) || sum2_.size() != sum_.size())
    throw std::runtime_error("checkpoint: wall layer rows do not match the lattice");
  sum_bottom_ = io::read_pod<double>(in, "wall layer sums");
  sum_top_ = io::read_pod<double>(in, "wall layer sums");
  sum_cdpl2_ = io::read_pod<double>(in, "wall layer sums");
}

std::vector<double> WallLayer::y_a0() const {
  std::vector<double> y(g_.ny);
  for (int j = 0; j < g_.ny; ++j) y[j] = g_.y_of(j) / a0_;
  return y;
}

std::vector<double> WallLayer::phi_mean() const {
  std::vector<double> m(g_.ny, 0.0);
  if (samples_)
    for (int j = 0; j < g_.ny; ++j) m[j] = sum_[j] / samples_;
  return m;
}

namespace {
double std_of(double sum, double sum2, int n) {
  if (n < 2) return 0.0;
  const double mean = sum / n;
  return std::sqrt(std::max(0.0, (sum2 - n * mean * mean) / (n - 1)));
}
}  // namespace

std::vector<double> WallLayer::phi_std() const {
  std::vector<double> s(g_.ny, 0.0);
  for (int j = 0; j < g_.ny; ++j) s[j] = std_of(sum_[j], sum2_[j], samples_);
  return s;
}

double WallLayer::volume_fraction() const {
  double s = 0.0;
  for (double p : phi_mean()) s += p;
  return s / g_.ny;
}

double WallLayer::cdpl_std() const { return std_of(0.5 * (sum_bottom_ + sum_top_), sum_cdpl2_, samples_); }

double WallLayer::dy_max() const {
  const auto m = phi_mean();
  const int half = g_.ny / 2;
  int jb = 0, jt = g_.ny - 1;
  for (int j = 0; j < half; ++j)
    if (m[j] > m[jb]) jb = j;
  for (int j = g_.ny - 1; j >= g_.ny - half; --j)
    if (m[j] > m[jt]) jt = j;
  return 0.5 * ((jb + 0.5) + (g_.ny - (jt + 0.5))) / a0_;
}

}  // namespace rbc::cells
