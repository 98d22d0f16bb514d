// certmesh/io/json.hpp — a small strict JSON reader and the string escaping of our writers.
//
// Why our own: certmesh reads numbers exactly as written (FORMATS.md: "0.1" is 1/10), so a
// number value keeps its source text untouched; the text is then read exactly with
// parse_rational (exact/decimal.hpp). Nothing is ever converted through binary fractions.
//
// Conventions
//  - Strict RFC 8259: no comments, no trailing commas, no NaN/Infinity, no leading zeros,
//    no duplicate object keys, one top-level value then only whitespace.
//  - Objects keep their members in file order (messages and round trips stay stable).
//  - Every value records the 1-based line and column of its first character.
//  - Errors are InputError "NAME:LINE:COLUMN: expected ..., found ...".
//  - Nesting deeper than kMaxJsonDepth is an InputError (bounded stack on hostile input).
//  - A UTF-8 byte order mark (EF BB BF) at the very start is skipped, as most JSON tools do
//    (RFC 8259 Sec. 8.1 lets a parser ignore it); columns on line 1 count from after it.
//    A UTF-16 byte order mark is refused with that name (save the file as UTF-8).
//  - Messages never carry raw control bytes: a decoded string shown in a message goes
//    through json_quote ("\u0000" stays visible; a NUL would end the C string of what()).
//  - Every InputError carries ErrorSite{file, line}; numbers over the bit limit
//    (exact/decimal.hpp, --max-bits) are LimitErrors with the same "NAME:LINE:COLUMN: " prefix.
#pragma once

#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/exact/number.hpp"

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace certmesh::io {

inline constexpr int kMaxJsonDepth = 256;

struct JsonValue {
  enum class Kind { Null, Boolean, Number, String, Array, Object };

  Kind kind = Kind::Null;
  bool boolean = false;
  std::string text;  // Number: the source text; String: the decoded UTF-8 contents
  std::vector<JsonValue> items;                             // Array
  std::vector<std::pair<std::string, JsonValue>> members;   // Object, file order
  int line = 0;
  int column = 0;

  // Defined in json.cpp, where JsonValue is complete: std::pair<std::string, JsonValue>
  // needs that (clang with libstdc++ refuses the implicit members here).
  JsonValue();
  ~JsonValue();
  JsonValue(const JsonValue&);
  JsonValue(JsonValue&&) noexcept;
  JsonValue& operator=(const JsonValue&);
  JsonValue& operator=(JsonValue&&) noexcept;

  bool is_null() const { return kind == Kind::Null; }
  bool is_number() const { return kind == Kind::Number; }
  bool is_string() const { return kind == Kind::String; }
  bool is_array() const { return kind == Kind::Array; }
  bool is_object() const { return kind == Kind::Object; }

  // The member named `key` of an object, or nullptr (also for non-objects).
  const JsonValue* find(std::string_view key) const;
};

// "null", "true/false", "number", "string", "array", "object".
const char* kind_name(JsonValue::Kind kind);

// Parses a whole document; `source_name` prefixes every error message.
JsonValue parse_json(std::string_view text, const std::string& source_name);

// Reads and parses a file (InputError naming the path when it cannot be read).
JsonValue read_json_file(const std::string& path);

// "NAME:LINE:COLUMN: " for messages about a value of a parsed document.
std::string json_location(const std::string& source_name, const JsonValue& value);

// An InputError "NAME:LINE:COLUMN: MESSAGE" with site {source_name, value's line, curves}.
InputError json_error(const std::string& source_name, const JsonValue& value, const std::string& message,
                      std::vector<std::size_t> curves = {});

// An exact number from a JSON number or a string "p", "p/q" or decimal; anything else is
// an InputError naming `what` and the location; over max_bits a LimitError (--max-bits).
Rational json_rational(const JsonValue& value, const std::string& source_name,
                       const std::string& what, std::size_t max_bits = kDefaultMaxBits);

// A JSON number that is an integer in [lo, hi] (InputError otherwise).
long long json_integer(const JsonValue& value, const std::string& source_name,
                       const std::string& what, long long lo, long long hi);

// The member `key` of object `object`, which must exist (InputError naming `what` otherwise).
const JsonValue& json_required(const JsonValue& object, std::string_view key,
                               const std::string& source_name, const std::string& what);

// `s` as a JSON string literal with quotes; escapes '"', '\\' and control characters
// (as \n, \t, ... or \u00XX), leaves other bytes as they are (UTF-8 passes through).
std::string json_quote(std::string_view s);

}  // namespace certmesh::io
