// phi_y.csv and the cell-depleted layer over t >= t_end/2 (core/cells/wall_layer.hpp).
#include <sstream>

#include "core/io/atomic_file.hpp"
#include "core/run/post_processing.hpp"

namespace rbc::run {

void write_wall_layer(const cells::WallLayer& layer, const Grid& g, const std::string& out_dir, RunResult& r) {
  if (layer.samples() == 0) return;
  std::ostringstream pf;
  pf.precision(10);
  pf << "y,phi_y,phi_y_std\n";  // y in a0 from the mid-plane; time mean and std over the window
  const auto y = layer.y_a0(), m = layer.phi_mean(), sd = layer.phi_std();
  for (int j = 0; j < g.ny; ++j) pf << y[j] << "," << m[j] << "," << sd[j] << "\n";
  io::write_file_atomic(out_dir + "/phi_y.csv", pf.str());
  r.has_wall_layer = true;
  r.layer_samples = layer.samples();
  r.cdpl = layer.cdpl();
  r.cdpl_std = layer.cdpl_std();
  r.dy_max = layer.dy_max();
  r.phi_gap = layer.volume_fraction();
}

}  // namespace rbc::run
