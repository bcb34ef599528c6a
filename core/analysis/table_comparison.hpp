#pragma once
// Column-by-column comparison of two numeric CSV tables with the same header, e.g. the
// timeseries.csv of a reference run and of a GPU run (`rbcrheo compare`, docs/gpu.md). For each
// column: how many values differ, the largest |a - b|, the largest |a - b| relative to the
// column's largest |b| (the scale the GPU tests use), and the first row that differs. Two NaN
// count as equal; a NaN against a number differs with an infinite difference.
#include <cstddef>
#include <string>
#include <vector>

#include "core/analysis/csv_table.hpp"

namespace rbc::analysis {

struct ColumnDifference {
  std::string name;
  std::size_t differing = 0;
  double max_abs = 0, max_rel = 0;
  long long first_row = -1;  // 0-based data row, -1 if none differs
};

struct TableComparison {
  bool same_header = true, same_rows = true;
  std::size_t rows_a = 0, rows_b = 0;
  std::vector<ColumnDifference> columns;  // only when header and rows agree
  double max_rel() const;                 // over the columns; infinite if not comparable
  bool identical() const;                 // same shape and every value equal
};

TableComparison compare_tables(const CsvTable& a, const CsvTable& b);

}  // namespace rbc::analysis
