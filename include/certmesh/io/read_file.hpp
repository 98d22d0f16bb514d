// certmesh/io/read_file.hpp — the whole content of an input file, with a clear error.
//
// Readers parse from memory (so they can name line and column and be tested on strings);
// this is the one place that turns a path into bytes.
#pragma once

#include <string>

namespace certmesh::io {

// The file's bytes; InputError naming `path` when it cannot be opened or read.
std::string read_file_bytes(const std::string& path);

}  // namespace certmesh::io
