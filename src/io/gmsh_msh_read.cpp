// Reading of certmesh/io/gmsh_msh.hpp: MSH 2.2 and 4.1 ASCII, exact (format facts: Gmsh
// reference manual, "MSH file format", versions 4.1 and 2.2). Counts in headers are checked
// against what follows, line by line where Gmsh writes one item per line, so that a wrong
// count is reported as such rather than as a strange value further on.
#include "certmesh/io/gmsh_msh.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <map>

#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/io/lagrange_triangle.hpp"
#include "certmesh/io/read_file.hpp"
#include "gmsh_msh_model.hpp"
#include "gmsh_msh_tokens.hpp"

namespace certmesh::io {
namespace {

using msh::Token;
using msh::Tokens;

int order_of_type(long long type, const int (&types)[kMaxLagrangeOrder + 1]) {
  for (int n = 1; n <= kMaxLagrangeOrder; ++n)
    if (types[n] == type) return n;
  return 0;
}

bool is_skipped_type(long long type) { return type == 15 || (type >= 63 && type <= 66); }  // points, lines 8..11

struct RawElement {
  long long tag;
  int order;
  int region_or_entity;  // triangles: region; lines: entity tag
  std::vector<int> physical_tags;  // lines only
  std::vector<long long> node_tags;
  int line;
};

struct RawMesh {
  std::map<long long, Point2> nodes;
  std::vector<RawElement> triangles, lines;
  std::map<std::pair<int, int>, std::string> names;         // (dim, tag) -> physical name
  std::map<long long, std::vector<int>> curve_physicals;    // 4.1 curve entity -> tags
  std::map<long long, int> surface_region;                  // 4.1 surface entity -> region
  std::map<long long, bool> sharp_corner;                   // $ElementData "sharp_corner"
  int sharp_corner_line = 0;
};

// One node's coordinates, alone on their line: x y z (and u [v] when parametric).
Point2 read_xyz(Tokens& in, std::size_t parametric_count, const std::string& count_hint) {
  const int at = in.line();
  in.expect_line_of(3 + parametric_count, "the " + std::to_string(3 + parametric_count) + " coordinates of a node",
                    count_hint);
  Point2 p{in.number("x coordinate"), in.number("y coordinate")};
  const Rational z = in.number("z coordinate");
  if (z != 0) in.fail_at(at, "node has z = " + to_decimal(z) + "; only planar meshes (z = 0) are supported");
  for (std::size_t q = 0; q < parametric_count; ++q) in.number("parametric coordinate");
  return p;
}

void add_node(Tokens& in, RawMesh& raw, long long tag, Point2 p, int at) {
  if (!raw.nodes.emplace(tag, std::move(p)).second) in.fail_at(at, "node " + std::to_string(tag) + " is defined twice");
}

void read_physical_names(Tokens& in, RawMesh& raw) {
  const int head = in.line();
  const long long count = in.integer("number of physical names", 0);
  in.end_of_line(head, "the $PhysicalNames count");
  for (long long k = 0; k < count; ++k) {
    if (in.at_section_end() || in.done())
      in.fail("the $PhysicalNames count (line " + std::to_string(head) + ") is " + std::to_string(count) +
              ", found " + std::to_string(k) + " names");
    const int at = in.line();
    const int dim = static_cast<int>(in.integer("physical dimension", 0, 3));
    const int tag = static_cast<int>(in.integer("physical tag", std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
    const Token& name = in.next_token("a quoted physical name");
    if (name.line != at || name.text.size() < 2 || name.text.front() != '"' || name.open_quote)
      in.fail_at(at, "expected a physical name in quotes (\"name\"), found '" + std::string(name.text) +
                         "'" + (name.open_quote ? " (the closing quote is missing)" : ""));
    in.end_of_line(at, "the physical name entry");
    raw.names[{dim, tag}] = std::string(name.text.substr(1, name.text.size() - 2));
  }
  if (!in.at_section_end() || in.peek() != "$EndPhysicalNames")
    in.fail("expected $EndPhysicalNames after the " + std::to_string(count) + " names of the count on line " +
            std::to_string(head));
  in.expect("$EndPhysicalNames");
}

// An element's node tags (the rest of its line): triangles and lines are kept.
void read_element(Tokens& in, RawMesh& raw, long long tag, long long type, int region_or_entity,
                  std::vector<int> physical, int at, const std::vector<std::string_view>& node_tokens) {
  const int tri_order = order_of_type(type, msh::kTriangleTypes), line_order = order_of_type(type, msh::kLineTypes);
  if (tri_order == 0 && line_order == 0) {
    if (is_skipped_type(type)) return;
    in.fail_at(at, "element type " + std::to_string(type) +
                       " is not supported (only Lagrange triangles of order 1..6, types 2, 9, 21, 23, 25, 42, "
                       "and their lines)");
  }
  const std::size_t needed = tri_order ? triangle_net_size(tri_order) : static_cast<std::size_t>(line_order + 1);
  if (node_tokens.size() != needed)
    in.fail_at(at, "element type " + std::to_string(type) + " needs " + std::to_string(needed) + " nodes, found " +
                       std::to_string(node_tokens.size()));
  RawElement e{tag, tri_order ? tri_order : line_order, region_or_entity, std::move(physical), {}, at};
  for (std::string_view tok : node_tokens) {
    try {
      e.node_tags.push_back(parse_integer(tok).convert_to<long long>());
    } catch (const InputError&) {
      in.fail_at(at, "expected a node tag, found '" + std::string(tok) + "'");
    }
  }
  (tri_order ? raw.triangles : raw.lines).push_back(std::move(e));
}

// "the count N on line H" style hint for count mismatches.
std::string count_hint(const char* what, long long count, int line) {
  return " (the " + std::string(what) + " on line " + std::to_string(line) + " is " + std::to_string(count) + ")";
}

void read_nodes_v22(Tokens& in, RawMesh& raw) {
  const int head = in.line();
  const long long count = in.integer("number of nodes", 0);
  in.end_of_line(head, "the $Nodes count");
  const std::string hint = count_hint("$Nodes count", count, head);
  for (long long k = 0; k < count; ++k) {
    const int at = in.line();
    in.expect_line_of(4, "a node 'tag x y z'", hint);
    const long long tag = in.integer("node tag");
    add_node(in, raw, tag, read_xyz(in, 0, hint), at);
  }
  if (in.peek() != "$EndNodes") in.fail("expected $EndNodes: more nodes than" + hint);
  in.expect("$EndNodes");
}

void read_elements_v22(Tokens& in, RawMesh& raw) {
  const int head = in.line();
  const long long count = in.integer("number of elements", 0);
  in.end_of_line(head, "the $Elements count");
  const std::string hint = count_hint("$Elements count", count, head);
  for (long long k = 0; k < count; ++k) {
    if (in.at_section_end() || in.done()) in.fail("expected an element, found " + in.what_is_next() + hint);
    const int at = in.line();
    const long long tag = in.integer("element tag");
    const long long type = in.integer("element type");
    const long long ntags = in.integer("number of tags", 0, 1000);
    std::vector<long long> tags;
    for (long long q = 0; q < ntags; ++q) tags.push_back(in.integer("element tag value", std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
    const int physical = tags.empty() ? 0 : static_cast<int>(tags[0]);
    const int entity = tags.size() < 2 ? 0 : static_cast<int>(tags[1]);
    const bool is_line = order_of_type(type, msh::kLineTypes) != 0;
    const int region = physical != 0 || tags.size() < 2 ? physical : entity;
    std::vector<int> physicals;
    if (physical != 0) physicals.push_back(physical);
    read_element(in, raw, tag, type, is_line ? entity : region, std::move(physicals), at, in.rest_of_line(at));
  }
  if (in.peek() != "$EndElements") in.fail("expected $EndElements: more elements than" + hint);
  in.expect("$EndElements");
}

void read_entities_v41(Tokens& in, RawMesh& raw) {
  const long long points = in.integer("number of points", 0);
  const long long curves = in.integer("number of curves", 0);
  const long long surfaces = in.integer("number of surfaces", 0);
  const long long volumes = in.integer("number of volumes", 0);
  for (long long k = 0; k < points; ++k) {
    in.integer("point tag");
    for (int c = 0; c < 3; ++c) in.number("point coordinate");
    const long long nphys = in.integer("number of physical tags", 0, 1000000);
    for (long long q = 0; q < nphys; ++q) in.integer("physical tag");
  }
  auto entity = [&](int dim) {
    const long long tag = in.integer("entity tag");
    for (int c = 0; c < 6; ++c) in.number("bounding box coordinate");
    const long long nphys = in.integer("number of physical tags", 0, 1000000);
    std::vector<int> phys;
    for (long long q = 0; q < nphys; ++q)
      phys.push_back(static_cast<int>(in.integer("physical tag", std::numeric_limits<int>::min(), std::numeric_limits<int>::max())));
    const long long nbound = in.integer("number of bounding entities", 0, 100000000);
    for (long long q = 0; q < nbound; ++q) in.integer("bounding entity tag");
    if (dim == 1) raw.curve_physicals[tag] = phys;
    if (dim == 2) raw.surface_region[tag] = phys.empty() ? static_cast<int>(tag) : phys[0];
  };
  for (long long k = 0; k < curves; ++k) entity(1);
  for (long long k = 0; k < surfaces; ++k) entity(2);
  for (long long k = 0; k < volumes; ++k) entity(3);
  in.expect("$EndEntities");
}

// A 4.1 block header (4 values alone on their line); a wrong count before it shows here.
std::array<long long, 4> block_header(Tokens& in, const char* section, long long block, long long blocks, int head,
                                      const char* items) {
  if (in.at_section_end() || in.done())
    in.fail("the " + std::string(section) + " header on line " + std::to_string(head) + " claims " +
            std::to_string(blocks) + " blocks, found " + std::to_string(block));
  in.expect_line_of(4, "a block header 'dim entity " + std::string(items) + " count'",
                    " (is the count of the previous block right?)");
  std::array<long long, 4> h{};
  h[0] = in.integer("entity dimension", 0, 3);
  h[1] = in.integer("entity tag");
  h[2] = in.integer(items);
  h[3] = in.integer("number of items in block", 0);
  return h;
}

void end_of_blocks(Tokens& in, const char* end, long long blocks, int head) {
  if (in.peek() != end)
    in.fail("expected " + std::string(end) + ": more blocks than the " + std::to_string(blocks) +
            " of the header on line " + std::to_string(head) + " (or a block count too low)");
  in.expect(end);
}

void check_total(Tokens& in, const char* what, long long claimed, long long found, int head) {
  if (claimed != found)
    in.fail_at(head, "the header claims " + std::to_string(claimed) + " " + what + ", the blocks hold " +
                         std::to_string(found));
}

void read_nodes_v41(Tokens& in, RawMesh& raw) {
  const int head = in.line();
  const long long blocks = in.integer("number of node blocks", 0);
  const long long total = in.integer("number of nodes", 0);
  const long long min_tag = in.integer("minimum node tag");
  const long long max_tag = in.integer("maximum node tag");
  in.end_of_line(head, "the $Nodes header");
  long long found = 0;
  for (long long b = 0; b < blocks; ++b) {
    const int block_line = in.line();
    const auto [dim, entity, parametric, count] = block_header(in, "$Nodes", b, blocks, head, "parametric flag");
    (void)entity;
    if (parametric < 0 || parametric > 1) in.fail_at(block_line, "parametric flag " + std::to_string(parametric) + " is out of range");
    const std::string hint = count_hint("node count of the block", count, block_line);
    std::vector<std::pair<long long, int>> tags;
    for (long long k = 0; k < count; ++k) {
      const int at = in.line();
      in.expect_line_of(1, "a node tag alone on its line", hint);
      const long long tag = in.integer("node tag");
      if (total > 0 && (tag < min_tag || tag > max_tag))
        in.fail_at(at, "node tag " + std::to_string(tag) + " is outside the range " + std::to_string(min_tag) + ".." +
                           std::to_string(max_tag) + " of the header on line " + std::to_string(head));
      tags.emplace_back(tag, at);
    }
    const std::size_t pcount = parametric ? static_cast<std::size_t>(dim) : 0;
    for (long long k = 0; k < count; ++k) {
      Point2 p = read_xyz(in, pcount, hint);
      add_node(in, raw, tags[static_cast<std::size_t>(k)].first, std::move(p), tags[static_cast<std::size_t>(k)].second);
    }
    found += count;
  }
  end_of_blocks(in, "$EndNodes", blocks, head);
  check_total(in, "nodes", total, found, head);
}

void read_elements_v41(Tokens& in, RawMesh& raw) {
  const int head = in.line();
  const long long blocks = in.integer("number of element blocks", 0);
  const long long total = in.integer("number of elements", 0);
  in.integer("minimum element tag");
  in.integer("maximum element tag");
  in.end_of_line(head, "the $Elements header");
  long long found = 0;
  for (long long b = 0; b < blocks; ++b) {
    const int block_line = in.line();
    const auto [dim, entity, type, count] = block_header(in, "$Elements", b, blocks, head, "element type");
    if (dim == 3) in.fail_at(block_line, "volume elements are not supported (2D triangle meshes only)");
    int region = static_cast<int>(entity);
    if (auto it = raw.surface_region.find(entity); dim == 2 && it != raw.surface_region.end()) region = it->second;
    std::vector<int> physicals;
    if (auto it = raw.curve_physicals.find(entity); dim == 1 && it != raw.curve_physicals.end()) physicals = it->second;
    const std::string hint = count_hint("element count of the block", count, block_line);
    for (long long k = 0; k < count; ++k) {
      if (in.at_section_end() || in.done()) in.fail("expected an element, found " + in.what_is_next() + hint);
      const int at = in.line();
      const long long tag = in.integer("element tag");
      const std::vector<std::string_view> nodes = in.rest_of_line(at);
      if (dim == 0) continue;
      read_element(in, raw, tag, type, dim == 2 ? region : static_cast<int>(entity), physicals, at, nodes);
    }
    found += count;
  }
  end_of_blocks(in, "$EndElements", blocks, head);
  check_total(in, "elements", total, found, head);
}

std::vector<Point2> element_points(const RawMesh& raw, const RawElement& e, const std::string& name) {
  std::vector<Point2> nodes;
  for (long long tag : e.node_tags) {
    auto it = raw.nodes.find(tag);
    if (it == raw.nodes.end())
      throw InputError(name + ":" + std::to_string(e.line) + ": element refers to node " + std::to_string(tag) +
                       ", which is not defined");
    nodes.push_back(it->second);
  }
  return nodes;
}

// $ElementData (the same in 2.2 and 4.1): string tags (the view name first), real tags
// (time), integer tags (time step, components, count), then "tag value..." per element.
// Only our view "sharp_corner" (one component, 0 or 1) is read; other views are skipped.
void read_element_data(Tokens& in, RawMesh& raw) {
  const int head = in.line();
  const long long strings = in.integer("number of string tags", 0, 100);
  std::string name;
  for (long long k = 0; k < strings; ++k) {
    const std::string_view s = in.next("a string tag");
    if (k == 0) name = std::string(s.size() >= 2 && s.front() == '"' ? s.substr(1, s.size() - 2) : s);
  }
  if (name != "sharp_corner" || raw.sharp_corner_line != 0) return in.skip_section("$ElementData");
  raw.sharp_corner_line = head;
  const long long reals = in.integer("number of real tags", 0, 100);
  for (long long k = 0; k < reals; ++k) in.number("a real tag");
  const long long ints = in.integer("number of integer tags", 3, 100);
  in.integer("time step");
  const long long components = in.integer("number of components");
  if (components != 1) in.fail("ElementData \"sharp_corner\" must have 1 component, found " + std::to_string(components));
  const long long count = in.integer("number of elements", 0);
  for (long long k = 3; k < ints; ++k) in.integer("an integer tag");
  for (long long k = 0; k < count; ++k) {
    const long long tag = in.integer("element tag");
    const long long v = in.integer("sharp_corner value (0 or 1)", 0, 1);
    raw.sharp_corner[tag] = v == 1;
  }
  in.expect("$EndElementData");
}

// Triangles are taken in element tag order (4.1 files group them by entity).
Mesh to_bernstein_mesh(RawMesh& raw, const std::string& name) {
  Mesh mesh;
  if (raw.triangles.empty())
    throw InputError(name + ": no triangles (the file has no triangle elements of types 2, 9, 21, 23, 25, 42)");
  std::stable_sort(raw.triangles.begin(), raw.triangles.end(),
                   [](const RawElement& a, const RawElement& b) { return a.tag < b.tag; });
  for (std::size_t t = 1; t < raw.triangles.size(); ++t)
    if (raw.triangles[t].tag == raw.triangles[t - 1].tag)
      throw InputError(name + ":" + std::to_string(raw.triangles[t].line) + ": element tag " +
                       std::to_string(raw.triangles[t].tag) + " is used twice");
  mesh.order = raw.triangles.front().order;
  std::map<Point2, std::size_t> index;
  for (const RawElement& t : raw.triangles) {
    if (t.order != mesh.order)
      throw InputError(name + ":" + std::to_string(t.line) + ": element of order " + std::to_string(t.order) +
                       " in a file of order " + std::to_string(mesh.order) + " (one element order per file)");
    const BezierTriangle b = bernstein_from_lagrange(t.order, element_points(raw, t, name));
    MeshElement e;
    e.region = t.region_or_entity;
    if (auto f = raw.sharp_corner.find(t.tag); f != raw.sharp_corner.end()) e.sharp_corner = f->second;
    for (const Point2& p : b.net) {
      auto [it, fresh] = index.emplace(p, mesh.points.size());
      if (fresh) mesh.points.push_back(p);
      e.nodes.push_back(it->second);
    }
    mesh.triangles.push_back(std::move(e));
  }
  return mesh;
}

// Line elements in file order; 2.2 listings of the same nodes (one per physical group)
// become one element with all their tags.
std::vector<MshLineElement> to_bernstein_lines(const RawMesh& raw, const std::string& name) {
  std::vector<MshLineElement> out;
  std::map<std::vector<long long>, std::size_t> seen;
  for (const RawElement& e : raw.lines) {
    auto [it, fresh] = seen.emplace(e.node_tags, out.size());
    if (!fresh) {
      MshLineElement& first = out[it->second];
      for (int p : e.physical_tags)
        if (std::find(first.physical_tags.begin(), first.physical_tags.end(), p) == first.physical_tags.end()) {
          first.physical_tags.push_back(p);
          auto n = raw.names.find({1, p});
          first.physical_names.push_back(n == raw.names.end() ? "" : n->second);
        }
      continue;
    }
    MshLineElement l;
    l.tag = e.tag;
    l.line = static_cast<std::size_t>(e.line);
    l.entity = e.region_or_entity;
    l.physical_tags = e.physical_tags;
    for (int p : l.physical_tags) {
      auto n = raw.names.find({1, p});
      l.physical_names.push_back(n == raw.names.end() ? "" : n->second);
    }
    l.curve = bernstein_from_lagrange_line(e.order, element_points(raw, e, name));
    out.push_back(std::move(l));
  }
  return out;
}

}  // namespace

MshContents parse_msh_contents(std::string_view text, const std::string& source_name) {
  Tokens in(text, source_name);
  in.expect("$MeshFormat");
  const int format_line = in.line();
  const std::string_view version = in.next("format version");
  const long long file_type = in.integer("file type", 0, 1);
  in.integer("data size");
  if (file_type != 0)
    in.fail_at(format_line, "binary MSH files are not supported (write ASCII: gmsh -format msh41 or msh22)");
  int major = 0;
  if (version == "4.1") major = 4;
  else if (version.substr(0, 2) == "2.") major = 2;
  else in.fail_at(format_line, "MSH version " + std::string(version) + " is not supported (2.2 and 4.1 are)");
  in.expect("$EndMeshFormat");

  RawMesh raw;
  bool have_nodes = false, have_elements = false;
  while (!in.done()) {
    const std::string_view section = in.next("a section");
    if (section.empty() || section[0] != '$') in.fail("expected a $Section, found '" + std::string(section) + "'");
    if (section == "$Nodes") {
      if (major == 4) read_nodes_v41(in, raw);
      else read_nodes_v22(in, raw);
      have_nodes = true;
    } else if (section == "$Elements") {
      if (!have_nodes) in.fail("$Elements before $Nodes");
      if (major == 4) read_elements_v41(in, raw);
      else read_elements_v22(in, raw);
      have_elements = true;
    } else if (section == "$Entities" && major == 4) {
      read_entities_v41(in, raw);
    } else if (section == "$PhysicalNames") {
      read_physical_names(in, raw);
    } else if (section == "$ElementData") {
      read_element_data(in, raw);
    } else {
      in.skip_section(section);
    }
  }
  if (!have_nodes || !have_elements)
    throw InputError(source_name + ": missing " + std::string(have_nodes ? "$Elements" : "$Nodes") + " section");
  MshContents out;
  out.mesh = to_bernstein_mesh(raw, source_name);
  out.lines = to_bernstein_lines(raw, source_name);
  return out;
}

Mesh parse_msh(std::string_view text, const std::string& source_name) {
  return parse_msh_contents(text, source_name).mesh;
}

Mesh read_msh(const std::string& path) { return parse_msh(read_file_bytes(path), path); }

std::optional<std::size_t> curve_of_group_name(const std::string& name) {
  // The writer's names (gmsh_msh_model.cpp): "curve " + index + " " + edge kind.
  const std::string_view prefix = "curve ";
  if (name.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
  std::size_t k = prefix.size(), c = 0;
  const std::size_t digits_from = k;
  for (; k < name.size() && name[k] >= '0' && name[k] <= '9'; ++k) {
    if (k - digits_from >= 18) return std::nullopt;  // no input has that many curves
    c = 10 * c + static_cast<std::size_t>(name[k] - '0');
  }
  if (k == digits_from) return std::nullopt;
  if (k == name.size()) return c;
  if (name[k] != ' ' || k + 1 == name.size() || name.find(' ', k + 1) != std::string::npos) return std::nullopt;
  return c;
}

}  // namespace certmesh::io
