// src/cli/output_paths.hpp — (internal to the CLI) every output of a command is checked
// before any work: no two outputs may be the same file (also through different spellings
// or symlinks; "-", standard output, at most once), and each path must be writable as a
// regular file (io/atomic_file.hpp check_output_path: no device, fifo, socket or folder,
// an existing folder, names within the file system's limits). UsageError or InputError
// naming the path.
#pragma once

#include <string>
#include <vector>

namespace certmesh::cli {

void check_outputs(const std::vector<std::string>& paths);

}  // namespace certmesh::cli
