// certmesh/exact/error.hpp — the error types every module throws, with their data.
//
// InputError: the user's data is wrong (malformed number, zero-length curve, degree
//   mismatch, crossing segments...). The message names what is wrong and where
//   (file, line, curve id, coordinates); the CLI prints it and exits with code 2.
//   The same facts are kept as fields (ErrorSite) for library users: which file and
//   line, which input curves, which point, which option or item.
// LimitError: a configured limit was reached (max points, max elements, depth, time);
//   limit() names the option ("--max-elements"); the CLI exits with code 3.
// Anything else escaping to the CLI is a bug (exit code 4).
#pragma once

#include "certmesh/exact/number.hpp"

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace certmesh {

// Where an input problem is. Every field may be empty; the message says it in words.
struct ErrorSite {
  std::string file;                       // input file name
  std::size_t line = 0;                   // 1-based line in it (0: unknown)
  std::vector<std::size_t> curves;        // input curve indices concerned
  std::optional<std::array<Rational, 2>> point;  // a location in the input's coordinates
  std::string item;                       // an option, SVG element, manifest entry...
};

inline ErrorSite file_site(std::string file, std::size_t line = 0) {
  ErrorSite s;
  s.file = std::move(file);
  s.line = line;
  return s;
}

inline ErrorSite item_site(std::string item, std::string file = {}) {
  ErrorSite s;
  s.file = std::move(file);
  s.item = std::move(item);
  return s;
}

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what, ErrorSite site = {})
      : std::runtime_error(what), site_(std::move(site)) {}
  const ErrorSite& site() const { return site_; }

 private:
  ErrorSite site_;
};

class LimitError : public std::runtime_error {
 public:
  explicit LimitError(const std::string& what, std::string limit = {})
      : std::runtime_error(what), limit_(std::move(limit)) {}
  // The option that sets the limit, e.g. "--max-elements" (empty: an internal cap).
  const std::string& limit() const { return limit_; }

 private:
  std::string limit_;
};

}  // namespace certmesh
