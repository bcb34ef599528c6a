// Reference loops of the interior indicator; the pointwise geometry is core/cells/column_crossing.hpp.
#include "reference/interior_indicator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/cells/column_crossing.hpp"
#include "core/cells/column_fill.hpp"
#include "core/cells/viscosity_contrast.hpp"

namespace rbc::reference {

using membrane::Tri;

using cells::first_column;
using cells::last_column;
using cells::wrap_index;

InteriorIndicator::InteriorIndicator(Grid grid) : grid_(grid), I_(grid.nodes(), 0.0), mark_(grid.nodes(), 0) {}

void InteriorIndicator::update(const membrane::TriMesh& mesh, const std::vector<Vec3>& x) {
  const int nn = mesh.num_nodes();
  if (nn == 0 || x.size() % nn != 0) throw std::invalid_argument("interior indicator: x.size() is not a multiple of the nodes");
  for (std::size_t n : touched_) I_[n] = 0.0;
  previous_ = std::move(touched_);
  touched_.clear();
  const int nc = static_cast<int>(x.size() / nn);
  for (int c = 0; c < nc; ++c) add_cell(mesh, x.data() + static_cast<std::size_t>(c) * nn);  // cell order
  for (std::size_t n : touched_) mark_[n] = 0;
  std::sort(touched_.begin(), touched_.end());
}

void InteriorIndicator::add_cell(const membrane::TriMesh& mesh, const Vec3* x) {
  const int nn = mesh.num_nodes(), ne = mesh.num_elements();
  Vec3 lo = x[0], hi = x[0];
  for (int i = 1; i < nn; ++i) {
    lo = {std::min(lo.x, x[i].x), std::min(lo.y, x[i].y), std::min(lo.z, x[i].z)};
    hi = {std::max(hi.x, x[i].x), std::max(hi.y, x[i].y), std::max(hi.z, x[i].z)};
  }
  const int cx0 = first_column(lo.x), cx1 = last_column(hi.x);
  const int cz0 = first_column(lo.z), cz1 = last_column(hi.z);
  const int ncx = cx1 - cx0 + 1, ncz = cz1 - cz0 + 1;
  if (ncx > grid_.nx || ncz > grid_.nz)
    throw std::domain_error("interior indicator: a cell spans more than the periodic box in x or z (its membrane has diverged)");
  const int y0 = std::max(0, static_cast<int>(std::floor(lo.y)));
  const int y1 = std::min(grid_.ny - 1, static_cast<int>(std::ceil(hi.y)) - 1);
  if (ncx <= 0 || ncz <= 0 || y1 < y0) return;

  // Nodes of the box (written, possibly with 0), deduplicated across cells.
  for (int k = 0; k < ncx * ncz; ++k)
    for (int y = y0; y <= y1; ++y) {
      const std::size_t n = grid_.index(wrap_index(cx0 + k % ncx, grid_.nx), y, wrap_index(cz0 + k / ncx, grid_.nz));
      if (!mark_[n]) {
        mark_[n] = 1;
        touched_.push_back(n);
      }
    }

  // Bin triangles to the columns their (x, z) box covers (inclusive), in element order (CSR).
  std::vector<int> offset(static_cast<std::size_t>(ncx) * ncz + 1, 0), range(4 * static_cast<std::size_t>(ne));
  for (int e = 0; e < ne; ++e) {
    const Tri& t = mesh.elements[e];
    const Vec3 a = x[t.v[0]], b = x[t.v[1]], c = x[t.v[2]];
    int* r = &range[4 * static_cast<std::size_t>(e)];
    r[0] = std::max(cx0, first_column(std::min({a.x, b.x, c.x})));
    r[1] = std::min(cx1, last_column(std::max({a.x, b.x, c.x})));
    r[2] = std::max(cz0, first_column(std::min({a.z, b.z, c.z})));
    r[3] = std::min(cz1, last_column(std::max({a.z, b.z, c.z})));
    for (int iz = r[2]; iz <= r[3]; ++iz)
      for (int ix = r[0]; ix <= r[1]; ++ix) ++offset[1 + (ix - cx0) + ncx * (iz - cz0)];
  }
  for (std::size_t k = 1; k < offset.size(); ++k) offset[k] += offset[k - 1];
  std::vector<int> fill(offset.begin(), offset.end() - 1), entry(offset.back());
  for (int e = 0; e < ne; ++e) {
    const int* r = &range[4 * static_cast<std::size_t>(e)];
    for (int iz = r[2]; iz <= r[3]; ++iz)
      for (int ix = r[0]; ix <= r[1]; ++ix) entry[fill[(ix - cx0) + ncx * (iz - cz0)]++] = e;
  }

#pragma omp parallel for schedule(dynamic, 8)
  for (int k = 0; k < ncx * ncz; ++k) {
    const int ix = cx0 + k % ncx, iz = cz0 + k / ncx;
    const double px = ix + 0.5, pz = iz + 0.5;
    std::vector<std::pair<double, int>> cross;
    for (int j = offset[k]; j < offset[k + 1]; ++j) {
      const Tri& t = mesh.elements[entry[j]];
      const cells::ColumnCrossing h =
          cells::column_crossing(x[t.v[0]], t.v[0], x[t.v[1]], t.v[1], x[t.v[2]], t.v[2], px, pz);
      if (h.sign != 0) cross.emplace_back(h.y, h.sign);
    }
    if (cross.empty()) continue;
    std::sort(cross.begin(), cross.end());  // by y, then sign (exit first): total order on values
    const int wx = wrap_index(ix, grid_.nx), wz = wrap_index(iz, grid_.nz);
    cells::fill_column(
        static_cast<int>(cross.size()), [&](int m) { return cross[m].first; }, [&](int m) { return cross[m].second; },
        grid_.ny, [&](int y) -> double& { return I_[grid_.index(wx, y, wz)]; });
  }
}

void update_relaxation_times(const InteriorIndicator& indicator, double tau0, double lambda, std::vector<double>& tau) {
  const std::vector<double>& I = indicator.field();
  if (tau.size() != I.size()) throw std::invalid_argument("update_relaxation_times: tau has the wrong size");
  for (const std::vector<std::size_t>* list : {&indicator.previously_touched(), &indicator.touched()}) {
    const std::vector<std::size_t>& l = *list;
#pragma omp parallel for schedule(static)
    for (long k = 0; k < static_cast<long>(l.size()); ++k) tau[l[k]] = cells::relaxation_time(tau0, lambda, I[l[k]]);
  }
}

}  // namespace rbc::reference
