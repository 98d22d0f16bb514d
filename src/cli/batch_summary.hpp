// src/cli/batch_summary.hpp — (internal to the CLI) the table of `certmesh batch`: one row
// per input, the per-input records that make a batch resumable, and the summary files.
//
// Files (DIR is the batch's -o folder):
//   DIR/summary.json   {"format": "certmesh-batch-summary", "version": 1, "manifest": ...,
//                       "options": "--mu=5 ...", "inputs": N (in the whole manifest),
//                       "shard": "K/N", "rows": [ one row per line, by manifest index ]}
//   DIR/summary.csv    the same rows, a header line first; bounds as 6-digit decimals, the
//                      exact values are in the JSON; a failed input leaves its counts empty
//   DIR/summary-shard-K-of-N.{json,csv}   the same for one shard (--shard K/N, N > 1)
//   DIR/.certmesh-batch/NAME.row.json     {"options": ..., "row": {...}}, written when the
//                      input's `mesh` run has ended; a later batch with the same options
//                      reuses it when DIR/NAME.json still holds a mesh of the same input
//
// Row columns, in this order (JSON keys; the CSV header says ms_1 for "timings": {"1": ...}):
//   index input name exit message resumed output input_sha256 | elements corner
//   sharp_corner curve free (elements by tag) curve_envelopes corner_envelopes (after step 2)
//   min_sj max_mips max_mips_sharp_corners max_bits | ms (validate
//   1 2a_d 2b 2e 3_cdt 3_refine 4_warp total: pipeline::StepTimes of the run) wall_ms
//   peak_rss_kib
// The last eleven are the only columns that vary between runs of the same input: they come
// last in each CSV line and each JSON row, so that tests and scripts can cut them off.
// `output` is the mesh's path relative to the folder of the summary that holds the row.
#pragma once

#include "certmesh/exact/number.hpp"
#include "certmesh/io/json.hpp"

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace certmesh::cli {

inline constexpr std::array<const char*, 9> kStepTimeKeys{"validate", "1", "2a_d", "2b", "2e", "3_cdt",
                                                         "3_refine", "4_warp", "total"};

struct BatchRow {
  std::size_t index = 0;
  std::string input, name;
  int exit = 0;
  std::string message;
  bool resumed = false;
  std::string output;  // empty when no mesh was written
  std::string input_sha256;
  // from the mesh run's --stats (absent when it failed)
  bool has_stats = false;
  long long elements = 0, corner = 0, sharp_corner = 0, curve = 0, free = 0, max_bits = 0;
  long long curve_envelopes = 0, corner_envelopes = 0;
  std::optional<Rational> min_sj, max_mips, max_mips_sharp_corners;
  std::array<long long, kStepTimeKeys.size()> ms{};
  long long wall_ms = 0, peak_rss_kib = 0;
};

struct BatchSummary {
  std::string manifest, options, shard = "1/1";
  std::size_t inputs = 0;  // in the whole manifest
  std::vector<BatchRow> rows;
};

// Fills the stats fields from the JSON that `certmesh mesh --stats` wrote.
void read_mesh_stats(BatchRow& row, const std::string& stats_path);

std::string row_json(const BatchRow& row);
BatchRow parse_row(const io::JsonValue& v, const std::string& source);

// The per-input record; read_row_record gives nothing when the file is missing, unreadable
// or was written with other options (the input is then meshed again).
void write_row_record(const std::string& path, const std::string& options, const BatchRow& row);
std::optional<BatchRow> read_row_record(const std::string& path, const std::string& options);

// DIR/summary.{json,csv} (or the shard's names), both or neither (io::OutputGroup).
std::string summary_stem(const std::string& shard);  // "summary" or "summary-shard-K-of-N"
void write_summary(const std::string& dir, const BatchSummary& s);
BatchSummary read_summary(const std::string& path);

}  // namespace certmesh::cli
