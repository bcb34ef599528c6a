// Column-by-column comparison of two tables (core/analysis/table_comparison.hpp), the engine of
// `rbcrheo compare`. Values are chosen so every expected difference is exact in binary.
#include <gtest/gtest.h>

#include <cmath>

#include "core/analysis/table_comparison.hpp"

namespace rbc::analysis {
namespace {

TEST(TableComparison, EqualTablesAreIdentical) {
  const auto a = CsvTable::parse("t,x\n0,1\n1,nan\n", "a"), b = CsvTable::parse("t,x\n0,1\n1,nan\n", "b");
  const auto c = compare_tables(a, b);
  EXPECT_TRUE(c.identical());  // two NaN count as equal
  EXPECT_EQ(c.max_rel(), 0.0);
  ASSERT_EQ(c.columns.size(), 2u);
  EXPECT_EQ(c.columns[1].first_row, -1);
}

// Column x of b has largest |value| 4, so a difference of 0.5 in row 1 is 0.125 relative.
TEST(TableComparison, DifferencesAreScaledByTheColumnOfB) {
  const auto a = CsvTable::parse("t,x\n0,-4\n1,2.5\n2,1\n", "a"), b = CsvTable::parse("t,x\n0,-4\n1,2\n2,1\n", "b");
  const auto c = compare_tables(a, b);
  EXPECT_FALSE(c.identical());
  EXPECT_EQ(c.columns[0].differing, 0u);
  EXPECT_EQ(c.columns[1].differing, 1u);
  EXPECT_EQ(c.columns[1].first_row, 1);
  EXPECT_EQ(c.columns[1].max_abs, 0.5);
  EXPECT_EQ(c.columns[1].max_rel, 0.125);
  EXPECT_EQ(c.max_rel(), 0.125);
}

TEST(TableComparison, NanAgainstANumberOrOtherShapesAreNotComparable) {
  const auto b = CsvTable::parse("t,x\n0,1\n1,2\n", "b");
  const auto nan = compare_tables(CsvTable::parse("t,x\n0,1\n1,nan\n", "a"), b);
  EXPECT_TRUE(std::isinf(nan.columns[1].max_rel));
  const auto header = compare_tables(CsvTable::parse("t,y\n0,1\n1,2\n", "a"), b);
  EXPECT_FALSE(header.same_header);
  EXPECT_TRUE(std::isinf(header.max_rel()));
  const auto rows = compare_tables(CsvTable::parse("t,x\n0,1\n", "a"), b);
  EXPECT_FALSE(rows.same_rows);
  EXPECT_EQ(rows.rows_a, 1u);
  EXPECT_EQ(rows.rows_b, 2u);
  EXPECT_FALSE(rows.identical());
}

}  // namespace
}  // namespace rbc::analysis
