// test/fuzz/fuzz_common.hpp — what every fuzz target shares.
//
// The rule of the CLI (README exit codes): bad input is an InputError (exit 2), a reached
// limit a LimitError (exit 3); anything else escaping a reader or the mesher is a bug
// (exit 4). So a target catches exactly these two and lets everything else crash, and a
// property that fails calls fuzz_fail, which aborts with a message: libFuzzer saves the
// input as crash-<sha1> in either case.
#pragma once

#include "certmesh/exact/error.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace certmesh::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

[[noreturn]] inline void fuzz_fail(const char* what) {
  std::fprintf(stderr, "fuzz property violated: %s\n", what);
  std::abort();
}

// Runs f; InputError and LimitError are the documented refusals, anything else propagates.
template <class F>
void refusals_allowed(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  } catch (const LimitError&) {
  }
}

}  // namespace certmesh::fuzz
