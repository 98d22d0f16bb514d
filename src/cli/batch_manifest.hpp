// src/cli/batch_manifest.hpp — (internal to the CLI) the inputs of `certmesh batch` and its
// output folder.
//
// A manifest is a text file with one input path per line, relative to the manifest's own
// folder (absolute paths as they are); blank lines and lines whose first non-blank character
// is '#' are skipped; surrounding blanks are trimmed. A folder instead of a file means every
// .json and .svg file in it, sorted by name. Input k (1-based, in that order) is meshed to
// DIR/<name>.json, <name> being the file name without its extension.
//
// Everything is checked before any work, and every bad line is reported (not only the first),
// as "MANIFEST:LINE: ...": a missing or unreadable file, a folder, two inputs with the same
// output name, a name that would overwrite the summaries ("summary..."), an output that would
// be the input itself. The output folder is created when missing and must be writable; its
// work folder DIR/.certmesh-batch/ holds one record per input (batch_summary.hpp) and the
// log of each `mesh` run.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace certmesh::cli {

struct BatchInput {
  std::size_t index = 0;  // 1-based position among the manifest's inputs
  std::string listed;     // as the manifest names it (the file name, for a folder)
  std::string path;       // what `certmesh mesh` is given
  std::string name;       // output DIR/<name>.json
  std::string sha256;     // of the file's bytes when the manifest was read
  std::size_t line = 0;   // line in the manifest (0 for a folder)
};

struct Manifest {
  std::string source;  // the manifest's path as given
  std::vector<BatchInput> inputs;
};

// "DIR/.certmesh-batch" — records and logs of each input.
std::string batch_work_folder(const std::string& out_dir);

// Creates DIR and its work folder when missing and checks that a file can be created in
// both; InputError "-o DIR: ..." otherwise.
void prepare_output_folder(const std::string& out_dir);

// Reads and checks the manifest (see above); one InputError listing every bad line.
Manifest read_manifest(const std::string& path, const std::string& out_dir);

}  // namespace certmesh::cli
