#pragma once
// IBM spreading of the marker forces onto the lattice force field (paper eq. delta_f, dx = 1):
//   f(x_n) = sum_m F_m D(x_n - X_m),
// a plain scatter: every marker adds its 64 stencil contributions D F_m to their nodes
// (core/ibm/marker_stencil.hpp: spreading_stencil, with the wall rule's mirror rows). The sums
// are in 64-bit fixed point (core/ibm/fixed_point_force.hpp, decision 38): integers add in any
// order to the same value, so the field is independent of the marker order and of the thread
// count, and the GPU's spreadings and the fast CPU gather (cpu/gather_spreading.hpp) give it bit
// for bit. The scale 2^-e of the fixed point comes from max |F| and the most markers whose
// stencils start in one bin (core/ibm/marker_bins.hpp). docs/method/03-immersed-boundary.md.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/ibm/fixed_point_force.hpp"
#include "core/ibm/marker_stencil.hpp"
#include "core/lbm/grid.hpp"
#include "core/vec3.hpp"

namespace rbc::reference {

// What the cell stages need of a spreading: the reference scatter below, or the fast CPU
// gather (cpu/gather_spreading.hpp), which gives the same bits.
class Spreading {
 public:
  // all: zero the whole field first. touched: zero only the nodes the previous call wrote (the
  // caller promises nothing else wrote to the field since; the first call always clears all).
  enum class Clear { all, touched };
  virtual ~Spreading() = default;
  // field: 3 * nodes doubles, SoA (field[a * nodes + n]). F.size() must equal X.size().
  // Throws as check_markers_in_channel (ibm_interpolation.hpp).
  virtual void spread(const std::vector<Vec3>& X, const std::vector<Vec3>& F, std::vector<double>& field,
                      Clear clear) = 0;
  virtual ibm::WallSpreading wall_rule() const = 0;
  virtual ibm::DeltaKernel delta_kernel() const = 0;
};

class ForceSpreader final : public Spreading {
 public:
  explicit ForceSpreader(const Grid& g, ibm::WallSpreading rule = ibm::WallSpreading::adjoint,
                         ibm::DeltaKernel kernel = ibm::DeltaKernel::cosine4);
  ibm::WallSpreading wall_rule() const override { return rule_; }
  ibm::DeltaKernel delta_kernel() const override { return kernel_; }

  void spread(const std::vector<Vec3>& X, const std::vector<Vec3>& F, double* field, Clear clear = Clear::all);
  void spread(const std::vector<Vec3>& X, const std::vector<Vec3>& F, std::vector<double>& field,
              Clear clear = Clear::all) override;

  // Nodes written by the last call, ascending (the nodes Clear::touched zeroes next time).
  const std::vector<std::size_t>& touched_nodes() const { return touched_; }
  // The fixed-point scale of the last call.
  const ibm::FixedScale& last_scale() const { return scale_; }

 private:
  Grid g_;
  ibm::WallSpreading rule_;
  ibm::DeltaKernel kernel_;
  ibm::FixedScale scale_;
  std::vector<ibm::FixedForce> sum_;  // per lattice node, zero between calls
  std::vector<char> hit_;             // per lattice node: touched by this call
  std::vector<std::size_t> touched_;  // ascending
  std::vector<int> in_bin_;           // per bin: markers counted (zero between calls)
  bool has_previous_ = false;
};

// One-shot convenience: field = spread of F at X (whole field cleared first).
void spread_forces(const Grid& g, const std::vector<Vec3>& X, const std::vector<Vec3>& F,
                   std::vector<double>& field, ibm::WallSpreading rule = ibm::WallSpreading::adjoint,
                   ibm::DeltaKernel kernel = ibm::DeltaKernel::cosine4);

}  // namespace rbc::reference
