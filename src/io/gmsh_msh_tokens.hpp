// src/io/gmsh_msh_tokens.hpp (private to io) — the token stream of the MSH reader
// (gmsh_msh_read.cpp): whitespace-separated tokens with their line numbers, a quoted name
// as one token, and the checks that make wrong counts in MSH headers show as such (each
// item alone on its line, as Gmsh writes them). Errors are InputError "FILE:LINE: ...".
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "certmesh/exact/number.hpp"

namespace certmesh::io::msh {

struct Token {
  std::string_view text;
  int line;
  bool open_quote;  // a '"' without its closing '"' on the same line
};

class Tokens {
 public:
  Tokens(std::string_view text, const std::string& name);

  bool done() const { return pos_ >= tokens_.size(); }
  int line() const { return done() ? last_line_ : tokens_[pos_].line; }
  const std::string& name() const { return name_; }

  [[noreturn]] void fail(const std::string& what) const { fail_at(line(), what); }
  [[noreturn]] void fail_at(int line, const std::string& what) const;

  const Token& next_token(const char* what);
  std::string_view next(const char* what) { return next_token(what).text; }
  std::string_view peek() const { return done() ? std::string_view() : tokens_[pos_].text; }
  bool at_section_end() const { return !done() && !peek().empty() && peek()[0] == '$'; }
  // Tokens left on the line of the next token.
  std::size_t left_on_line() const;
  // What the next line holds, for messages: "the end of file", "'$EndNodes'", "2 values".
  std::string what_is_next() const;
  // The next line must hold exactly `values` values (one item as Gmsh writes it).
  void expect_line_of(std::size_t values, const std::string& what, const std::string& hint);
  // Consumes the rest of the given line (element node lists).
  std::vector<std::string_view> rest_of_line(int line);
  long long integer(const char* what, long long lo = std::numeric_limits<long long>::min(),
                    long long hi = std::numeric_limits<long long>::max());
  Rational number(const char* what);
  void expect(std::string_view word);
  // The given line must end here (a header read in full).
  void end_of_line(int line, const std::string& what);
  void skip_section(std::string_view name);

 private:
  std::string name_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  int last_line_ = 1;
};

}  // namespace certmesh::io::msh
