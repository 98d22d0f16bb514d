// Implementation of certmesh/io/json.hpp: recursive descent with a depth bound.
#include "certmesh/io/json.hpp"

#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/io/read_file.hpp"

#include <utility>

namespace certmesh::io {

JsonValue::JsonValue() = default;
JsonValue::~JsonValue() = default;
JsonValue::JsonValue(const JsonValue&) = default;
JsonValue::JsonValue(JsonValue&&) noexcept = default;
JsonValue& JsonValue::operator=(const JsonValue&) = default;
JsonValue& JsonValue::operator=(JsonValue&&) noexcept = default;

const JsonValue* JsonValue::find(std::string_view key) const {
  if (kind != Kind::Object) return nullptr;
  for (const auto& [name, value] : members)
    if (name == key) return &value;
  return nullptr;
}

const char* kind_name(JsonValue::Kind kind) {
  switch (kind) {
    case JsonValue::Kind::Null: return "null";
    case JsonValue::Kind::Boolean: return "true/false";
    case JsonValue::Kind::Number: return "number";
    case JsonValue::Kind::String: return "string";
    case JsonValue::Kind::Array: return "array";
    case JsonValue::Kind::Object: return "object";
  }
  return "value";
}

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

class Parser {
 public:
  Parser(std::string_view text, const std::string& name) : s_(text), name_(name) {}

  JsonValue document() {
    if (s_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // UTF-8 byte order mark (header)
    skip_space();
    JsonValue v = value(0);
    skip_space();
    if (pos_ != s_.size()) fail("expected end of document after the top-level value");
    return v;
  }

 private:
  std::string_view s_;
  const std::string& name_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;

  [[noreturn]] void fail(const std::string& what) const {
    std::string found;
    if (pos_ >= s_.size()) {
      found = "end of file";
    } else if (pos_ == 0 && (s_.substr(0, 2) == "\xFF\xFE" || s_.substr(0, 2) == "\xFE\xFF")) {
      found = "a UTF-16 byte order mark (save the file as UTF-8)";
    } else {
      const unsigned char c = static_cast<unsigned char>(s_[pos_]);
      if (c >= 0x20 && c < 0x7f) found = std::string("'") + s_[pos_] + "'";
      else found = "byte " + std::to_string(c);
    }
    throw InputError(name_ + ":" + std::to_string(line_) + ":" + std::to_string(column_) +
                     ": " + what + ", found " + found, ErrorSite{name_, static_cast<std::size_t>(line_), {}, {}, {}});
  }

  bool at_end() const { return pos_ >= s_.size(); }
  char peek() const { return at_end() ? '\0' : s_[pos_]; }

  void advance() {
    if (s_[pos_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++pos_;
  }

  void skip_space() {
    while (!at_end()) {
      const char c = s_[pos_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') advance();
      else break;
    }
  }

  void expect_word(std::string_view word) {
    for (char c : word) {
      if (peek() != c) fail("expected '" + std::string(word) + "'");
      advance();
    }
  }

  JsonValue value(int depth) {
    if (depth > kMaxJsonDepth)
      fail("nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    JsonValue v;
    v.line = line_;
    v.column = column_;
    const char c = peek();
    if (c == '{') {
      v.kind = JsonValue::Kind::Object;
      object_body(v, depth);
    } else if (c == '[') {
      v.kind = JsonValue::Kind::Array;
      array_body(v, depth);
    } else if (c == '"') {
      v.kind = JsonValue::Kind::String;
      v.text = string_literal();
    } else if (c == '-' || is_digit(c)) {
      v.kind = JsonValue::Kind::Number;
      v.text = number_literal();
    } else if (c == 't') {
      expect_word("true");
      v.kind = JsonValue::Kind::Boolean;
      v.boolean = true;
    } else if (c == 'f') {
      expect_word("false");
      v.kind = JsonValue::Kind::Boolean;
    } else if (c == 'n') {
      expect_word("null");
    } else if (c == 'N' || c == 'I') {
      fail("expected a JSON value (NaN and Infinity are not JSON numbers)");
    } else {
      fail("expected a JSON value");
    }
    return v;
  }

  void object_body(JsonValue& v, int depth) {
    advance();  // '{'
    skip_space();
    if (peek() == '}') {
      advance();
      return;
    }
    for (;;) {
      skip_space();
      if (peek() != '"') fail("expected a quoted member name");
      const int key_line = line_, key_column = column_;
      std::string key = string_literal();
      if (v.find(key) != nullptr) {
        throw InputError(name_ + ":" + std::to_string(key_line) + ":" + std::to_string(key_column) +
                             ": duplicate member name " + json_quote(key),
                         ErrorSite{name_, static_cast<std::size_t>(key_line), {}, {}, {}});
      }
      skip_space();
      if (peek() != ':') fail("expected ':' after member name");
      advance();
      skip_space();
      JsonValue member = value(depth + 1);
      v.members.emplace_back(std::move(key), std::move(member));
      skip_space();
      if (peek() == ',') {
        advance();
        continue;
      }
      if (peek() == '}') {
        advance();
        return;
      }
      fail("expected ',' or '}' in object");
    }
  }

  void array_body(JsonValue& v, int depth) {
    advance();  // '['
    skip_space();
    if (peek() == ']') {
      advance();
      return;
    }
    for (;;) {
      skip_space();
      v.items.push_back(value(depth + 1));
      skip_space();
      if (peek() == ',') {
        advance();
        continue;
      }
      if (peek() == ']') {
        advance();
        return;
      }
      fail("expected ',' or ']' in array");
    }
  }

  std::string number_literal() {
    const std::size_t start = pos_;
    if (peek() == '-') advance();
    if (peek() == '0') {
      advance();
      if (is_digit(peek())) fail("expected no leading zero in a number");
    } else if (is_digit(peek())) {
      while (is_digit(peek())) advance();
    } else {
      fail("expected a digit in a number");
    }
    if (peek() == '.') {
      advance();
      if (!is_digit(peek())) fail("expected a digit after the decimal point");
      while (is_digit(peek())) advance();
    }
    if (peek() == 'e' || peek() == 'E') {
      advance();
      if (peek() == '+' || peek() == '-') advance();
      if (!is_digit(peek())) fail("expected a digit in the exponent");
      while (is_digit(peek())) advance();
    }
    return std::string(s_.substr(start, pos_ - start));
  }

  unsigned hex4() {
    unsigned code = 0;
    for (int k = 0; k < 4; ++k) {
      const char c = peek();
      unsigned d;
      if (c >= '0' && c <= '9') d = static_cast<unsigned>(c - '0');
      else if (c >= 'a' && c <= 'f') d = static_cast<unsigned>(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F') d = static_cast<unsigned>(c - 'A' + 10);
      else fail("expected 4 hexadecimal digits after \\u");
      code = code * 16 + d;
      advance();
    }
    return code;
  }

  static void append_utf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  std::string string_literal() {
    advance();  // opening quote
    std::string out;
    for (;;) {
      if (at_end()) fail("expected '\"' closing the string");
      const char c = s_[pos_];
      if (c == '"') {
        advance();
        return out;
      }
      if (static_cast<unsigned char>(c) < 0x20) fail("expected no raw control character in a string");
      if (c != '\\') {
        out += c;
        advance();
        continue;
      }
      advance();
      const char e = peek();
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          advance();
          unsigned cp = hex4();
          if (cp >= 0xD800 && cp < 0xDC00) {
            if (peek() != '\\') fail("expected a low surrogate \\u escape");
            advance();
            if (peek() != 'u') fail("expected a low surrogate \\u escape");
            advance();
            const unsigned low = hex4();
            if (low < 0xDC00 || low >= 0xE000) fail("expected a low surrogate \\u escape");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
          } else if (cp >= 0xDC00 && cp < 0xE000) {
            fail("expected no unpaired low surrogate");
          }
          append_utf8(out, cp);
          continue;  // hex4 already advanced
        }
        default: fail("expected a valid escape character after '\\'");
      }
      advance();
    }
  }
};

}  // namespace

JsonValue parse_json(std::string_view text, const std::string& source_name) {
  return Parser(text, source_name).document();
}

JsonValue read_json_file(const std::string& path) {
  return parse_json(read_file_bytes(path), path);
}

std::string json_location(const std::string& source_name, const JsonValue& value) {
  return source_name + ":" + std::to_string(value.line) + ":" + std::to_string(value.column) +
         ": ";
}

InputError json_error(const std::string& source_name, const JsonValue& value, const std::string& message,
                      std::vector<std::size_t> curves) {
  return InputError(json_location(source_name, value) + message,
                    ErrorSite{source_name, static_cast<std::size_t>(value.line), std::move(curves), {}, {}});
}

namespace {

// parse_rational with the value's location put in front of its InputError or LimitError.
Rational located_rational(const JsonValue& value, const std::string& source_name, const std::string& what,
                          std::size_t max_bits) {
  try {
    return parse_rational(value.text, max_bits);
  } catch (const InputError& e) {
    throw json_error(source_name, value, what + ": " + e.what());
  } catch (const LimitError& e) {
    throw LimitError(json_location(source_name, value) + what + ": " + e.what(), e.limit());
  }
}

}  // namespace

Rational json_rational(const JsonValue& value, const std::string& source_name,
                       const std::string& what, std::size_t max_bits) {
  if (value.is_number() || value.is_string()) return located_rational(value, source_name, what, max_bits);
  throw json_error(source_name, value, what + ": expected a number or a \"p/q\" string, found " +
                                           kind_name(value.kind));
}

long long json_integer(const JsonValue& value, const std::string& source_name,
                       const std::string& what, long long lo, long long hi) {
  const std::string range = "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!value.is_number())
    throw json_error(source_name, value, what + ": expected an integer, found " + kind_name(value.kind));
  Rational r;
  try {
    r = located_rational(value, source_name, what, 128);  // beyond 128 bits it is out of range anyway
  } catch (const LimitError&) {
    throw json_error(source_name, value, what + ": " + range + ", found a number of more than 128 bits");
  }
  if (denominator_of(r) != 1 || r < Rational(lo) || r > Rational(hi))
    throw json_error(source_name, value, what + ": " + range + ", found " + shorten_for_message(value.text));
  return numerator_of(r).convert_to<long long>();
}

const JsonValue& json_required(const JsonValue& object, std::string_view key,
                               const std::string& source_name, const std::string& what) {
  if (!object.is_object())
    throw json_error(source_name, object, what + ": expected an object, found " + kind_name(object.kind));
  const JsonValue* v = object.find(key);
  if (v == nullptr) throw json_error(source_name, object, what + ": missing member " + json_quote(key));
  return *v;
}

std::string json_quote(std::string_view s) {
  static const char hex[] = "0123456789abcdef";
  std::string out;
  out.reserve(s.size() + 2);
  out += '"';
  for (char c : s) {
    const unsigned char u = static_cast<unsigned char>(c);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      default:
        if (u < 0x20) {
          out += "\\u00";
          out += hex[u >> 4];
          out += hex[u & 15];
        } else {
          out += c;
        }
    }
  }
  out += '"';
  return out;
}

}  // namespace certmesh::io
