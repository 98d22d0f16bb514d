// Implementation of src/cli/batch_summary.hpp.
#include "batch_summary.hpp"

#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/io/atomic_file.hpp"

#include <filesystem>
#include <sstream>

namespace certmesh::cli {

namespace {

using io::json_quote;
using io::JsonValue;

std::string exact_or_null(const std::optional<Rational>& r) {
  return r ? json_quote(to_fraction_string(*r)) : std::string("null");
}

std::optional<Rational> optional_rational(const JsonValue* v, const std::string& source, const char* what) {
  if (v == nullptr || v->is_null()) return std::nullopt;
  return io::json_rational(*v, source, what);
}

long long integer_of(const JsonValue& obj, const char* key, const std::string& source) {
  return io::json_integer(io::json_required(obj, key, source, key), source, key, -(1LL << 62), 1LL << 62);
}

std::string string_of(const JsonValue& obj, const char* key, const std::string& source) {
  const JsonValue& v = io::json_required(obj, key, source, key);
  if (!v.is_string()) throw InputError(io::json_location(source, v) + key + ": expected a string");
  return v.text;
}

// RFC 4180: quoted when it holds a comma, a quote or a line break; a message's line breaks
// become " | " so that one row is one line.
std::string csv_field(std::string s) {
  for (std::size_t p; (p = s.find('\n')) != std::string::npos;) s.replace(p, 1, " | ");
  if (s.find_first_of(",\"\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// The eight counts of a row, in BatchRow's order, from the members named `keys`.
void read_counts(BatchRow& r, const JsonValue& obj, const std::string& source, const std::array<const char*, 8>& keys) {
  long long* slots[] = {&r.elements, &r.corner,          &r.sharp_corner,     &r.curve,
                        &r.free,     &r.curve_envelopes, &r.corner_envelopes, &r.max_bits};
  for (std::size_t k = 0; k < keys.size(); ++k) *slots[k] = integer_of(obj, keys[k], source);
}

// The step times from the member "timings" (the same keys in --stats files and in rows).
void read_times(BatchRow& r, const JsonValue& obj, const std::string& source) {
  const JsonValue& ms = io::json_required(obj, "timings", source, "timings");
  for (std::size_t k = 0; k < kStepTimeKeys.size(); ++k) r.ms[k] = integer_of(ms, kStepTimeKeys[k], source);
}

std::string csv_bound(const std::optional<Rational>& r) { return r ? to_decimal(*r, 6) : std::string(); }

}  // namespace

void read_mesh_stats(BatchRow& row, const std::string& stats_path) {
  const JsonValue s = io::read_json_file(stats_path);
  read_counts(row, s, stats_path,
              {"elements", "corner_elements", "sharp_corner_elements", "curve_elements", "free_elements",
               "curve_envelopes", "corner_envelopes", "max_bits"});
  row.min_sj = optional_rational(s.find("min_sj"), stats_path, "min_sj");
  row.max_mips = optional_rational(s.find("max_mips_away_from_corners"), stats_path, "max_mips_away_from_corners");
  row.max_mips_sharp_corners = optional_rational(s.find("max_mips_sharp_corners"), stats_path, "max_mips_sharp_corners");
  read_times(row, s, stats_path);
  row.has_stats = true;
}

std::string row_json(const BatchRow& r) {
  std::ostringstream o;
  auto count = [&](long long v) { return r.has_stats ? std::to_string(v) : std::string("null"); };
  o << "{\"index\": " << r.index << ", \"input\": " << json_quote(r.input) << ", \"name\": " << json_quote(r.name)
    << ", \"exit\": " << r.exit << ", \"message\": " << json_quote(r.message)
    << ", \"resumed\": " << (r.resumed ? "true" : "false") << ", \"output\": " << json_quote(r.output)
    << ", \"input_sha256\": " << json_quote(r.input_sha256) << ", \"elements\": " << count(r.elements)
    << ", \"corner\": " << count(r.corner) << ", \"sharp_corner\": " << count(r.sharp_corner)
    << ", \"curve\": " << count(r.curve) << ", \"free\": " << count(r.free)
    << ", \"curve_envelopes\": " << count(r.curve_envelopes) << ", \"corner_envelopes\": " << count(r.corner_envelopes)
    << ", \"min_sj\": " << exact_or_null(r.min_sj)
    << ", \"max_mips\": " << exact_or_null(r.max_mips)
    << ", \"max_mips_sharp_corners\": " << exact_or_null(r.max_mips_sharp_corners)
    << ", \"max_bits\": " << count(r.max_bits) << ", \"timings\": ";
  if (r.has_stats) {
    o << "{";
    for (std::size_t k = 0; k < kStepTimeKeys.size(); ++k) o << (k ? ", " : "") << json_quote(kStepTimeKeys[k]) << ": " << r.ms[k];
    o << "}";
  } else {
    o << "null";
  }
  o << ", \"wall_ms\": " << r.wall_ms << ", \"peak_rss_kib\": " << r.peak_rss_kib << "}";
  return o.str();
}

BatchRow parse_row(const JsonValue& v, const std::string& source) {
  if (!v.is_object()) throw InputError(io::json_location(source, v) + "expected a row object");
  BatchRow r;
  r.index = static_cast<std::size_t>(integer_of(v, "index", source));
  r.input = string_of(v, "input", source);
  r.name = string_of(v, "name", source);
  r.exit = static_cast<int>(integer_of(v, "exit", source));
  r.message = string_of(v, "message", source);
  const JsonValue& resumed = io::json_required(v, "resumed", source, "resumed");
  r.resumed = resumed.kind == JsonValue::Kind::Boolean && resumed.boolean;
  r.output = string_of(v, "output", source);
  r.input_sha256 = string_of(v, "input_sha256", source);
  const JsonValue* elements = v.find("elements");
  r.has_stats = elements != nullptr && !elements->is_null();
  if (r.has_stats) {
    read_counts(r, v, source,
                {"elements", "corner", "sharp_corner", "curve", "free", "curve_envelopes", "corner_envelopes", "max_bits"});
    read_times(r, v, source);
  }
  r.min_sj = optional_rational(v.find("min_sj"), source, "min_sj");
  r.max_mips = optional_rational(v.find("max_mips"), source, "max_mips");
  r.max_mips_sharp_corners = optional_rational(v.find("max_mips_sharp_corners"), source, "max_mips_sharp_corners");
  r.wall_ms = integer_of(v, "wall_ms", source);
  r.peak_rss_kib = integer_of(v, "peak_rss_kib", source);
  return r;
}

void write_row_record(const std::string& path, const std::string& options, const BatchRow& row) {
  io::write_file_atomically(path, [&](std::ostream& o) {
    o << "{\"options\": " << json_quote(options) << ",\n \"row\": " << row_json(row) << "}\n";
  });
}

std::optional<BatchRow> read_row_record(const std::string& path, const std::string& options) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  try {
    const JsonValue v = io::read_json_file(path);
    if (string_of(v, "options", path) != options) return std::nullopt;
    return parse_row(io::json_required(v, "row", path, "row"), path);
  } catch (const InputError&) {
    return std::nullopt;  // a damaged record: mesh the input again
  }
}

std::string summary_stem(const std::string& shard) {
  if (shard == "1/1") return "summary";
  const auto slash = shard.find('/');
  return "summary-shard-" + shard.substr(0, slash) + "-of-" + shard.substr(slash + 1);
}

void write_summary(const std::string& dir, const BatchSummary& s) {
  const std::filesystem::path stem = std::filesystem::path(dir) / summary_stem(s.shard);
  io::OutputGroup both;
  io::write_file_atomically(stem.string() + ".json", [&](std::ostream& o) {
    o << "{\"format\": \"certmesh-batch-summary\", \"version\": 1, \"manifest\": " << json_quote(s.manifest)
      << ", \"options\": " << json_quote(s.options) << ", \"inputs\": " << s.inputs << ", \"shard\": "
      << json_quote(s.shard) << ",\n \"rows\": [";
    for (std::size_t i = 0; i < s.rows.size(); ++i) o << (i ? ",\n  " : "\n  ") << row_json(s.rows[i]);
    o << "\n]}\n";
  });
  io::write_file_atomically(stem.string() + ".csv", [&](std::ostream& o) {
    o << "index,input,name,exit,message,resumed,output,input_sha256,elements,corner,sharp_corner,curve,free,"
         "curve_envelopes,corner_envelopes,min_sj,max_mips,max_mips_sharp_corners,max_bits";
    for (const char* k : kStepTimeKeys) o << ",ms_" << k;
    o << ",wall_ms,peak_rss_kib\n";
    for (const BatchRow& r : s.rows) {
      auto count = [&](long long v) { return r.has_stats ? std::to_string(v) : std::string(); };
      o << r.index << ',' << csv_field(r.input) << ',' << csv_field(r.name) << ',' << r.exit << ','
        << csv_field(r.message) << ',' << (r.resumed ? "yes" : "no") << ',' << csv_field(r.output) << ','
        << r.input_sha256 << ',' << count(r.elements) << ',' << count(r.corner) << ',' << count(r.sharp_corner)
        << ',' << count(r.curve) << ',' << count(r.free) << ',' << count(r.curve_envelopes) << ','
        << count(r.corner_envelopes) << ',' << csv_bound(r.min_sj) << ',' << csv_bound(r.max_mips)
        << ',' << csv_bound(r.max_mips_sharp_corners) << ',' << count(r.max_bits);
      for (long long t : r.ms) o << ',' << count(t);
      o << ',' << r.wall_ms << ',' << r.peak_rss_kib << '\n';
    }
  });
  both.commit();
}

BatchSummary read_summary(const std::string& path) {
  const JsonValue v = io::read_json_file(path);
  const JsonValue* format = v.find("format");
  if (format == nullptr || !format->is_string() || format->text != "certmesh-batch-summary")
    throw InputError(path + ": not a certmesh batch summary (no \"format\": \"certmesh-batch-summary\")", file_site(path));
  BatchSummary s;
  s.manifest = string_of(v, "manifest", path);
  s.options = string_of(v, "options", path);
  s.shard = string_of(v, "shard", path);
  s.inputs = static_cast<std::size_t>(integer_of(v, "inputs", path));
  const JsonValue& rows = io::json_required(v, "rows", path, "rows");
  if (!rows.is_array()) throw InputError(io::json_location(path, rows) + "rows: expected an array");
  for (const JsonValue& r : rows.items) s.rows.push_back(parse_row(r, path));
  return s;
}

}  // namespace certmesh::cli
