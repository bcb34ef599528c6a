// `rbcrheo compare A B`: do two runs agree? For run directories, timeseries.csv and, where
// either run has them, phi_y.csv and profile.csv are compared column by column
// (core/analysis/table_comparison.hpp); two CSV files are compared directly. Exit 0 when every
// column's largest difference relative to its scale is <= --tolerance (default 0: equal values),
// 1 when not, 2 for bad input. Meant for GPU-against-reference runs (docs/gpu.md).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "core/analysis/table_comparison.hpp"
#include "core/input_error.hpp"
#include "core/io/json_writer.hpp"

namespace rbc::app {

namespace {

namespace fs = std::filesystem;
namespace an = rbc::analysis;

struct CompareOptions {
  std::string a, b;
  double tolerance = 0.0;
  bool json = false;
};

struct FileResult {
  std::string name;
  bool present_a = true, present_b = true;
  an::TableComparison cmp;
  bool ok(double tol) const { return present_a && present_b && cmp.max_rel() <= tol; }
};

// The files to compare: a run directory's tables (timeseries.csv required), or two CSV files.
std::vector<FileResult> compare_paths(const CompareOptions& o) {
  for (const auto& p : {o.a, o.b})
    if (!fs::exists(p)) throw InputError("compare: no such run directory or CSV file: '" + p + "'");
  const bool dir_a = fs::is_directory(o.a), dir_b = fs::is_directory(o.b);
  if (dir_a != dir_b) throw InputError("compare: give two run directories or two CSV files, not one of each");
  std::vector<FileResult> out;
  if (!dir_a) {
    out.push_back({fs::path(o.a).filename().string(), true, true,
                   an::compare_tables(an::CsvTable::read(o.a), an::CsvTable::read(o.b))});
    return out;
  }
  for (const char* f : {"timeseries.csv", "phi_y.csv", "profile.csv"}) {
    const fs::path pa = fs::path(o.a) / f, pb = fs::path(o.b) / f;
    FileResult r{f, fs::exists(pa), fs::exists(pb), {}};
    if (std::string(f) == "timeseries.csv" && !(r.present_a && r.present_b))
      throw InputError("compare: " + (r.present_a ? pb : pa).string() + " missing (not a run directory?)");
    if (!r.present_a && !r.present_b) continue;
    if (r.present_a && r.present_b) r.cmp = an::compare_tables(an::CsvTable::read(pa.string()), an::CsvTable::read(pb.string()));
    out.push_back(r);
  }
  return out;
}

void print_json(const CompareOptions& o, const std::vector<FileResult>& files, bool ok) {
  io::JsonWriter j;
  j.begin_object();
  j.field("a", o.a).field("b", o.b).field("tolerance", o.tolerance).field("within_tolerance", ok);
  j.key("files").begin_array();
  for (const auto& f : files) {
    j.begin_object();
    j.field("file", f.name).field("present_a", f.present_a).field("present_b", f.present_b);
    const bool both = f.present_a && f.present_b;
    j.field("identical", both && f.cmp.identical()).field("same_header", both && f.cmp.same_header);
    j.field("rows_a", static_cast<long long>(f.cmp.rows_a)).field("rows_b", static_cast<long long>(f.cmp.rows_b));
    j.field("max_rel", f.cmp.max_rel());  // null when not comparable
    j.key("columns").begin_array();
    for (const auto& c : f.cmp.columns) {
      j.begin_object();
      j.field("name", c.name).field("differing", static_cast<long long>(c.differing));
      j.field("max_abs", c.max_abs).field("max_rel", c.max_rel).field("first_row", c.first_row);
      j.end_object();
    }
    j.end_array();
    j.end_object();
  }
  j.end_array();
  j.end_object();
  std::cout << j.str() << "\n";
}

void print_table(const CompareOptions& o, const std::vector<FileResult>& files, bool ok) {
  std::printf("compare %s\n     vs %s  (tolerance %g relative to each column's largest |value|)\n", o.a.c_str(),
              o.b.c_str(), o.tolerance);
  for (const auto& f : files) {
    if (!f.present_a || !f.present_b) {
      std::printf("  %-15s only in %s\n", f.name.c_str(), f.present_a ? "A" : "B");
      continue;
    }
    if (!f.cmp.same_header || !f.cmp.same_rows) {
      std::printf("  %-15s %s (rows %zu vs %zu)\n", f.name.c_str(),
                  f.cmp.same_header ? "different row counts" : "different headers", f.cmp.rows_a, f.cmp.rows_b);
      continue;
    }
    std::printf("  %-15s %zu rows: %s\n", f.name.c_str(), f.cmp.rows_a,
                f.cmp.identical() ? "identical" : "values differ");
    if (f.cmp.identical()) continue;
    std::printf("    %-14s %9s %12s %12s %9s\n", "column", "differing", "max |a-b|", "max rel", "first row");
    for (const auto& c : f.cmp.columns)
      if (c.differing)
        std::printf("    %-14s %9zu %12.3e %12.3e %9lld\n", c.name.c_str(), c.differing, c.max_abs, c.max_rel,
                    c.first_row);
  }
  std::printf("%s\n", ok ? "within tolerance" : "NOT within tolerance");
}

int run_compare(const CompareOptions& o) {
  if (!(o.tolerance >= 0.0) || !std::isfinite(o.tolerance))
    throw InputError("--tolerance: value " + std::to_string(o.tolerance) + " is out of range; allowed >= 0");
  const auto files = compare_paths(o);
  bool ok = true;
  for (const auto& f : files) ok = ok && f.ok(o.tolerance);
  if (o.json)
    print_json(o, files, ok);
  else
    print_table(o, files, ok);
  return ok ? 0 : 1;
}

}  // namespace

Command add_compare_command(CLI::App& root) {
  auto opts = std::make_shared<CompareOptions>();
  CLI::App* app = root.add_subcommand(
      "compare", "compare two runs (timeseries.csv, phi_y.csv, profile.csv) or two CSV files column by column");
  app->add_option("a", opts->a, "run directory or CSV file")->required();
  app->add_option("b", opts->b, "run directory or CSV file (the reference: its columns set the scale)")->required();
  app->add_option("--tolerance", opts->tolerance,
                  "largest allowed |a - b| / max|b| per column (0: values must be equal)")
      ->capture_default_str();
  app->add_flag("--json", opts->json, "print one JSON object");
  return {app, [opts] { return run_compare(*opts); }};
}

}  // namespace rbc::app
