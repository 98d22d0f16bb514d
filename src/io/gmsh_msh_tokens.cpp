// Implementation of src/io/gmsh_msh_tokens.hpp.
#include "gmsh_msh_tokens.hpp"

#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"

namespace certmesh::io::msh {

Tokens::Tokens(std::string_view text, const std::string& name) : name_(name) {
  int line = 1;
  std::size_t i = 0;
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (blank(c)) {
      ++i;
    } else {
      std::size_t j = i + 1;
      bool open = false;
      if (c == '"') {  // a quoted name (PhysicalNames) is one token
        while (j < text.size() && text[j] != '"' && text[j] != '\n') ++j;
        open = j == text.size() || text[j] != '"';
        if (!open) ++j;
      } else {
        while (j < text.size() && !blank(text[j]) && text[j] != '\n') ++j;
      }
      tokens_.push_back({text.substr(i, j - i), line, open});
      i = j;
    }
  }
  last_line_ = line;
}

void Tokens::fail_at(int line, const std::string& what) const {
  ErrorSite site;
  site.file = name_;
  site.line = static_cast<std::size_t>(line);
  throw InputError(name_ + ":" + std::to_string(line) + ": " + what, site);
}

const Token& Tokens::next_token(const char* what) {
  if (done()) fail(std::string("unexpected end of file, expected ") + what);
  return tokens_[pos_++];
}

std::size_t Tokens::left_on_line() const {
  if (done()) return 0;
  std::size_t k = pos_;
  while (k < tokens_.size() && tokens_[k].line == tokens_[pos_].line) ++k;
  return k - pos_;
}

std::string Tokens::what_is_next() const {
  if (done()) return "the end of file";
  if (at_section_end()) return "'" + std::string(peek()) + "'";
  const std::size_t k = left_on_line();
  return std::to_string(k) + (k == 1 ? " value" : " values");
}

void Tokens::expect_line_of(std::size_t values, const std::string& what, const std::string& hint) {
  if (done() || at_section_end() || left_on_line() != values)
    fail("expected " + what + ", found " + what_is_next() + hint);
}

std::vector<std::string_view> Tokens::rest_of_line(int line) {
  std::vector<std::string_view> out;
  while (!done() && tokens_[pos_].line == line) out.push_back(tokens_[pos_++].text);
  return out;
}

long long Tokens::integer(const char* what, long long lo, long long hi) {
  const int where = line();
  const std::string_view t = next(what);
  Integer v;
  try {
    v = parse_integer(t);
  } catch (const InputError&) {
    fail_at(where, std::string("expected ") + what + ", found '" + std::string(t) + "'");
  }
  if (v < lo || v > hi) fail_at(where, std::string(what) + " " + std::string(t) + " is out of range");
  return v.convert_to<long long>();
}

Rational Tokens::number(const char* what) {
  const int where = line();
  const std::string_view t = next(what);
  try {
    return parse_rational(t);
  } catch (const InputError& e) {
    fail_at(where, std::string(what) + ": " + e.what());
  }
}

void Tokens::expect(std::string_view word) {
  const int where = line();
  const std::string_view t = next(std::string(word).c_str());
  if (t != word) fail_at(where, "expected " + std::string(word) + ", found '" + std::string(t) + "'");
}

void Tokens::end_of_line(int line, const std::string& what) {
  if (!done() && tokens_[pos_].line == line)
    fail_at(line, what + " has more values than expected ('" + std::string(peek()) + "')");
}

void Tokens::skip_section(std::string_view name) {
  const std::string end = "$End" + std::string(name.substr(1));
  while (!done() && peek() != end) ++pos_;
  expect(end);
}

}  // namespace certmesh::io::msh
