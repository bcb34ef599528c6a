#include "core/analysis/table_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rbc::analysis {

double TableComparison::max_rel() const {
  if (!same_header || !same_rows) return std::numeric_limits<double>::infinity();
  double m = 0;
  for (const auto& c : columns) m = std::max(m, c.max_rel);
  return m;
}

bool TableComparison::identical() const {
  if (!same_header || !same_rows) return false;
  for (const auto& c : columns)
    if (c.differing) return false;
  return true;
}

TableComparison compare_tables(const CsvTable& a, const CsvTable& b) {
  TableComparison r;
  r.rows_a = a.rows();
  r.rows_b = b.rows();
  r.same_header = a.header() == b.header();
  r.same_rows = r.rows_a == r.rows_b;
  if (!r.same_header || !r.same_rows) return r;
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& name : a.header()) {
    const auto &x = a.column(name), &y = b.column(name);
    ColumnDifference c;
    c.name = name;
    double scale = 0;
    for (double v : y)
      if (std::isfinite(v)) scale = std::max(scale, std::fabs(v));
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (x[i] == y[i] || (std::isnan(x[i]) && std::isnan(y[i]))) continue;
      const double d = (std::isfinite(x[i]) && std::isfinite(y[i])) ? std::fabs(x[i] - y[i]) : inf;
      if (c.differing++ == 0) c.first_row = static_cast<long long>(i);
      c.max_abs = std::max(c.max_abs, d);
      c.max_rel = std::max(c.max_rel, scale > 0 ? d / scale : inf);
    }
    r.columns.push_back(c);
  }
  return r;
}

}  // namespace rbc::analysis
