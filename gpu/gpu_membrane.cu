// CUDA membrane mechanics: the loops of reference/membrane_forces.cpp and membrane_volume.cpp over
// device buffers. The physics is core/membrane/*.hpp, called unchanged; only the loops differ:
//  - element / edge passes: one thread per (cell, item), results stored per item;
//  - gather: one thread per (cell, node), the fixed CSR order, one Vec3 accumulator;
//  - per-cell sums (centroid, V, dV/ds): one block per cell, in the lane order of
//    core/lane_sum.hpp that the reference uses too (gpu/block_lane_sum.cuh; no atomics).
#include <stdexcept>
#include <utility>

#include "core/membrane/bending_li2005.hpp"
#include "core/membrane/neo_hookean.hpp"
#include "core/membrane/skalak.hpp"
#include "core/membrane/triangle_element.hpp"
#include "core/membrane/volume_constraint.hpp"
#include "gpu/block_lane_sum.cuh"
#include "gpu/device_buffer.hpp"
#include "gpu/gpu_lbm_solver.hpp"
#include "gpu/gpu_membrane.hpp"

namespace rbc::gpu {

namespace {

using membrane::EdgeStencil;
using membrane::Tri;
using membrane::TriangleReference;

constexpr int kBlock = 256;

// Shared reference mesh on the device (plain pointers: passed by value to the kernels).
struct MeshView {
  int nn, ne, nd;
  const Tri* tri;                 // ne triangles
  const TriangleReference* elem;  // ne (A0, Dm^-1)
  const EdgeStencil* edge;        // nd bending stencils
  const membrane::SpontaneousAngle* angle0;  // nd: cos/sin theta0
  const int* ie_off;              // node -> 3 e + corner (CSR)
  const int* ie_ent;
  const int* id_off;              // node -> 4 k + slot (CSR)
  const int* id_ent;
};

unsigned grid_of(long long n) { return static_cast<unsigned>((n + kBlock - 1) / kBlock); }

// ---- (1) per-item passes -------------------------------------------------------------------

// In-plane elasticity (reference elements_loop): forces f_a = -dW/dx_a (skipped when fe is null),
// stretches, tensions.
template <class Law>
__global__ void __launch_bounds__(kBlock)
    element_pass(Law law, MeshView m, const Vec3* __restrict__ x, long long total, Vec3* __restrict__ fe,
                 double* __restrict__ l1, double* __restrict__ l2, double* __restrict__ T1, double* __restrict__ T2) {
  const long long g = blockIdx.x * static_cast<long long>(blockDim.x) + threadIdx.x;
  if (g >= total) return;
  const long long c = g / m.ne;
  const int e = static_cast<int>(g % m.ne);
  const Tri t = m.tri[e];
  const Vec3* xc = x + c * m.nn;
  const membrane::TriangleResult r = membrane::triangle_element(law, xc[t.v[0]], xc[t.v[1]], xc[t.v[2]], m.elem[e]);
  if (fe)
    for (int k = 0; k < 3; ++k) fe[3 * g + k] = r.f[k];
  l1[g] = r.lambda1;
  l2[g] = r.lambda2;
  T1[g] = r.T1;
  T2[g] = r.T2;
}

// Dihedral bending, Li et al. 2005 eq. (4) (reference edge_pass): 4 nodal forces per edge.
__global__ void __launch_bounds__(kBlock) edge_pass(MeshView m, double kb, const Vec3* __restrict__ x,
                                                    long long total, Vec3* __restrict__ fb,
                                                    double* __restrict__ theta) {
  const long long g = blockIdx.x * static_cast<long long>(blockDim.x) + threadIdx.x;
  if (g >= total) return;
  const long long c = g / m.nd;
  const int k = static_cast<int>(g % m.nd);
  const EdgeStencil s = m.edge[k];
  const Vec3* xc = x + c * m.nn;
  const membrane::BendingResult r =
      membrane::bending_edge(kb, m.angle0[k], xc[s.v[0]], xc[s.v[1]], xc[s.v[2]], xc[s.v[3]]);
  if (fb)
    for (int j = 0; j < 4; ++j) fb[4 * g + j] = r.f[j];
  theta[g] = r.theta;
}

// ---- per-cell sums (one block of kSumLanes threads per cell; every thread calls these) ------

// Shared staging of the per-cell sums: kSumLanes values of double or Vec3.
struct BlockShared {
  double stage[3 * kSumLanes];
};
static_assert(kBlock == kSumLanes, "one lane of core/lane_sum.hpp per thread");

template <class T, class Term>
__device__ T cell_sum(int n, Term term, BlockShared& sh) {
  return block_lane_sum<T>(n, term, reinterpret_cast<T*>(sh.stage));
}

// A cell's node positions as the membrane sees them: k x_i, the scaling fused into the load
// (k X_i with X in lattice units and k = 1/a0 is the reference's x = X/a0 product, so the same
// bits; k = 1 for positions already in a0 units, exact).
struct CellPositions {
  const Vec3* xc;
  double k;
  __device__ Vec3 operator[](int i) const { return k * xc[i]; }
};

// reference cell_centroid (core/membrane/cell_centroid.hpp): o = (1/nn) sum_i x_i.
__device__ Vec3 block_centroid(CellPositions xc, int nn, BlockShared& sh) {
  const Vec3 s = cell_sum<Vec3>(nn, [xc](int i) { return xc[i]; }, sh);
  return (1.0 / nn) * s;
}
__device__ Vec3 block_centroid(const Vec3* xc, int nn, BlockShared& sh) { return block_centroid({xc, 1.0}, nn, sh); }

// reference cell_volume: V = sum_e element_volume(o, ...) (divergence theorem).
// Also returns the centroid it used in *o.
__device__ double block_volume(const MeshView& m, CellPositions xc, BlockShared& sh, Vec3* o_out = nullptr) {
  const Vec3 o = block_centroid(xc, m.nn, sh);
  if (o_out) *o_out = o;
  return cell_sum<double>(m.ne, [&](int e) {
    const Tri t = m.tri[e];
    return membrane::element_volume(o, xc[t.v[0]], xc[t.v[1]], xc[t.v[2]]);
  }, sh);
}
__device__ double block_volume(const MeshView& m, const Vec3* xc, BlockShared& sh, Vec3* o_out = nullptr) {
  return block_volume(m, CellPositions{xc, 1.0}, sh, o_out);
}

// reference cell_volume_gradient: g_i = sum over the node's incidences (CSR order) of the
// element's dV/dx at that corner. The reference stores the per-element gradients first; here each
// is recomputed at its incidence (same function, same inputs: same bits), so no per-element
// scratch goes through memory.
__device__ void block_volume_gradient(const MeshView& m, const Vec3* xc, Vec3* g, BlockShared& sh) {
  const Vec3 o = block_centroid(xc, m.nn, sh);
  for (int i = threadIdx.x; i < m.nn; i += blockDim.x) {
    Vec3 s{};
    for (int j = m.ie_off[i]; j < m.ie_off[i + 1]; ++j) {
      const int ent = m.ie_ent[j];
      const Tri t = m.tri[ent / 3];
      Vec3 ge[3];
      membrane::element_volume_gradient(o, xc[t.v[0]], xc[t.v[1]], xc[t.v[2]], ge);
      s += ge[ent % 3];
    }
    g[i] = s;
  }
  __syncthreads();
}

// Volume penalty (reference volume_penalty_pass): f = -kV (V - V0)/V0 dV/dx, 3 per element.
__global__ void __launch_bounds__(kBlock) volume_penalty_pass(MeshView m, double kV, double V0,
                                                              const Vec3* __restrict__ x,
                                                              Vec3* __restrict__ fp) {
  __shared__ BlockShared sh;
  const long long c = blockIdx.x;
  const Vec3* xc = x + c * m.nn;
  Vec3 o;  // the centroid block_volume used (reference: cell_centroid, same sum)
  const double V = block_volume(m, xc, sh, &o);
  for (int e = threadIdx.x; e < m.ne; e += blockDim.x) {
    const Tri t = m.tri[e];
    Vec3 g[3];
    membrane::element_volume_gradient(o, xc[t.v[0]], xc[t.v[1]], xc[t.v[2]], g);
    for (int k = 0; k < 3; ++k) fp[3 * (c * m.ne + e) + k] = membrane::volume_penalty_force(kV, V, V0, g[k]);
  }
}

// ---- (2) gather ------------------------------------------------------------------------------

// Node force = elastic, then bending, then penalty contributions in CSR order, one accumulator
// starting from zero (reference MembraneMechanics::gather). A null array skips that stage.
__global__ void __launch_bounds__(kBlock) gather(MeshView m, long long total, const Vec3* __restrict__ fe,
                                                 const Vec3* __restrict__ fb, const Vec3* __restrict__ fp,
                                                 Vec3* __restrict__ f) {
  const long long g = blockIdx.x * static_cast<long long>(blockDim.x) + threadIdx.x;
  if (g >= total) return;
  const long long c = g / m.nn;
  const int i = static_cast<int>(g % m.nn);
  Vec3 s{};
  if (fe)
    for (int j = m.ie_off[i]; j < m.ie_off[i + 1]; ++j) s += fe[3 * c * m.ne + m.ie_ent[j]];
  if (fb)
    for (int j = m.id_off[i]; j < m.id_off[i + 1]; ++j) s += fb[4 * c * m.nd + m.id_ent[j]];
  if (fp)
    for (int j = m.ie_off[i]; j < m.ie_off[i + 1]; ++j) s += fp[3 * c * m.ne + m.ie_ent[j]];
  f[g] = s;
}

// ---- (3) fused node forces -----------------------------------------------------------------------

// Per-cell V and the centroid it used, for the penalty term (reference volume_penalty_pass), of
// the positions x_scale x.
__global__ void __launch_bounds__(kBlock) cell_volume_kernel(MeshView m, const Vec3* __restrict__ x, double x_scale,
                                                             double* __restrict__ V, Vec3* __restrict__ o) {
  __shared__ BlockShared sh;
  const long long c = blockIdx.x;
  Vec3 oc;
  const double Vc = block_volume(m, CellPositions{x + c * m.nn, x_scale}, sh, &oc);
  if (threadIdx.x == 0) V[c] = Vc, o[c] = oc;
}

// One thread per (cell, node): the contributions that (1) stores per item, recomputed at each
// incidence and added in gather's order (elastic, bending, penalty; CSR order within each):
// same functions, same inputs, same sums, with nothing per item going through memory. kb = 0
// skips bending, V = nullptr the penalty. The unit scalings are fused into the loads and the
// store (core/run/cell_stepper.hpp: x = x_scale X, F = F_scale f, the reference's products).
template <class Law>
__global__ void __launch_bounds__(kBlock)
    node_forces(Law law, MeshView m, double kb, double kV, double V0, const double* __restrict__ V,
                const Vec3* __restrict__ o, const Vec3* __restrict__ x, double x_scale, double F_scale,
                long long total, Vec3* __restrict__ f) {
  const long long g = blockIdx.x * static_cast<long long>(blockDim.x) + threadIdx.x;
  if (g >= total) return;
  const long long c = g / m.nn;
  const int i = static_cast<int>(g % m.nn);
  const CellPositions xc{x + c * m.nn, x_scale};
  Vec3 s{};
  for (int j = m.ie_off[i]; j < m.ie_off[i + 1]; ++j) {
    const int ent = m.ie_ent[j], e = ent / 3;
    const Tri t = m.tri[e];
    s += membrane::triangle_element(law, xc[t.v[0]], xc[t.v[1]], xc[t.v[2]], m.elem[e]).f[ent % 3];
  }
  if (kb != 0.0)
    for (int j = m.id_off[i]; j < m.id_off[i + 1]; ++j) {
      const int ent = m.id_ent[j], k = ent / 4;
      const EdgeStencil e = m.edge[k];
      s += membrane::bending_edge(kb, m.angle0[k], xc[e.v[0]], xc[e.v[1]], xc[e.v[2]], xc[e.v[3]]).f[ent % 4];
    }
  if (V)
    for (int j = m.ie_off[i]; j < m.ie_off[i + 1]; ++j) {
      const int ent = m.ie_ent[j];
      const Tri t = m.tri[ent / 3];
      Vec3 ge[3];
      membrane::element_volume_gradient(o[c], xc[t.v[0]], xc[t.v[1]], xc[t.v[2]], ge);
      s += membrane::volume_penalty_force(kV, V[c], V0, ge[ent % 3]);
    }
  f[g] = F_scale * s;
}

// ---- volume projection ------------------------------------------------------------------------

struct RestoreScratch {
  Vec3* d;     // nn per cell: fixed direction dV/dx at the start
  Vec3* g;     // nn per cell: dV/dx at the current iterate
  Vec3* x0;    // nn per cell: start positions
  int* iterations;
};

// reference restore_volume, one block per cell: x = x_start + s d, Newton on V(s) = V0 with
// s -= (V - V0)/(g . d), until |V/V0 - 1| <= rel_tol or max_iter steps. V, s and the loop test are
// the same value in every thread, so the loop is uniform over the block.
__global__ void __launch_bounds__(kBlock) restore_volume_kernel(MeshView m, Vec3* x, double V0, double rel_tol,
                                                                int max_iter, RestoreScratch w) {
  __shared__ BlockShared sh;
  const long long c = blockIdx.x;
  Vec3* xc = x + c * m.nn;
  Vec3 *d = w.d + c * m.nn, *g = w.g + c * m.nn, *x0 = w.x0 + c * m.nn;

  double V = block_volume(m, xc, sh);
  double s = 0.0;  // the same value in every thread
  int it = 0;
  while (membrane::volume_projection_continues(V, V0, rel_tol, it, max_iter)) {
    if (it == 0) {  // d and the start, only for a cell that iterates; at s = 0 the gradient is d
      block_volume_gradient(m, xc, d, sh);
      for (int i = threadIdx.x; i < m.nn; i += blockDim.x) x0[i] = xc[i];
      __syncthreads();
    } else {
      block_volume_gradient(m, xc, g, sh);
    }
    const Vec3* gi = it == 0 ? d : g;
    const double dVds = cell_sum<double>(m.nn, [gi, d](int i) { return dot(gi[i], d[i]); }, sh);
    s = membrane::volume_newton_step(s, V, V0, dVds);
    for (int i = threadIdx.x; i < m.nn; i += blockDim.x) xc[i] = x0[i] + s * d[i];
    __syncthreads();
    V = block_volume(m, xc, sh);
    ++it;
  }
  if (threadIdx.x == 0) w.iterations[c] = it;
}

}  // namespace

// ---- host side ----------------------------------------------------------------------------------

struct GpuMembrane::Impl {
  membrane::MembraneReference ref;
  membrane::MembraneParameters params;
  DeviceBuffer<Tri> tri;
  DeviceBuffer<TriangleReference> elem;
  DeviceBuffer<EdgeStencil> edge;
  DeviceBuffer<membrane::SpontaneousAngle> angle0;
  DeviceBuffer<int> ie_off, ie_ent, id_off, id_ent;
  // per-item results of the last call
  DeviceBuffer<Vec3> fe, fb, fp;
  DeviceBuffer<double> l1, l2, T1, T2, theta;
  // volume scratch
  DeviceBuffer<Vec3> vd, vg, vx0;
  DeviceBuffer<double> cell_V;  // fused penalty: per-cell V and centroid
  DeviceBuffer<Vec3> cell_o;
  DeviceBuffer<int> iterations;
  // host-wrapper staging
  DeviceBuffer<Vec3> hx, hf;

  MeshView view() const {
    return MeshView{nn(),          ne(),          nd(),          tri.data(),    elem.data(),   edge.data(),
                    angle0.data(), ie_off.data(), ie_ent.data(), id_off.data(), id_ent.data()};
  }
  int nn() const { return ref.topology.num_nodes; }
  int ne() const { return ref.topology.num_elements; }
  int nd() const { return ref.topology.num_edges(); }

  void check(int ncells) const {
    if (ncells < 0) throw std::invalid_argument("gpu membrane: ncells < 0");
  }
  int cells(const std::vector<Vec3>& x) const {
    if (nn() == 0 || x.size() % nn() != 0)
      throw std::invalid_argument("gpu membrane: x.size() is not a multiple of the nodes");
    return static_cast<int>(x.size() / nn());
  }

  void run_elements(const Vec3* d_x, int ncells, bool forces = true) {
    const long long n = static_cast<long long>(ncells) * ne();
    if (forces) fe.resize(3 * n);
    Vec3* fe_out = forces ? fe.data() : nullptr;
    l1.resize(n);
    l2.resize(n);
    T1.resize(n);
    T2.resize(n);
    if (n == 0) return;
    if (params.law == membrane::ElasticLaw::Skalak)
      element_pass<<<grid_of(n), kBlock>>>(membrane::SkalakLaw{params.C}, view(), d_x, n, fe_out, l1.data(),
                                           l2.data(), T1.data(), T2.data());
    else
      element_pass<<<grid_of(n), kBlock>>>(membrane::NeoHookeanLaw{}, view(), d_x, n, fe_out, l1.data(),
                                           l2.data(), T1.data(), T2.data());
    RBC_CUDA_CHECK_LAUNCH();
  }
  void run_edges(const Vec3* d_x, int ncells, bool forces = true) {
    const long long n = static_cast<long long>(ncells) * nd();
    if (forces) fb.resize(4 * n);
    theta.resize(n);
    if (n == 0) return;
    edge_pass<<<grid_of(n), kBlock>>>(view(), params.kb_discrete(), d_x, n, forces ? fb.data() : nullptr,
                                      theta.data());
    RBC_CUDA_CHECK_LAUNCH();
  }
  void run_penalty(const Vec3* d_x, int ncells) {
    const std::size_t n = static_cast<std::size_t>(ncells) * ne();
    fp.resize(3 * n);
    if (n == 0) return;
    volume_penalty_pass<<<static_cast<unsigned>(ncells), kBlock>>>(view(), params.kV, ref.volume0, d_x, fp.data());
    RBC_CUDA_CHECK_LAUNCH();
  }
  void run_gather(int ncells, bool elastic, bool bending, bool penalty, Vec3* d_f) {
    const long long n = static_cast<long long>(ncells) * nn();
    if (n == 0) return;
    gather<<<grid_of(n), kBlock>>>(view(), n, elastic ? fe.data() : nullptr, bending ? fb.data() : nullptr,
                                   penalty ? fp.data() : nullptr, d_f);
    RBC_CUDA_CHECK_LAUNCH();
  }

  void run_node_forces(const Vec3* d_x, double x_scale, int ncells, double F_scale, Vec3* d_f) {
    const long long n = static_cast<long long>(ncells) * nn();
    if (n == 0) return;
    const double kb = params.kb != 0.0 ? params.kb_discrete() : 0.0;  // kb = 0 -> no bending stage
    const double* V = nullptr;
    if (params.kV != 0.0) {
      cell_V.resize(ncells);
      cell_o.resize(ncells);
      cell_volume_kernel<<<static_cast<unsigned>(ncells), kBlock>>>(view(), d_x, x_scale, cell_V.data(),
                                                                    cell_o.data());
      RBC_CUDA_CHECK_LAUNCH();
      V = cell_V.data();
    }
    if (params.law == membrane::ElasticLaw::Skalak)
      node_forces<<<grid_of(n), kBlock>>>(membrane::SkalakLaw{params.C}, view(), kb, params.kV, ref.volume0, V,
                                          cell_o.data(), d_x, x_scale, F_scale, n, d_f);
    else
      node_forces<<<grid_of(n), kBlock>>>(membrane::NeoHookeanLaw{}, view(), kb, params.kV, ref.volume0, V,
                                          cell_o.data(), d_x, x_scale, F_scale, n, d_f);
    RBC_CUDA_CHECK_LAUNCH();
  }
  // The per-item stretches, tensions and angles, without the per-item forces.
  void run_diagnostics(const Vec3* d_x, int ncells) {
    run_elements(d_x, ncells, false);
    if (params.kb != 0.0) run_edges(d_x, ncells, false);
  }

  // Host wrapper: x -> device, stage(d_x, ncells, d_f), f <- device.
  template <class Stage>
  void on_host(const std::vector<Vec3>& x, std::vector<Vec3>& f, Stage stage) {
    const int nc = cells(x);
    hx.upload(x);
    hf.resize(x.size());
    stage(hx.data(), nc, hf.data());
    hf.download(f);
  }
};

GpuMembrane::GpuMembrane(membrane::MembraneReference reference, membrane::MembraneParameters params)
    : impl_(std::make_unique<Impl>()) {
  std::string why;
  if (!device_available(&why)) throw std::runtime_error("gpu membrane: " + why);
  Impl& p = *impl_;
  p.ref = std::move(reference);
  p.params = params;
  const membrane::MeshTopology& t = p.ref.topology;
  if (static_cast<int>(p.ref.mesh.elements.size()) != t.num_elements ||
      static_cast<int>(p.ref.elements.size()) != t.num_elements ||
      static_cast<int>(p.ref.angle0.size()) != t.num_edges() || p.ref.mesh.num_nodes() != t.num_nodes)
    throw std::invalid_argument("gpu membrane: inconsistent MembraneReference");
  p.tri.upload(p.ref.mesh.elements);
  p.elem.upload(p.ref.elements);
  p.edge.upload(t.edges);
  p.angle0.upload(p.ref.angle0);
  p.ie_off.upload(t.node_elements.offset);
  p.ie_ent.upload(t.node_elements.entry);
  p.id_off.upload(t.node_edges.offset);
  p.id_ent.upload(t.node_edges.entry);
}

GpuMembrane::~GpuMembrane() = default;
GpuMembrane::GpuMembrane(GpuMembrane&&) noexcept = default;
GpuMembrane& GpuMembrane::operator=(GpuMembrane&&) noexcept = default;

const membrane::MembraneReference& GpuMembrane::reference() const { return impl_->ref; }
const membrane::MembraneParameters& GpuMembrane::parameters() const { return impl_->params; }
int GpuMembrane::num_nodes() const { return impl_->nn(); }
int GpuMembrane::num_elements() const { return impl_->ne(); }
int GpuMembrane::num_edges() const { return impl_->nd(); }

void GpuMembrane::elastic_forces(const Vec3* d_x, int ncells, Vec3* d_f) {
  impl_->check(ncells);
  impl_->run_elements(d_x, ncells);
  impl_->run_gather(ncells, true, false, false, d_f);
}

void GpuMembrane::bending_forces(const Vec3* d_x, int ncells, Vec3* d_f) {
  impl_->check(ncells);
  impl_->run_edges(d_x, ncells);
  impl_->run_gather(ncells, false, true, false, d_f);
}

void GpuMembrane::membrane_forces(const Vec3* d_x, int ncells, Vec3* d_f) {
  membrane_node_forces(d_x, ncells, d_f);
  element_diagnostics(d_x, ncells);
}

void GpuMembrane::membrane_node_forces(const Vec3* d_x, int ncells, Vec3* d_f) {
  membrane_node_forces(d_x, 1.0, ncells, 1.0, d_f);  // x 1.0 is exact: the same bits
}

void GpuMembrane::membrane_node_forces(const Vec3* d_X, double x_scale, int ncells, double F_scale, Vec3* d_F) {
  impl_->check(ncells);
  impl_->run_node_forces(d_X, x_scale, ncells, F_scale, d_F);
}

void GpuMembrane::element_diagnostics(const Vec3* d_x, int ncells) {
  impl_->check(ncells);
  impl_->run_diagnostics(d_x, ncells);
}

void GpuMembrane::restore_volumes(Vec3* d_x, int ncells, double rel_tol) {
  Impl& p = *impl_;
  p.check(ncells);
  const std::size_t nc = static_cast<std::size_t>(ncells);
  p.vd.resize(nc * p.nn());
  p.vg.resize(nc * p.nn());
  p.vx0.resize(nc * p.nn());
  p.iterations.resize(nc);
  if (ncells == 0) return;
  const RestoreScratch w{p.vd.data(), p.vg.data(), p.vx0.data(), p.iterations.data()};
  restore_volume_kernel<<<static_cast<unsigned>(ncells), kBlock>>>(p.view(), d_x, p.ref.volume0, rel_tol,
                                                                    membrane::kVolumeMaxNewton, w);
  RBC_CUDA_CHECK_LAUNCH();
}

const double* GpuMembrane::d_lambda1() const { return impl_->l1.data(); }
const double* GpuMembrane::d_lambda2() const { return impl_->l2.data(); }
const double* GpuMembrane::d_T1() const { return impl_->T1.data(); }
const double* GpuMembrane::d_T2() const { return impl_->T2.data(); }
const double* GpuMembrane::d_theta() const { return impl_->theta.data(); }

void GpuMembrane::membrane_forces(const std::vector<Vec3>& x, std::vector<Vec3>& f) {
  impl_->on_host(x, f, [this](const Vec3* dx, int nc, Vec3* df) { membrane_forces(dx, nc, df); });
}
void GpuMembrane::elastic_forces(const std::vector<Vec3>& x, std::vector<Vec3>& f) {
  impl_->on_host(x, f, [this](const Vec3* dx, int nc, Vec3* df) { elastic_forces(dx, nc, df); });
}
void GpuMembrane::bending_forces(const std::vector<Vec3>& x, std::vector<Vec3>& f) {
  impl_->on_host(x, f, [this](const Vec3* dx, int nc, Vec3* df) { bending_forces(dx, nc, df); });
}
void GpuMembrane::restore_volumes(std::vector<Vec3>& x, double rel_tol) {
  const int nc = impl_->cells(x);
  impl_->hx.upload(x);
  restore_volumes(impl_->hx.data(), nc, rel_tol);
  impl_->hx.download(x);
}

namespace {
template <class T>
std::vector<T> download(const DeviceBuffer<T>& b) {
  std::vector<T> h;
  b.download(h);
  return h;
}
}  // namespace

std::vector<double> GpuMembrane::lambda1() const { return download(impl_->l1); }
std::vector<double> GpuMembrane::lambda2() const { return download(impl_->l2); }
std::vector<double> GpuMembrane::T1() const { return download(impl_->T1); }
std::vector<double> GpuMembrane::T2() const { return download(impl_->T2); }
std::vector<double> GpuMembrane::theta() const { return download(impl_->theta); }
std::vector<int> GpuMembrane::restore_iterations() const { return download(impl_->iterations); }

}  // namespace rbc::gpu
