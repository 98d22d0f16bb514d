// src/cli/guarded.hpp — the error handling every subcommand shares: usage errors and bad
// input print a message and give exit 2, a reached limit exit 3 (command.hpp exit codes).
// Anything else escapes to main.cpp (internal error, exit 4). `input_prefix` precedes the
// message of bad input: "error: " for most commands; pslg and certify print the message alone.
#pragma once

#include "args.hpp"
#include "command.hpp"

#include "certmesh/exact/error.hpp"

#include <functional>
#include <iostream>

namespace certmesh::cli {

inline int run_guarded(const char* name, const char* usage, const std::function<int()>& body,
                       const char* input_prefix = "error: ") {
  try {
    return body();
  } catch (const UsageError& e) {
    std::cerr << "certmesh " << name << ": " << e.what() << "\n" << usage;
    return kBadInput;
  } catch (const InputError& e) {
    std::cerr << "certmesh " << name << ": " << input_prefix << e.what() << '\n';
    return kBadInput;
  } catch (const LimitError& e) {
    std::cerr << "certmesh " << name << ": limit reached: " << e.what() << '\n';
    return kLimitReached;
  }
}

}  // namespace certmesh::cli
