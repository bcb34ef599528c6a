#pragma once
// The fast CPU backend's IBM spreading, DERIVED from the reference scatter
// (reference/ibm_spreading.hpp) and equal to it bit for bit: the same fixed-point contributions,
//   f(x_n) = sum_m F_m D(x_n - X_m)          (paper eq. delta_f, lattice units dx = 1),
// written as a GATHER whose sums are in 64-bit fixed point (core/ibm/fixed_point_force.hpp,
// decision 38), so the field is bitwise independent of the thread count and of any order:
//   1. every marker lists its 64 stencil contributions (fluid node, marker m, slot k, D),
//      a ghost row's contribution going to its mirror row with the sign of the wall rule
//      (core/ibm/marker_stencil.hpp: spreading_stencil);
//      then the scale 2^-e of the fixed point, from max |F| and the most markers in one bin;
//   2. the contributions are grouped by node (a counting sort over the touched nodes);
//   3. each touched node adds its contributions, each rounded to a multiple of 2^-e, as
//      integers, and converts the sum back once; untouched nodes hold 0.
// Work is O(M) in the number of markers M (plus sorting the touched nodes), never a pass over
// the lattice, except the
// optional full clear (Clear::all). The field feeds the Guo forcing
// (FluidSolver::set_force_field). docs/method/03-immersed-boundary.md.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/ibm/fixed_point_force.hpp"
#include "core/ibm/marker_stencil.hpp"
#include "core/lbm/grid.hpp"
#include "core/vec3.hpp"
#include "reference/ibm_spreading.hpp"

namespace rbc::cpu {

class GatherSpreader final : public reference::Spreading {
 public:
  explicit GatherSpreader(const Grid& g, ibm::WallSpreading rule = ibm::WallSpreading::adjoint,
                          ibm::DeltaKernel kernel = ibm::DeltaKernel::cosine4);
  ibm::WallSpreading wall_rule() const override { return rule_; }
  ibm::DeltaKernel delta_kernel() const override { return kernel_; }

  // field: 3 * g.nodes() doubles, SoA (field[a * nodes + n]). F.size() must equal X.size().
  // Throws as check_markers_in_channel (ibm_interpolation.hpp).
  void spread(const std::vector<Vec3>& X, const std::vector<Vec3>& F, double* field,
              Clear clear = Clear::all);
  void spread(const std::vector<Vec3>& X, const std::vector<Vec3>& F, std::vector<double>& field,
              Clear clear = Clear::all) override;

  // Nodes written by the last call, ascending (the nodes Clear::touched zeroes next time).
  const std::vector<std::size_t>& touched_nodes() const { return touched_; }
  // The fixed-point scale of the last call.
  const ibm::FixedScale& last_scale() const { return scale_; }

 private:
  struct Contribution {
    std::uint64_t node;  // fluid node receiving the force
    std::uint64_t slot;  // 64 m + k: marker m, stencil entry k
  };
  ibm::FixedScale scale_of(const std::vector<Vec3>& F);
  Grid g_;
  ibm::WallSpreading rule_;
  ibm::DeltaKernel kernel_;
  ibm::FixedScale scale_;
  std::vector<int> bin_markers_;     // per marker bin: markers in it (zero between calls)
  std::vector<std::size_t> bin_;     // per marker: its bin
  std::vector<Contribution> c_;
  std::vector<double> D_;            // weight per slot
  std::vector<std::size_t> touched_; // ascending
  std::vector<std::size_t> run_;     // slots of touched_[r] are order_[run_[r] .. run_[r+1])
  std::vector<std::uint64_t> order_; // slots grouped by node, ascending within a node
  std::vector<std::size_t> next_;    // counting-sort cursors
  std::vector<std::int64_t> rank_;   // per lattice node: rank in touched_, -1 when untouched
  bool has_previous_ = false;
};

}  // namespace rbc::cpu
