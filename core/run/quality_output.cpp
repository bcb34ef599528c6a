// How settled the run is: each column's fluctuation over t >= t_end/2, steady or periodic at
// f_in (core/analysis/signal_quality.hpp); a warning names an observable that swings.
#include <iostream>

#include "core/analysis/csv_table.hpp"
#include "core/run/post_processing.hpp"

namespace rbc::run {

void assess_run_quality(const scene::Scene& s, const std::string& ts_path, RunResult& r) {
  if (r.samples < 8) return;
  const auto table = analysis::CsvTable::read(ts_path);
  std::vector<std::vector<double>> columns;
  for (const auto& name : table.header()) columns.push_back(table.column(name));
  r.quality = analysis::assess_quality(table.header(), columns, s.oscillatory(), s.f_in, 0.5 * s.t_end);
  r.has_quality = true;
  for (const auto& w : r.quality.warnings) std::cerr << "warning: " << w << "\n";
}

}  // namespace rbc::run
