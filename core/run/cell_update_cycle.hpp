#pragma once
// cells.update_every = k: the cell stages run once per cycle of at most k fluid steps
// (docs/method/09-multirate.md, decision 53). At a cycle's first step the membrane forces of the
// nodes' positions are spread onto the lattice, and that force field stays for the whole cycle;
// after its last fluid step the nodes move by the cycle's length L,
//   X <- X + L dt v(X)    (RK4 or Euler over the velocity of that time, core/ibm/node_update.hpp),
// and the volumes and the viscosity field follow. This is HemoCell's time-scale separation
// (stepMaterialEvery = stepParticleEvery = k; Zavodszky et al. 2017, Front. Physiol. 8, 563),
// applied to the whole cell stage. A cycle also ends where the run reads the cells' state:
// before a sample, a VTK snapshot and the last step, so each is of positions and forces of its
// own time. A checkpoint keeps the cycle's first step instead (core/run/checkpoint.hpp), so
// checkpoints and stops leave the results as they are. k = 1: every step is a cycle of one,
// the paper's scheme.
namespace rbc::run {

class CellUpdateCycle {
 public:
  CellUpdateCycle(int k, long long first_step) : k_(k), start_(first_step) {}
  long long start() const { return start_; }  // the current cycle's first step
  // True at the first step of a cycle: spread the forces of the current positions.
  bool begins_at(long long n) const { return n == start_; }
  // After fluid step n (to time n + 1): true if the cycle ends there, on every k-th step or
  // where the run needs the cells' state of time n + 1 (`needed`).
  bool ends_after(long long n, bool needed) const { return needed || (n + 1) % k_ == 0; }
  // The node update's time step for a cycle ending after step n [fluid steps]; the next begins.
  double close_after(long long n) {
    const double L = static_cast<double>(n + 1 - start_);
    start_ = n + 1;
    return L;
  }

 private:
  int k_;
  long long start_;
};

}  // namespace rbc::run
