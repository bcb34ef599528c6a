// CUDA interior indicator: the loops of reference/interior_indicator.cpp (gpu/gpu_indicator.hpp).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/cells/column_crossing.hpp"
#include "core/cells/column_fill.hpp"
#include "core/cells/viscosity_contrast.hpp"
#include "gpu/cuda_check.hpp"
#include "gpu/device_buffer.hpp"
#include "gpu/gpu_indicator.hpp"

namespace rbc::gpu {

namespace {

using membrane::Tri;

constexpr int kBlock = 256;
constexpr int kTile = 256;  // triangles per shared-memory tile

// A cell's node box, as InteriorIndicator::add_cell: columns [cx0, cx1] x [cz0, cz1] (unwrapped
// column indices), rows [y0, y1]; empty if no column centre or row lies inside.
struct CellBox {
  int cx0, cx1, cz0, cz1, y0, y1;
  RBC_HD_INLINE int ncx() const { return cx1 - cx0 + 1; }
  RBC_HD_INLINE int ncz() const { return cz1 - cz0 + 1; }
  RBC_HD_INLINE bool empty() const { return ncx() <= 0 || ncz() <= 0 || y1 < y0; }
  RBC_HD_INLINE long long nodes() const { return empty() ? 0 : static_cast<long long>(ncx()) * ncz() * (y1 - y0 + 1); }
};

using cells::first_column;
using cells::last_column;
using cells::max_of;
using cells::min_of;
using cells::wrap_index;

RBC_HD_INLINE std::size_t box_node(const CellBox& b, long long k, const Grid& g) {
  const int ncx = b.ncx(), ncz = b.ncz();
  const int col = static_cast<int>(k % (static_cast<long long>(ncx) * ncz));
  const int y = b.y0 + static_cast<int>(k / (static_cast<long long>(ncx) * ncz));
  return g.index(wrap_index(b.cx0 + col % ncx, g.nx), y, wrap_index(b.cz0 + col / ncx, g.nz));
}

// Per-cell bounding box of the nodes (minimum and maximum are exact in any order).
__global__ void cell_bounds(const Vec3* __restrict__ X, int nn, double* __restrict__ out) {
  __shared__ double s[6][kBlock];
  const Vec3* x = X + static_cast<std::size_t>(blockIdx.x) * nn;
  Vec3 lo = x[0], hi = x[0];
  for (int i = threadIdx.x; i < nn; i += blockDim.x) {
    lo = {min_of(lo.x, x[i].x), min_of(lo.y, x[i].y), min_of(lo.z, x[i].z)};
    hi = {max_of(hi.x, x[i].x), max_of(hi.y, x[i].y), max_of(hi.z, x[i].z)};
  }
  const double v[6] = {lo.x, lo.y, lo.z, hi.x, hi.y, hi.z};
  for (int a = 0; a < 6; ++a) s[a][threadIdx.x] = v[a];
  __syncthreads();
  for (int h = kBlock / 2; h > 0; h /= 2) {
    if (threadIdx.x < h)
      for (int a = 0; a < 6; ++a)
        s[a][threadIdx.x] = a < 3 ? min_of(s[a][threadIdx.x], s[a][threadIdx.x + h])
                                  : max_of(s[a][threadIdx.x], s[a][threadIdx.x + h]);
    __syncthreads();
  }
  if (threadIdx.x < 6) out[6 * blockIdx.x + threadIdx.x] = s[threadIdx.x][0];
}

// I = 0 and tau = relaxation_time(tau0, lambda, 0) on each box (one block per cell).
__global__ void clear_boxes(const CellBox* __restrict__ boxes, Grid g, double tau_out, double* __restrict__ I,
                            double* __restrict__ tau) {
  const CellBox b = boxes[blockIdx.x];
  const long long n = b.nodes();
  for (long long k = threadIdx.x; k < n; k += blockDim.x) {
    const std::size_t i = box_node(b, k, g);
    I[i] = 0.0;
    tau[i] = tau_out;
  }
}

// tau = relaxation_time(tau0, lambda, I) on each box (one block per cell).
__global__ void tau_boxes(const CellBox* __restrict__ boxes, Grid g, double tau0, double lambda,
                          const double* __restrict__ I, double* __restrict__ tau) {
  const CellBox b = boxes[blockIdx.x];
  const long long n = b.nodes();
  for (long long k = threadIdx.x; k < n; k += blockDim.x) {
    const std::size_t i = box_node(b, k, g);
    tau[i] = cells::relaxation_time(tau0, lambda, I[i]);
  }
}

// Column range of every (cell, triangle), clamped to the cell's box (add_cell's binning).
__global__ void triangle_ranges(const Vec3* __restrict__ X, const Tri* __restrict__ tri, int nn, int ne, int nc,
                                const CellBox* __restrict__ boxes, int4* __restrict__ range) {
  const long long g = blockIdx.x * static_cast<long long>(blockDim.x) + threadIdx.x;
  if (g >= static_cast<long long>(nc) * ne) return;
  const int c = static_cast<int>(g / ne);
  const Tri t = tri[g % ne];
  const Vec3* x = X + static_cast<std::size_t>(c) * nn;
  const Vec3 a = x[t.v[0]], b = x[t.v[1]], d = x[t.v[2]];
  const CellBox bx = boxes[c];
  range[g] = make_int4(max(bx.cx0, first_column(min_of(min_of(a.x, b.x), d.x))),
                       min(bx.cx1, last_column(max_of(max_of(a.x, b.x), d.x))),
                       max(bx.cz0, first_column(min_of(min_of(a.z, b.z), d.z))),
                       min(bx.cz1, last_column(max_of(max_of(a.z, b.z), d.z))));
}

// One thread per column of the cells order[first .. first + gridDim.y): crossings, sort, walk.
__global__ void __launch_bounds__(kBlock)
    column_walk(const Vec3* __restrict__ X, const Tri* __restrict__ tri, int nn, int ne, const CellBox* __restrict__ boxes,
                const int4* __restrict__ range, const int* __restrict__ order, int first, Grid g,
                double* __restrict__ I, int* __restrict__ overflow) {
  __shared__ int4 r_s[kTile];
  const int c = order[first + blockIdx.y];
  const CellBox b = boxes[c];
  const int k = blockIdx.x * blockDim.x + threadIdx.x;
  const bool active = !b.empty() && k < b.ncx() * b.ncz();
  const int ix = b.cx0 + (active ? k % b.ncx() : 0), iz = b.cz0 + (active ? k / b.ncx() : 0);
  const double px = ix + 0.5, pz = iz + 0.5;
  const Vec3* x = X + static_cast<std::size_t>(c) * nn;
  double cy[GpuInteriorIndicator::kMaxCrossings];
  int cs[GpuInteriorIndicator::kMaxCrossings];
  int n = 0;
  bool over = false;
  for (int t0 = 0; t0 < ne; t0 += kTile) {
    __syncthreads();
    if (t0 + threadIdx.x < ne) r_s[threadIdx.x] = range[static_cast<std::size_t>(c) * ne + t0 + threadIdx.x];
    __syncthreads();
    if (!active) continue;
    const int tn = min(kTile, ne - t0);
    for (int j = 0; j < tn; ++j) {
      const int4 r = r_s[j];
      if (ix < r.x || ix > r.y || iz < r.z || iz > r.w) continue;
      const Tri t = tri[t0 + j];
      const cells::ColumnCrossing h =
          cells::column_crossing(x[t.v[0]], t.v[0], x[t.v[1]], t.v[1], x[t.v[2]], t.v[2], px, pz);
      if (h.sign == 0) continue;
      if (n == GpuInteriorIndicator::kMaxCrossings) {
        over = true;
        continue;
      }
      cy[n] = h.y, cs[n] = h.sign, ++n;
    }
  }
  if (!active || n == 0) return;
  if (over) {
    atomicExch(overflow, 1);
    return;
  }
  // Sort by (y, sign), the order of std::sort on std::pair<double, int>.
  for (int a = 1; a < n; ++a) {
    const double y = cy[a];
    const int s = cs[a];
    int m = a - 1;
    while (m >= 0 && (y < cy[m] || (!(cy[m] < y) && s < cs[m]))) {
      cy[m + 1] = cy[m], cs[m + 1] = cs[m];
      --m;
    }
    cy[m + 1] = y, cs[m + 1] = s;
  }
  const int wx = wrap_index(ix, g.nx), wz = wrap_index(iz, g.nz);
  cells::fill_column(
      n, [&](int m) { return cy[m]; }, [&](int m) { return cs[m]; }, g.ny,
      [&](int y) -> double& { return I[g.index(wx, y, wz)]; });
}

// Do the node sets of two boxes intersect (columns periodic, rows not)?
bool periodic_overlap(int a0, int a1, int b0, int b1, int n) {
  const int la = a1 - a0 + 1, lb = b1 - b0 + 1, d = wrap_index(b0 - a0, n);
  return d <= la - 1 || d + lb - 1 >= n;
}
bool boxes_overlap(const CellBox& a, const CellBox& b, const Grid& g) {
  return !a.empty() && !b.empty() && a.y0 <= b.y1 && b.y0 <= a.y1 && periodic_overlap(a.cx0, a.cx1, b.cx0, b.cx1, g.nx) &&
         periodic_overlap(a.cz0, a.cz1, b.cz0, b.cz1, g.nz);
}

}  // namespace

struct GpuInteriorIndicator::Impl {
  Grid g;
  int nn, ne;
  DeviceBuffer<Tri> tri;
  DeviceBuffer<double> I, raw;
  DeviceBuffer<CellBox> boxes, prev_boxes;
  DeviceBuffer<int4> range;
  DeviceBuffer<int> order, overflow;
  int prev_cells = 0;
  DeviceBuffer<Vec3> h_X;  // host-wrapper staging
  DeviceBuffer<double> h_tau;
};

GpuInteriorIndicator::GpuInteriorIndicator(const Grid& g, const membrane::TriMesh& mesh) : d_(std::make_unique<Impl>()) {
  d_->g = g;
  d_->nn = mesh.num_nodes();
  d_->ne = mesh.num_elements();
  d_->tri.upload(mesh.elements);
  d_->I.resize(g.nodes());
  RBC_CUDA_CHECK(cudaMemset(d_->I.data(), 0, g.nodes() * sizeof(double)));
  d_->overflow.upload(std::vector<int>{0});
}
GpuInteriorIndicator::~GpuInteriorIndicator() = default;

const double* GpuInteriorIndicator::d_field() const { return d_->I.data(); }

void GpuInteriorIndicator::update(const Vec3* d_X, int nc, double tau0, double lambda, double* d_tau) {
  Impl& s = *d_;
  const Grid& g = s.g;
  if (nc <= 0) return;
  // 1. boxes
  s.raw.resize(6 * static_cast<std::size_t>(nc));
  cell_bounds<<<nc, kBlock>>>(d_X, s.nn, s.raw.data());
  RBC_CUDA_CHECK_LAUNCH();
  std::vector<double> raw;
  s.raw.download(raw);
  std::vector<CellBox> box(nc);
  for (int c = 0; c < nc; ++c) {
    const double* r = &raw[6 * static_cast<std::size_t>(c)];
    CellBox& b = box[c];
    b.cx0 = first_column(r[0]), b.cx1 = last_column(r[3]);
    b.cz0 = first_column(r[2]), b.cz1 = last_column(r[5]);
    if (b.ncx() > g.nx || b.ncz() > g.nz)
      throw std::domain_error("interior indicator: a cell spans more than the periodic box in x or z (its membrane has diverged)");
    b.y0 = std::max(0, static_cast<int>(std::floor(r[1])));
    b.y1 = std::min(g.ny - 1, static_cast<int>(std::ceil(r[4])) - 1);
  }
  // Batches: a cell runs after every earlier cell whose box shares a node with its own.
  std::vector<int> batch(nc, 0);
  int nb = 0;
  for (int c = 0; c < nc; ++c) {
    for (int p = 0; p < c; ++p)
      if (batch[p] >= batch[c] && boxes_overlap(box[c], box[p], g)) batch[c] = batch[p] + 1;
    nb = std::max(nb, batch[c] + 1);
  }
  std::vector<int> order, first(nb + 1, 0);
  for (int b = 0; b < nb; ++b) {
    first[b] = static_cast<int>(order.size());
    for (int c = 0; c < nc; ++c)
      if (batch[c] == b) order.push_back(c);
  }
  first[nb] = nc;
  // 2. clear the previous boxes
  if (s.prev_cells > 0) {
    clear_boxes<<<s.prev_cells, kBlock>>>(s.prev_boxes.data(), g, cells::relaxation_time(tau0, lambda, 0.0), s.I.data(),
                                          d_tau);
    RBC_CUDA_CHECK_LAUNCH();
  }
  s.boxes.upload(box);
  s.order.upload(order);
  // 3. triangle ranges, 4. column walks batch by batch
  s.range.resize(static_cast<std::size_t>(nc) * s.ne);
  const long long items = static_cast<long long>(nc) * s.ne;
  triangle_ranges<<<static_cast<unsigned>((items + kBlock - 1) / kBlock), kBlock>>>(d_X, s.tri.data(), s.nn, s.ne, nc,
                                                                                  s.boxes.data(), s.range.data());
  RBC_CUDA_CHECK_LAUNCH();
  int max_cols = 1;
  for (const CellBox& b : box)
    if (!b.empty()) max_cols = std::max(max_cols, b.ncx() * b.ncz());
  for (int b = 0; b < nb; ++b) {
    const dim3 grid((max_cols + kBlock - 1) / kBlock, first[b + 1] - first[b]);
    column_walk<<<grid, kBlock>>>(d_X, s.tri.data(), s.nn, s.ne, s.boxes.data(), s.range.data(), s.order.data(),
                                  first[b], g, s.I.data(), s.overflow.data());
    RBC_CUDA_CHECK_LAUNCH();
  }
  // 5. tau on the new boxes
  tau_boxes<<<nc, kBlock>>>(s.boxes.data(), g, tau0, lambda, s.I.data(), d_tau);
  RBC_CUDA_CHECK_LAUNCH();
  std::swap(s.prev_boxes, s.boxes);
  s.prev_cells = nc;
  int over = 0;
  RBC_CUDA_CHECK(cudaMemcpy(&over, s.overflow.data(), sizeof(int), cudaMemcpyDeviceToHost));
  if (over) throw std::runtime_error("gpu interior indicator: a column crosses a cell more than 64 times");
}

void GpuInteriorIndicator::update(const std::vector<Vec3>& X, double tau0, double lambda, std::vector<double>& tau) {
  if (X.size() % d_->nn != 0) throw std::invalid_argument("interior indicator: x.size() is not a multiple of the nodes");
  if (tau.size() != d_->g.nodes()) throw std::invalid_argument("gpu interior indicator: tau has the wrong size");
  d_->h_X.upload(X);
  d_->h_tau.upload(tau);
  update(d_->h_X.data(), static_cast<int>(X.size() / d_->nn), tau0, lambda, d_->h_tau.data());
  d_->h_tau.download(tau);
}

std::vector<double> GpuInteriorIndicator::field() const {
  std::vector<double> I;
  d_->I.download(I);
  return I;
}

}  // namespace rbc::gpu
