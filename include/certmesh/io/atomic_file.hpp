// certmesh/io/atomic_file.hpp — all-or-nothing output files.
//
// Every writer in certmesh (mesh JSON, MSH, VTU, SVG, Triangle files) goes through
// write_file_atomically so that a failure half-way (an exception from the mesher's
// output code, a full disk) never leaves a truncated file that a later tool could
// mistake for a valid result:
//
//   path.tmp.XXXXXX  --write-->  flush + stream check  --rename-->  path
//          \__ on any failure: removed, error rethrown
//
// The temporary lives in the same directory as `path` so the final rename does not
// cross file systems (rename within one file system replaces the target atomically).
// Path "-" means standard output (no atomicity possible; errors are still reported).
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace certmesh::io {

// Calls `write` with a stream to a fresh temporary file beside `path`, then renames
// it over `path`. I/O failures throw InputError naming `path`; exceptions thrown by
// `write` propagate unchanged after the temporary has been removed.
void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write);

}  // namespace certmesh::io
