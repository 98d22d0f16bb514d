// Writing Triangle .node, .ele and .poly files (certmesh/io/triangle_files.hpp); the reader
// and the PSLG validation are in triangle_files_read.cpp.
#include "certmesh/io/triangle_files.hpp"

#include "certmesh/exact/decimal.hpp"
#include "certmesh/io/atomic_file.hpp"

#include <charconv>

namespace certmesh::io {
namespace {

// One record: the fields separated by single blanks, then a line end.
void append_record(std::string& out, const std::vector<std::string>& fields) {
  for (std::size_t k = 0; k < fields.size(); ++k) {
    if (k > 0) out += ' ';
    out += fields[k];
  }
  out += '\n';
}

std::string item_number(std::size_t k, int base) {
  return std::to_string(static_cast<long long>(k) + base);
}

// The per-line fields of the long files (vertices, triangles) appended in place: the same
// text as append_record with std::to_string, without a vector of strings per line.
void append_integer_field(std::string& out, long long v, bool first) {
  char buf[24];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  if (!first) out += ' ';
  out.append(buf, end);
}

void append_text_field(std::string& out, const std::string& text) {
  out += ' ';
  out += text;
}

void append_vertex_lines(std::string& out, const Pslg& g, NumberStyle style) {
  for (std::size_t k = 0; k < g.vertices.size(); ++k) {
    const PslgVertex& v = g.vertices[k];
    append_integer_field(out, static_cast<long long>(k) + g.first_index, true);
    append_text_field(out, format_number(v.p.x, style));
    append_text_field(out, format_number(v.p.y, style));
    for (std::size_t a = 0; a < g.attribute_count; ++a)
      append_text_field(out, a < v.attributes.size() ? format_number(v.attributes[a], style) : "0");
    if (g.has_vertex_markers) append_integer_field(out, v.marker, false);
    out += '\n';
  }
}

std::string vertex_header(const Pslg& g, std::size_t count) {
  std::string out;
  append_record(out, {std::to_string(count), "2", std::to_string(g.attribute_count),
                      g.has_vertex_markers ? "1" : "0"});
  return out;
}

}  // namespace

std::string format_number(const Rational& r, NumberStyle style) {
  return style == NumberStyle::Exact ? to_fraction_string(r) : to_decimal(r, 17);
}

std::string format_node(const Pslg& pslg, NumberStyle style) {
  std::string out = vertex_header(pslg, pslg.vertices.size());
  append_vertex_lines(out, pslg, style);
  return out;
}

std::string format_poly(const Pslg& pslg, NumberStyle style, bool vertices_inline) {
  const int base = pslg.first_index;
  std::string out = vertex_header(pslg, vertices_inline ? pslg.vertices.size() : 0);
  if (vertices_inline) append_vertex_lines(out, pslg, style);
  append_record(out, {std::to_string(pslg.segments.size()), pslg.has_segment_markers ? "1" : "0"});
  for (std::size_t k = 0; k < pslg.segments.size(); ++k) {
    const PslgSegment& s = pslg.segments[k];
    std::vector<std::string> fields{item_number(k, base), item_number(s.a, base),
                                    item_number(s.b, base)};
    if (pslg.has_segment_markers) fields.push_back(std::to_string(s.marker));
    append_record(out, fields);
  }
  append_record(out, {std::to_string(pslg.holes.size())});
  for (std::size_t k = 0; k < pslg.holes.size(); ++k) {
    append_record(out, {item_number(k, base), format_number(pslg.holes[k].x, style),
                        format_number(pslg.holes[k].y, style)});
  }
  if (!pslg.regions.empty()) {
    append_record(out, {std::to_string(pslg.regions.size())});
    for (std::size_t k = 0; k < pslg.regions.size(); ++k) {
      const PslgRegion& g = pslg.regions[k];
      append_record(out, {item_number(k, base), format_number(g.p.x, style),
                          format_number(g.p.y, style), format_number(g.attribute, style),
                          g.max_area ? format_number(*g.max_area, style) : "-1"});
    }
  }
  return out;
}

std::string format_ele(const std::vector<TriangleNodes>& triangles,
                       const std::vector<Rational>& attributes, int first_index,
                       NumberStyle style) {
  const bool with_attributes = !attributes.empty();
  std::string out;
  append_record(out, {std::to_string(triangles.size()), "3", with_attributes ? "1" : "0"});
  for (std::size_t k = 0; k < triangles.size(); ++k) {
    append_integer_field(out, static_cast<long long>(k) + first_index, true);
    for (std::size_t v : triangles[k]) append_integer_field(out, static_cast<long long>(v) + first_index, false);
    if (with_attributes) append_text_field(out, format_number(attributes[k], style));
    out += '\n';
  }
  return out;
}

void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files) {
  auto write_all = [&] {
    for (const auto& file : files)  // (no structured binding: clang 14 cannot capture one)
      write_file_atomically(file.first, [&](std::ostream& os) { os << file.second; });
  };
  if (OutputGroup::is_open()) {
    write_all();
    return;
  }
  OutputGroup group;
  write_all();
  group.commit();
}

}  // namespace certmesh::io
