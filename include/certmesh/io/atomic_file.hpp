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
// Several outputs of one command (certmesh mesh -o a.json -o a.msh --stats s.json) appear
// together or not at all: while an OutputGroup is open, each file stays in its temporary
// until commit() renames them all; a group left without commit removes them (a rename that
// fails half-way through commit is reported; the files renamed before it stay).
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace certmesh::io {

// Calls `write` with a stream to a fresh temporary file beside `path`, then renames
// it over `path`. I/O failures throw InputError naming `path`; exceptions thrown by
// `write` propagate unchanged after the temporary has been removed.
void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write);

class OutputGroup {
 public:
  OutputGroup();   // one group at a time (std::logic_error otherwise)
  ~OutputGroup();  // removes the temporaries unless committed
  OutputGroup(const OutputGroup&) = delete;
  OutputGroup& operator=(const OutputGroup&) = delete;
  void commit();   // renames every temporary over its target; InputError naming a failure

 private:
  friend void write_file_atomically(const std::string&, const std::function<void(std::ostream&)>&);
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> pending_;  // temporary, target
};

}  // namespace certmesh::io
