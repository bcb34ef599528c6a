#pragma once
// The solver interface both backends implement (reference/ and gpu/). All arrays crossing it
// are host std::vectors in SoA layout (grid.hpp), so a test can hand the same state to both.
#include <memory>
#include <string>
#include <vector>

#include "core/lbm/collision_model.hpp"
#include "core/lbm/grid.hpp"
#include "core/vec3.hpp"

namespace rbc {

// Tangential (z) speeds of the two walls during one step, lattice units.
struct WallSpeeds {
  double top = 0;     // wall at y = +H/2
  double bottom = 0;  // wall at y = -H/2
};

// Momentum the walls gave the fluid during the last step (Ladd momentum exchange), summed
// over the wall area in a fixed order (rows ascending in z, nodes ascending in x).
struct WallExchange {
  Vec3 top, bottom;
};

enum class ForceMode { none, uniform, field };

class FluidSolver {
 public:
  virtual ~FluidSolver() = default;
  virtual std::string backend() const = 0;
  virtual const Grid& grid() const = 0;

  // Relaxation time: a uniform tau0, or a per-node field (size nodes()).
  virtual void set_uniform_tau(double tau0) = 0;
  virtual void set_tau_field(const std::vector<double>& tau) = 0;
  // Collision operator (default BGK); with TRT, tau is tau+ and Lambda is held fixed.
  virtual void set_collision(const lbm::Collision& c) = 0;
  // Body force per node (Guo forcing): none, one uniform vector, or a field (SoA, 3*nodes()).
  virtual void set_no_force() = 0;
  virtual void set_uniform_force(Vec3 F) = 0;
  virtual void set_force_field(const std::vector<double>& F) = 0;

  // State = post-collision populations f*, SoA (19*nodes()).
  virtual void set_populations(const std::vector<double>& f) = 0;
  virtual void get_populations(std::vector<double>& f) const = 0;
  // The fluid at rest, rho = 1 (f* = the equilibrium at rest, w_i): the state set_populations of
  // equilibrium_populations(rho = 1, u = 0) gives, which is what this default does; the host
  // solvers fill their own array instead, with no temporary (docs/memory.md).
  virtual void set_rest_state();

  // One time step: stream (walls moving at `walls`), then collide.
  virtual void step(const WallSpeeds& walls) = 0;
  virtual WallExchange last_wall_exchange() const = 0;

  // rho (nodes()) and u (SoA, 3*nodes()) at the current time.
  virtual void macroscopic(std::vector<double>& rho, std::vector<double>& u) const = 0;
  // Hint that macroscopic() follows every step (coupled runs): a backend may then compute the
  // fields inside the step while the populations are in registers. Same bits either way.
  virtual void expect_macroscopic_every_step(bool) {}
};

// f*_i = the equilibrium at rest (rho = 1, u = 0) at each of N nodes of an SoA array of 19 N:
// the same bits as equilibrium_populations with rho = 1 and u = 0.
void fill_rest_populations(std::size_t N, double* f);

// Equilibrium populations for given fields (host; used to initialise either backend).
std::vector<double> equilibrium_populations(const Grid& g, const std::vector<double>& rho,
                                            const std::vector<double>& u);

}  // namespace rbc
