// certmesh/io/atomic_file.hpp — all-or-nothing output files, and which output paths are legal.
//
// Every writer in certmesh (mesh JSON, MSH, VTU, SVG, Triangle files) goes through
// write_file_atomically so that a failure half-way (an exception from the mesher's
// output code, a full disk, a kill) never leaves a truncated file that a later tool could
// mistake for a valid result, nor a stray temporary:
//
//   Linux (O_TMPFILE):  open(folder, O_TMPFILE)  --write-->  an unnamed file (no name on disk;
//                       a crash or kill -9 frees it with nothing left behind)
//                       --linkat--> the target, when it does not exist (atomic: never half)
//                       --linkat--> .certmesh-XXXXXXXX --rename--> the target, when it does
//   elsewhere, or a file system without O_TMPFILE: a named temporary .certmesh-XXXXXXXX
//                       --write--> --rename--> the target (a kill -9 during the write leaves
//                       that temporary; it is removed on every other failure)
//
// The temporary lives in the target's folder so the final rename does not cross file
// systems (rename within one file system replaces the target atomically). Its name is
// short and fixed in length (18 bytes), so it fits wherever the target's name fits
// (NAME_MAX), whatever the target's name. linkat goes through /proc/self/fd (or
// AT_EMPTY_PATH); if neither works the content is copied to a named temporary. Atomic, not
// durable: there is no fsync, a power cut may still lose the newest file.
//
// Output paths (check_output_path, also run by write_file_atomically before it writes):
//  - "-" is standard output (no atomicity possible; errors are still reported);
//  - a symbolic link is written through: the chain is followed to its final target, the
//    temporary is made beside that target and renamed onto it; the link itself stays;
//  - the final target must be a regular file or not exist; a directory, character or
//    block device, fifo or socket is refused (a rename would replace /dev/null or a pipe
//    by a regular file);
//  - its folder must exist and be writable, its name at most NAME_MAX bytes and its path
//    (and the temporary's) under PATH_MAX (pathconf of the folder).
// A refusal is an InputError naming the path (exit 2), with ErrorSite::file = the path.
// An existing target keeps its permission bits (the new file gets them before it is named);
// a target with several hard links is replaced by a new file (the other links keep the old
// content), as with any rename-based writer.
//
// Several outputs of one command (certmesh mesh -o a.json -o a.msh --stats s.json) appear
// together or not at all: while an OutputGroup is open, each file stays in its temporary
// until commit() names them all; a group left without commit discards them (a rename that
// fails half-way through commit is reported; the files named before it stay).
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace certmesh::io {

// InputError unless `path` may be written by write_file_atomically (rules above). The CLI
// calls it for every output before any work, so a bad -o fails in milliseconds.
void check_output_path(const std::string& path);

// Calls `write` with a stream to a fresh temporary file beside the (resolved) target of
// `path`, then gives it that name. I/O failures throw InputError naming `path`; exceptions
// thrown by `write` propagate unchanged after the temporary has been discarded.
void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write);

// Whether `folder` supports unnamed temporaries (O_TMPFILE); false elsewhere.
bool unnamed_temporaries_supported(const std::string& folder);

struct PendingOutput;  // a written temporary and its target (atomic_file.cpp)

class OutputGroup {
 public:
  OutputGroup();   // one group at a time (std::logic_error otherwise)
  ~OutputGroup();  // discards the temporaries unless committed
  OutputGroup(const OutputGroup&) = delete;
  OutputGroup& operator=(const OutputGroup&) = delete;
  void commit();   // names every temporary as its target; InputError naming a failure
  static bool is_open();

 private:
  friend void write_file_atomically(const std::string&, const std::function<void(std::ostream&)>&);
  std::vector<std::unique_ptr<PendingOutput>> pending_;
};

}  // namespace certmesh::io
