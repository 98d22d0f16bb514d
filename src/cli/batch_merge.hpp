// src/cli/batch_merge.hpp — (internal to the CLI) `certmesh batch --merge`: the summaries of
// the shards of one manifest (--shard K/N, on one machine or many) joined into one table.
//
// Each source is a summary .json file or a folder; a folder gives its summary-shard-*.json
// files when it has any (shards that shared one -o folder), else its summary.json. All must
// come from the same manifest size and the same mesh options, and no input may appear twice.
// Rows are put in manifest order; each row's output path is rewritten relative to OUT. The
// merged table is OUT/summary.{csv,json}, exactly what one unsharded batch would have
// written, save the columns that vary between runs (times, memory).
// Exit: 0 every input of the manifest present and meshed; 1 some failed or missing (named);
// 2 bad sources.
#pragma once

#include <string>
#include <vector>

namespace certmesh::cli {

int merge_summaries(const std::vector<std::string>& sources, const std::string& out, bool quiet);

}  // namespace certmesh::cli
