// test/test_util.hpp — small helpers shared by the doctest suites.
#pragma once

#include "certmesh/exact/error.hpp"

#include <string>

namespace certmesh::test {

// The message of the InputError that f throws ("" when none is thrown).
template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

inline bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace certmesh::test
