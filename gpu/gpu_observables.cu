// CUDA cell observables: the loops of reference/cell_observables.cpp over device buffers. The
// formulas are core/cells/*.hpp and core/membrane/*.hpp, called unchanged; only the loops differ:
//  - per (cell, node): nodal area and normal, one accumulator fed in the CSR incidence order. The
//    reference stores the element area vectors first; here each is recomputed at each incidence
//    (same function, same inputs: same bits), which needs no per-element scratch;
//  - per (cell, element): element areas;
//  - per-cell sums (centroid, stresslet, volume moments, tension sums): one block per cell, in
//    the lane order of core/lane_sum.hpp that the reference uses too (gpu/block_lane_sum.cuh;
//    no atomics).
// Only the per-cell results are downloaded; the O(ncells) tail (equivalent ellipsoid, particle
// stress, means over the cells) is the reference's own host code.
#include <stdexcept>
#include <string>
#include <utility>

#include "core/cells/inertia.hpp"
#include "core/cells/observable_sums.hpp"
#include "core/cells/stresslet.hpp"
#include "core/membrane/volume_constraint.hpp"
#include "gpu/block_lane_sum.cuh"
#include "gpu/device_buffer.hpp"
#include "gpu/gpu_lbm_solver.hpp"
#include "gpu/gpu_observables.hpp"
#include "gpu/node_area_normal.cuh"

namespace rbc::gpu {

namespace detail {

// Per-cell results, written by thread 0 of the cell's block (only the requested parts are set).
struct ObservableCellSums {
  Vec3 origin;               // node mean (reference::cell_centroid)
  cells::Sym3 S;             // stresslet
  cells::VolumeMoments m;    // volume moments about origin
  double T1 = 0, T_iso = 0;  // area-weighted mean tensions
};

}  // namespace detail

namespace {

using cells::Sym3;
using cells::VolumeMoments;
using detail::ObservableCellSums;
using membrane::Tri;

constexpr int kBlock = 256;
constexpr int kTermDoubles = sizeof(VolumeMoments) / sizeof(double);  // the largest term
static_assert(sizeof(VolumeMoments) % sizeof(double) == 0 && sizeof(Sym3) <= sizeof(VolumeMoments) &&
                  3 <= kTermDoubles,
              "shared term buffer");
static_assert(kBlock == kSumLanes, "one lane of core/lane_sum.hpp per thread");

// Shared reference mesh on the device (plain pointers: passed by value to the kernels).
struct MeshView {
  int nn, ne;
  const Tri* tri;      // ne triangles
  const int* ie_off;   // node -> 3 e + corner (CSR, ref.topology.node_elements)
  const int* ie_ent;
};

// What cell_sums_kernel computes. A null pointer skips that part.
struct CellInputs {
  const Vec3* x;  // positions; needed by every part except tensions with given areas
  const Vec3* y;  // where the load acts, if not at x (the coupling points; reference cell_stresslets' y)
  // stresslet: q per node, or the nodal force F with q = (1 / A_i) F (summarize_cells)
  const Vec3* q;
  bool q_is_force;
  const Vec3* v;
  double mu0, lambda;
  bool moments;  // volume moments about the centroid
  // mean tensions: T1 and b = T2 (T_iso = (T1 + T2)/2) or b = T_iso; element areas given or
  // (area == nullptr) computed from x
  const double* T1;
  const double* b;
  bool b_is_T_iso;
  const double* area;
};

unsigned grid_of(long long n) { return static_cast<unsigned>((n + kBlock - 1) / kBlock); }

// reference nodal_area_normal for node i of the cell with nodes xc (gpu/node_area_normal.cuh).
__device__ cells::NodalAreaNormal node_area_normal(const MeshView& m, const Vec3* xc, int i) {
  return gpu::node_area_normal(NodeIncidence{m.tri, m.ie_off, m.ie_ent}, xc, i);
}

// ---- per-item passes ---------------------------------------------------------------------------

__global__ void __launch_bounds__(kBlock) area_normal_pass(MeshView m, const Vec3* __restrict__ x, long long total,
                                                           double* __restrict__ area, Vec3* __restrict__ normal) {
  const long long g = blockIdx.x * static_cast<long long>(blockDim.x) + threadIdx.x;
  if (g >= total) return;
  const long long c = g / m.nn;
  const int i = static_cast<int>(g % m.nn);
  const cells::NodalAreaNormal an = node_area_normal(m, x + c * m.nn, i);
  area[g] = an.area();
  normal[g] = an.normal();
}

// reference element_areas.
__global__ void __launch_bounds__(kBlock) element_area_pass(MeshView m, const Vec3* __restrict__ x, long long total,
                                                            double* __restrict__ area) {
  const long long g = blockIdx.x * static_cast<long long>(blockDim.x) + threadIdx.x;
  if (g >= total) return;
  const long long c = g / m.ne;
  const Tri t = m.tri[g % m.ne];
  const Vec3* xc = x + c * m.nn;
  area[g] = membrane::element_area(xc[t.v[0]], xc[t.v[1]], xc[t.v[2]]);
}

// ---- per-cell fixed-order sums (one block of kBlock threads per cell) ----------------------------

__global__ void __launch_bounds__(kBlock) cell_sums_kernel(MeshView m, CellInputs in,
                                                           ObservableCellSums* __restrict__ out) {
  __shared__ double buf[kBlock * kTermDoubles];  // the lane partials of one sum
  const long long c = blockIdx.x;
  const int tid = threadIdx.x;
  const Vec3* xc = in.x ? in.x + c * m.nn : nullptr;
  ObservableCellSums r;  // meaningful in thread 0

  // reference cell_centroid (stresslet x_c, shape origin), in every thread.
  if (xc)  // the lane order of core/lane_sum.hpp, as membrane::cell_centroid
    r.origin = (1.0 / m.nn) * block_lane_sum<Vec3>(m.nn, [xc](int i) { return xc[i]; }, reinterpret_cast<Vec3*>(buf));
  const Vec3 o = r.origin;

  // reference cell_stresslets (summarize_cells: q = (1 / A_i) F_i first): S = sum_i.
  if (in.q)
    r.S = block_lane_sum<Sym3>(m.nn, [&](int i) {
      const long long g = c * m.nn + i;
      const cells::NodalAreaNormal an = node_area_normal(m, xc, i);
      const double A = an.area();
      const Vec3 q = in.q_is_force ? (1.0 / A) * in.q[g] : in.q[g];
      const Vec3 at = in.y ? in.y[g] : xc[i];
      return cells::stresslet_integrand(at - o, q, in.v[g], an.normal(), A, in.mu0, in.lambda);
    }, reinterpret_cast<Sym3*>(buf));

  // reference cell_volume_moments(mesh, x_c, centroid): sum_e tetra_moments.
  if (in.moments)
    r.m = block_lane_sum<VolumeMoments>(m.ne, [&](int e) {
      const Tri t = m.tri[e];
      return cells::tetra_moments(o, xc[t.v[0]], xc[t.v[1]], xc[t.v[2]]);
    }, reinterpret_cast<VolumeMoments*>(buf));

  // reference cell_mean_tensions (element areas as reference element_areas).
  if (in.T1) {
    const cells::TensionSums ts = block_lane_sum<cells::TensionSums>(m.ne, [&](int e) {
      const long long g = c * m.ne + e;
      double A;
      if (in.area) {
        A = in.area[g];
      } else {
        const Tri t = m.tri[e];
        A = membrane::element_area(xc[t.v[0]], xc[t.v[1]], xc[t.v[2]]);
      }
      const double Ti = in.b_is_T_iso ? in.b[g] : cells::isotropic_tension(in.T1[g], in.b[g]);
      return cells::tension_term(A, in.T1[g], Ti);
    }, reinterpret_cast<cells::TensionSums*>(buf));
    r.T1 = ts.mean_T1();
    r.T_iso = ts.mean_T_iso();
  }

  if (tid == 0) out[c] = r;
}

}  // namespace

// ---- host side ----------------------------------------------------------------------------------

struct GpuObservables::Impl {
  int nn = 0, ne = 0;
  DeviceBuffer<Tri> tri;
  DeviceBuffer<int> ie_off, ie_ent;
  DeviceBuffer<ObservableCellSums> sums;  // ncells results of the last call
  // host-wrapper staging
  DeviceBuffer<Vec3> hx, hq, hv, hn;
  DeviceBuffer<double> ha, ht1, htb;

  MeshView view() const { return MeshView{nn, ne, tri.data(), ie_off.data(), ie_ent.data()}; }

  int cells_of(std::size_t size, int per_cell, const char* what) const {
    if (per_cell <= 0 || size % per_cell != 0) throw std::invalid_argument(std::string("gpu observables: ") + what);
    return static_cast<int>(size / per_cell);
  }
  int node_cells(const std::vector<Vec3>& x) const {
    return cells_of(x.size(), nn, "x.size() is not a multiple of the nodes");
  }

  std::vector<ObservableCellSums> run_cells(const CellInputs& in, int ncells) {
    sums.resize(static_cast<std::size_t>(ncells));
    std::vector<ObservableCellSums> h;
    if (ncells == 0) return h;
    cell_sums_kernel<<<static_cast<unsigned>(ncells), kBlock>>>(view(), in, sums.data());
    RBC_CUDA_CHECK_LAUNCH();
    sums.download(h);  // synchronises
    return h;
  }
};

GpuObservables::GpuObservables(const membrane::MembraneReference& ref) : impl_(std::make_unique<Impl>()) {
  std::string why;
  if (!device_available(&why)) throw std::runtime_error("gpu observables: " + why);
  Impl& p = *impl_;
  const membrane::MeshTopology& t = ref.topology;
  if (ref.mesh.num_elements() != t.num_elements || ref.mesh.num_nodes() != t.num_nodes ||
      static_cast<int>(t.node_elements.offset.size()) != t.num_nodes + 1)
    throw std::invalid_argument("gpu observables: inconsistent MembraneReference");
  p.nn = t.num_nodes;
  p.ne = t.num_elements;
  p.tri.upload(ref.mesh.elements);
  p.ie_off.upload(t.node_elements.offset);
  p.ie_ent.upload(t.node_elements.entry);
}

GpuObservables::~GpuObservables() = default;
GpuObservables::GpuObservables(GpuObservables&&) noexcept = default;
GpuObservables& GpuObservables::operator=(GpuObservables&&) noexcept = default;

int GpuObservables::num_nodes() const { return impl_->nn; }
int GpuObservables::num_elements() const { return impl_->ne; }

run::CellObservables GpuObservables::summarize(const Vec3* d_X, const Vec3* d_F, const Vec3* d_v,
                                               const double* d_T1, const double* d_T2, int ncells,
                                               const cells::ObservableScales& k, const Vec3* d_Y) {
  Impl& p = *impl_;
  if (ncells < 0) throw std::invalid_argument("gpu observables: ncells < 0");
  if (ncells > 0 && (!d_X || !d_F || !d_v || !d_T1 || !d_T2))
    throw std::invalid_argument("gpu observables: null device array");
  const CellInputs in{d_X, d_Y, d_F, true, d_v, k.mu0, k.lambda, true, d_T1, d_T2, false, nullptr};
  const std::vector<ObservableCellSums> r = p.run_cells(in, ncells);
  // reference::summarize_cells's host tail, per cell then over the cells.
  std::vector<Sym3> S(r.size());
  std::vector<cells::EquivalentEllipsoid> shapes(r.size());
  std::vector<cells::CellTensions> T(r.size());
  for (std::size_t c = 0; c < r.size(); ++c) {
    S[c] = r[c].S;
    shapes[c] = cells::equivalent_ellipsoid(r[c].m, r[c].origin);  // reference cell_shapes
    T[c] = {r[c].T1, r[c].T_iso};
  }
  return cells::combine_cells(S, shapes, T, k);
}

void GpuObservables::nodal_area_normal(const std::vector<Vec3>& x, std::vector<double>& area,
                                       std::vector<Vec3>& normal) {
  Impl& p = *impl_;
  p.node_cells(x);
  p.hx.upload(x);
  p.ha.resize(x.size());
  p.hn.resize(x.size());
  const long long n = static_cast<long long>(x.size());
  if (n > 0) {
    area_normal_pass<<<grid_of(n), kBlock>>>(p.view(), p.hx.data(), n, p.ha.data(), p.hn.data());
    RBC_CUDA_CHECK_LAUNCH();
  }
  p.ha.download(area);
  p.hn.download(normal);
}

void GpuObservables::cell_stresslets(const std::vector<Vec3>& x, const std::vector<Vec3>& q,
                                     const std::vector<Vec3>& v, double mu0, double lambda, std::vector<Sym3>& S) {
  Impl& p = *impl_;
  const int nc = p.node_cells(x);
  if (q.size() != x.size() || v.size() != x.size())
    throw std::invalid_argument("gpu observables: q and v must have one entry per node");
  p.hx.upload(x);
  p.hq.upload(q);
  p.hv.upload(v);
  const CellInputs in{p.hx.data(), nullptr, p.hq.data(), false, p.hv.data(), mu0, lambda, false, nullptr, nullptr, false,
                      nullptr};
  const std::vector<ObservableCellSums> r = p.run_cells(in, nc);
  S.resize(r.size());
  for (std::size_t c = 0; c < r.size(); ++c) S[c] = r[c].S;
}

std::vector<cells::VolumeMoments> GpuObservables::cell_volume_moments(const std::vector<Vec3>& x) {
  Impl& p = *impl_;
  const int nc = p.node_cells(x);
  p.hx.upload(x);
  const CellInputs in{p.hx.data(), nullptr, nullptr, false, nullptr, 0.0, 0.0, true, nullptr, nullptr, false, nullptr};
  const std::vector<ObservableCellSums> r = p.run_cells(in, nc);
  std::vector<cells::VolumeMoments> m(r.size());
  for (std::size_t c = 0; c < r.size(); ++c) m[c] = r[c].m;
  return m;
}

std::vector<cells::EquivalentEllipsoid> GpuObservables::cell_shapes(const std::vector<Vec3>& x) {
  Impl& p = *impl_;
  const int nc = p.node_cells(x);
  p.hx.upload(x);
  const CellInputs in{p.hx.data(), nullptr, nullptr, false, nullptr, 0.0, 0.0, true, nullptr, nullptr, false, nullptr};
  const std::vector<ObservableCellSums> r = p.run_cells(in, nc);
  std::vector<cells::EquivalentEllipsoid> e(r.size());
  for (std::size_t c = 0; c < r.size(); ++c) e[c] = cells::equivalent_ellipsoid(r[c].m, r[c].origin);
  return e;
}

void GpuObservables::element_areas(const std::vector<Vec3>& x, std::vector<double>& area) {
  Impl& p = *impl_;
  const int nc = p.node_cells(x);
  p.hx.upload(x);
  const long long n = static_cast<long long>(nc) * p.ne;
  p.ha.resize(static_cast<std::size_t>(n));
  if (n > 0) {
    element_area_pass<<<grid_of(n), kBlock>>>(p.view(), p.hx.data(), n, p.ha.data());
    RBC_CUDA_CHECK_LAUNCH();
  }
  p.ha.download(area);
}

std::vector<cells::CellTensions> GpuObservables::cell_mean_tensions(const std::vector<double>& T1,
                                                                        const std::vector<double>& T_iso,
                                                                        const std::vector<double>& area) {
  Impl& p = *impl_;
  const int nc = p.cells_of(area.size(), p.ne, "cell_mean_tensions: sizes do not match");
  if (T1.size() != area.size() || T_iso.size() != area.size())
    throw std::invalid_argument("gpu observables: T1, T_iso and areas must have one entry per element");
  p.ht1.upload(T1);
  p.htb.upload(T_iso);
  p.ha.upload(area);
  const CellInputs in{nullptr, nullptr, nullptr, false, nullptr, 0.0, 0.0, false, p.ht1.data(), p.htb.data(), true,
                      p.ha.data()};
  const std::vector<ObservableCellSums> r = p.run_cells(in, nc);
  std::vector<cells::CellTensions> t(r.size());
  for (std::size_t c = 0; c < r.size(); ++c) t[c] = {r[c].T1, r[c].T_iso};
  return t;
}

}  // namespace rbc::gpu
