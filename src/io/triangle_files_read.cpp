// Reading Triangle .poly/.node files and validating the PSLG (certmesh/io/triangle_files.hpp,
// where the formats and reader decisions are documented); the writers are in triangle_files.cpp.
#include "certmesh/io/triangle_files.hpp"

#include "certmesh/exact/bits.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/geom/integer_predicates.hpp"
#include "certmesh/geom/segment.hpp"
#include "certmesh/io/read_file.hpp"

#include <algorithm>
#include <exception>
#include <numeric>
#include <optional>

namespace certmesh::io {
namespace {

// Counts beyond this are refused. Storage is never reserved from a count alone (at most
// kReserveCap items): a wrong count in a small file must end in "file ends before ...",
// not in gigabytes of allocation.
constexpr long long kMaxCount = 100'000'000;
constexpr long long kReserveCap = 1LL << 16;

struct Record {
  int line = 0;
  std::vector<std::string_view> fields;
};

// The records of one file: non-blank lines with their comments cut off.
class RecordReader {
 public:
  RecordReader(std::string_view text, std::string name, std::size_t max_bits)
      : text_(text), name_(std::move(name)), max_bits_(max_bits) {}

  const std::string& name() const { return name_; }
  std::size_t max_bits() const { return max_bits_; }
  int line() const { return line_; }

  std::optional<Record> next() {
    while (pos_ < text_.size()) {
      const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
      std::string_view raw = text_.substr(pos_, end - pos_);
      pos_ = end + 1;
      ++line_;
      if (const std::size_t hash = raw.find('#'); hash != std::string_view::npos) {
        raw = raw.substr(0, hash);
      }
      Record r{line_, split(raw)};
      if (!r.fields.empty()) return r;
    }
    return std::nullopt;
  }

  // The next record, which must exist: `what` says what was expected at the end of file.
  Record expect(const std::string& what) {
    std::optional<Record> r = next();
    if (!r)
      throw InputError(name_ + ":" + std::to_string(line_) + ": file ends before " + what,
                       ErrorSite{name_, static_cast<std::size_t>(line_), {}, {}, {}});
    return *r;
  }

 private:
  static std::vector<std::string_view> split(std::string_view s) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
    while (i < s.size()) {
      while (i < s.size() && blank(s[i])) ++i;
      const std::size_t start = i;
      while (i < s.size() && !blank(s[i])) ++i;
      if (i > start) out.push_back(s.substr(start, i - start));
    }
    return out;
  }

  std::string_view text_;
  std::string name_;
  std::size_t max_bits_;
  std::size_t pos_ = 0;
  int line_ = 0;
};

[[noreturn]] void fail(const std::string& file, int line, const std::string& message) {
  throw InputError(file + ":" + std::to_string(line) + ": " + message,
                   ErrorSite{file, static_cast<std::size_t>(line), {}, {}, {}});
}

std::string quoted(std::string_view s) {
  std::string out(1, '"');
  out += shorten_for_message(s);
  out += '"';
  return out;
}

// Field `i` of record `r`, which must exist; `what` names it in the message.
std::string_view field(const RecordReader& in, const Record& r, std::size_t i,
                       const std::string& what) {
  if (i >= r.fields.size()) {
    fail(in.name(), r.line,
         what + " is missing (the line has " + std::to_string(r.fields.size()) + " fields)");
  }
  return r.fields[i];
}

Rational number_field(const RecordReader& in, const Record& r, std::size_t i,
                      const std::string& what) {
  const std::string_view text = field(in, r, i, what);
  try {
    return parse_rational(text, in.max_bits());
  } catch (const InputError& e) {
    fail(in.name(), r.line, what + ": " + e.what());
  } catch (const LimitError& e) {
    throw LimitError(in.name() + ":" + std::to_string(r.line) + ": " + what + ": " + e.what(), e.limit());
  }
}

long long integer_field(const RecordReader& in, const Record& r, std::size_t i,
                        const std::string& what, long long lo, long long hi) {
  const std::string_view text = field(in, r, i, what);
  Integer z;
  try {
    z = parse_integer(text, 128);  // longer is out of range anyway
  } catch (const InputError&) {
    fail(in.name(), r.line, what + " must be an integer, found " + quoted(text));
  } catch (const LimitError&) {
    z = Integer(hi) + 1;  // reported as out of range just below
  }
  if (z < lo || z > hi) {
    fail(in.name(), r.line,
         what + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], found " +
             quoted(text));
  }
  return z.convert_to<long long>();
}

long long optional_integer_field(const RecordReader& in, const Record& r, std::size_t i,
                                 const std::string& what, long long lo, long long hi,
                                 long long fallback) {
  return i < r.fields.size() ? integer_field(in, r, i, what, lo, hi) : fallback;
}

// The number the user wrote for 0-based item k.
std::string numbered(const char* noun, std::size_t k, int base) {
  return std::string(noun) + " " + std::to_string(static_cast<long long>(k) + base);
}

// Reads a vertex section (of a .poly or a .node file). Returns false when the section
// says 0 vertices (they are in a separate .node file).
bool read_vertex_section(RecordReader& in, Pslg& out) {
  const Record head = in.expect("the vertex count line");
  const long long count = integer_field(in, head, 0, "the number of vertices", 0, kMaxCount);
  optional_integer_field(in, head, 1, "the dimension (must be 2)", 2, 2, 2);
  const long long attributes =
      optional_integer_field(in, head, 2, "the number of vertex attributes", 0, 1000, 0);
  const long long markers =
      optional_integer_field(in, head, 3, "the number of vertex boundary markers", 0, 1, 0);
  out.attribute_count = static_cast<std::size_t>(attributes);
  out.has_vertex_markers = markers == 1;
  if (count == 0) return false;
  out.vertex_source = in.name();
  out.vertices.reserve(static_cast<std::size_t>(std::min(count, kReserveCap)));
  for (long long k = 0; k < count; ++k) {
    const Record r = in.expect("vertex " + std::to_string(k + out.first_index) + " (of " +
                               std::to_string(count) + " vertices)");
    const long long number =
        integer_field(in, r, 0, "the vertex number", -(1LL << 62), 1LL << 62);
    if (k == 0) {
      if (number != 0 && number != 1) {
        fail(in.name(), r.line,
             "the first vertex must be numbered 0 or 1 (it fixes the numbering), found " +
                 std::to_string(number));
      }
      out.first_index = static_cast<int>(number);
    } else if (number != k + out.first_index) {
      fail(in.name(), r.line,
           "vertices must be numbered consecutively: expected vertex " +
               std::to_string(k + out.first_index) + ", found " + std::to_string(number));
    }
    const std::string name = numbered("vertex", static_cast<std::size_t>(k), out.first_index);
    PslgVertex v;
    v.source_line = r.line;
    v.p = Point2(number_field(in, r, 1, name + ": x coordinate"),
                 number_field(in, r, 2, name + ": y coordinate"));
    for (long long a = 0; a < attributes; ++a) {
      v.attributes.push_back(
          number_field(in, r, static_cast<std::size_t>(3 + a), name + ": attribute " + std::to_string(a + 1)));
    }
    if (markers == 1) {
      v.marker = integer_field(in, r, static_cast<std::size_t>(3 + attributes),
                               name + ": boundary marker", -(1LL << 62), 1LL << 62);
    }
    out.vertices.push_back(std::move(v));
  }
  return true;
}

// The record of item k (0-based) of a section of `count` items named `noun`; its first
// field is the item number, which Triangle ignores (only vertex numbers are checked).
Record expect_item(RecordReader& in, const char* noun, long long k, long long count, int base,
                   std::string& name) {
  name = numbered(noun, static_cast<std::size_t>(k), base);
  const Record r = in.expect(name + " (of " + std::to_string(count) + " " + noun + "s)");
  integer_field(in, r, 0, name + ": the " + noun + " number", -(1LL << 62), 1LL << 62);
  return r;
}

void read_segment_section(RecordReader& in, Pslg& out) {
  const Record head = in.expect("the segment count line");
  const long long count = integer_field(in, head, 0, "the number of segments", 0, kMaxCount);
  const long long markers =
      optional_integer_field(in, head, 1, "the number of segment boundary markers", 0, 1, 0);
  out.has_segment_markers = markers == 1;
  const long long nv = static_cast<long long>(out.vertices.size());
  out.segments.reserve(static_cast<std::size_t>(std::min(count, kReserveCap)));
  for (long long k = 0; k < count; ++k) {
    std::string name;
    const Record r = expect_item(in, "segment", k, count, out.first_index, name);
    PslgSegment s;
    s.source_line = r.line;
    for (int end = 0; end < 2; ++end) {
      const std::string what = name + ": endpoint " + std::to_string(end + 1);
      const long long v = integer_field(in, r, static_cast<std::size_t>(1 + end), what,
                                        -(1LL << 62), 1LL << 62);
      if (v < out.first_index || v >= nv + out.first_index) {
        fail(in.name(), r.line,
             name + " refers to vertex " + std::to_string(v) + ", but there are only " +
                 std::to_string(nv) + " vertices (numbered " + std::to_string(out.first_index) +
                 " to " + std::to_string(nv - 1 + out.first_index) + ")");
      }
      (end == 0 ? s.a : s.b) = static_cast<std::size_t>(v - out.first_index);
    }
    if (markers == 1) {
      s.marker = integer_field(in, r, 3, name + ": boundary marker", -(1LL << 62), 1LL << 62);
    }
    out.segments.push_back(s);
  }
}

void read_hole_section(RecordReader& in, Pslg& out) {
  const Record head = in.expect("the hole count line");
  const long long count = integer_field(in, head, 0, "the number of holes", 0, kMaxCount);
  for (long long k = 0; k < count; ++k) {
    std::string name;
    const Record r = expect_item(in, "hole", k, count, out.first_index, name);
    out.holes.emplace_back(number_field(in, r, 1, name + ": x coordinate"),
                           number_field(in, r, 2, name + ": y coordinate"));
  }
}

void read_region_section(RecordReader& in, Pslg& out) {
  const std::optional<Record> head = in.next();
  if (!head) return;  // the section is optional
  const long long count = integer_field(in, *head, 0, "the number of regions", 0, kMaxCount);
  for (long long k = 0; k < count; ++k) {
    std::string name;
    const Record r = expect_item(in, "region", k, count, out.first_index, name);
    PslgRegion g;
    g.source_line = r.line;
    g.p = Point2(number_field(in, r, 1, name + ": x coordinate"),
                 number_field(in, r, 2, name + ": y coordinate"));
    g.attribute = number_field(in, r, 3, name + ": regional attribute");
    if (r.fields.size() > 4) {
      Rational area = number_field(in, r, 4, name + ": maximum area");
      if (area > 0) g.max_area = std::move(area);
    }
    out.regions.push_back(std::move(g));
  }
  if (const std::optional<Record> extra = in.next()) {
    fail(in.name(), extra->line,
         "unexpected content after the regions section (is a count wrong?)");
  }
}

// A point in a message: decimals when they are exact, fractions otherwise.
std::string describe(const Point2& p) {
  auto text = [](const Rational& r) {
    std::string d = to_decimal(r, 17);
    return parse_rational(d) == r ? d : to_fraction_string(r);
  };
  std::string out(1, '(');
  out += text(p.x);
  out += ", ";
  out += text(p.y);
  out += ')';
  return out;
}

void check_duplicates(const Pslg& g) {
  std::vector<std::size_t> order(g.vertices.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    if (g.vertices[i].p != g.vertices[j].p) return g.vertices[i].p < g.vertices[j].p;
    return i < j;
  });
  for (std::size_t k = 1; k < order.size(); ++k) {
    const PslgVertex& a = g.vertices[order[k - 1]];
    const PslgVertex& b = g.vertices[order[k]];
    if (a.p == b.p) {
      fail(g.vertex_source, b.source_line,
           numbered("vertex", order[k], g.first_index) + " is at the same point " +
               describe(b.p) + " as " + numbered("vertex", order[k - 1], g.first_index) +
               " (line " + std::to_string(a.source_line) + ")");
    }
  }
}

void check_zero_length(const Pslg& g) {
  for (std::size_t s = 0; s < g.segments.size(); ++s) {
    const PslgSegment& seg = g.segments[s];
    if (seg.a == seg.b) {
      fail(g.source_name, seg.source_line,
           numbered("segment", s, g.first_index) + " has zero length (both ends are " +
               numbered("vertex", seg.a, g.first_index) + ")");
    }
  }
}

// Vertex coordinates as integer numerators over one common denominator (a scaling by a
// positive factor, so every orientation sign is unchanged), in FixedInt<4> when they fit
// fixed_tier_max_bits<4>; the crossing test then runs without GMP (it was most of reading a
// PSLG with 17-digit decimal coordinates). Empty when they do not fit.
struct AlignedVertices {
  std::vector<FixedInt<4>> x, y;

  explicit AlignedVertices(const Pslg& g) {
    std::vector<const Rational*> c;
    c.reserve(2 * g.vertices.size());
    for (const PslgVertex& v : g.vertices) c.insert(c.end(), {&v.p.x, &v.p.y});
    const CommonDenominator cd = common_denominator_of(c);
    x.resize(g.vertices.size());
    y.resize(g.vertices.size());
    for (std::size_t i = 0; i < c.size(); ++i) {
      const Integer& n = cd.num[i];
      if (!n.is_zero() && msb(abs(n)) + 1 > static_cast<unsigned>(fixed_tier_max_bits<4>)) {
        x.clear();
        y.clear();
        return;
      }
      to_fixed(n, i % 2 == 0 ? x[i / 2] : y[i / 2]);
    }
  }
  bool usable() const { return !x.empty(); }
  int orient(std::size_t a, std::size_t b, std::size_t c) const {
    return orient2d_fixed(x[a], y[a], x[b], y[b], x[c], y[c]);
  }
  // segment_relation(...) == Crossing: a common point interior to both segments.
  bool cross(std::size_t a, std::size_t b, std::size_t c, std::size_t d) const {
    if (orient(a, b, c) * orient(a, b, d) >= 0) return false;
    return orient(c, d, a) * orient(c, d, b) < 0;
  }
};

void check_crossings(const Pslg& g) {
  struct Box {
    Rational xlo, xhi, ylo, yhi;
  };
  std::vector<Box> box;
  box.reserve(g.segments.size());
  for (const PslgSegment& s : g.segments) {
    const Point2& a = g.vertices[s.a].p;
    const Point2& b = g.vertices[s.b].p;
    box.push_back({std::min(a.x, b.x), std::max(a.x, b.x), std::min(a.y, b.y),
                   std::max(a.y, b.y)});
  }
  std::vector<std::size_t> order(g.segments.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    if (box[i].xlo != box[j].xlo) return box[i].xlo < box[j].xlo;
    return i < j;
  });
  const AlignedVertices aligned(g);
  // Sweep in x: only segments whose x ranges overlap can meet.
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t i = order[k];
    for (std::size_t l = k + 1; l < order.size() && box[order[l]].xlo <= box[i].xhi; ++l) {
      const std::size_t j = order[l];
      if (box[j].ylo > box[i].yhi || box[i].ylo > box[j].yhi) continue;
      const PslgSegment& s = g.segments[i];
      const PslgSegment& t = g.segments[j];
      const Point2 &a = g.vertices[s.a].p, &b = g.vertices[s.b].p;
      const Point2 &c = g.vertices[t.a].p, &d = g.vertices[t.b].p;
      if (aligned.usable() ? !aligned.cross(s.a, s.b, t.a, t.b)
                           : segment_relation(a, b, c, d) != SegmentRelation::Crossing)
        continue;
      const std::size_t first = std::min(i, j), second = std::max(i, j);
      const std::optional<Point2> x = segment_intersection_point(a, b, c, d);
      fail(g.source_name, g.segments[second].source_line,
           numbered("segment", second, g.first_index) + " crosses " +
               numbered("segment", first, g.first_index) + " (line " +
               std::to_string(g.segments[first].source_line) + ") at " +
               (x ? describe(*x) : std::string("an interior point")));
    }
  }
}

}  // namespace

Pslg parse_poly(std::string_view poly_text, const std::string& poly_name,
                std::string_view node_text, const std::string& node_name, std::size_t max_bits) {
  Pslg g;
  g.source_name = poly_name;
  RecordReader poly(poly_text, poly_name, max_bits);
  if (!read_vertex_section(poly, g)) {
    if (node_name.empty()) {
      fail(poly_name, poly.line(),
           "the vertex count is 0, so the vertices are in a separate .node file, which is "
           "missing");
    }
    RecordReader node(node_text, node_name, max_bits);
    if (!read_vertex_section(node, g)) {
      fail(node_name, node.line(), "the .node file has no vertices");
    }
  }
  read_segment_section(poly, g);
  read_hole_section(poly, g);
  read_region_section(poly, g);
  validate_pslg(g);
  return g;
}

Pslg read_poly_file(const std::string& path, std::size_t max_bits) {
  const std::string poly = read_file_bytes(path);
  std::string node_path = path;
  if (node_path.size() >= 5 && node_path.compare(node_path.size() - 5, 5, ".poly") == 0) {
    node_path.resize(node_path.size() - 5);
  }
  node_path += ".node";
  // The .node file is only needed when the .poly's vertex count is 0; read it lazily.
  RecordReader probe(poly, path, max_bits);
  const std::optional<Record> head = probe.next();
  bool separate = false;
  if (head) {
    try {
      separate = parse_integer(head->fields[0], 128).is_zero();
    } catch (const std::exception&) {
      // parse_poly reports the malformed count with its line
    }
  }
  const std::string node = separate ? read_file_bytes(node_path) : std::string();
  return parse_poly(poly, path, node, separate ? node_path : std::string(), max_bits);
}

void validate_pslg(const Pslg& pslg) {
  check_duplicates(pslg);
  check_zero_length(pslg);
  check_crossings(pslg);
}

}  // namespace certmesh::io
