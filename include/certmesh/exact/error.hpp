// certmesh/exact/error.hpp — the error types every module throws.
//
// InputError: the user's data is wrong (malformed number, zero-length curve, degree
//   mismatch, crossing segments...). The message names what is wrong and where
//   (file, line, curve id, coordinates); the CLI prints it and exits with code 2.
// LimitError: a configured limit was reached (max points, max elements, depth);
//   the CLI exits with code 3.
// Anything else escaping to the CLI is a bug (exit code 4).
#pragma once

#include <stdexcept>
#include <string>

namespace certmesh {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct LimitError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace certmesh
