// Implementation of certmesh/io/gmsh_msh.hpp (format facts: Gmsh reference manual,
// "MSH file format", versions 4.1 and 2.2).
#include "certmesh/io/gmsh_msh.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <ostream>
#include <set>

#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/io/atomic_file.hpp"
#include "certmesh/io/lagrange_triangle.hpp"
#include "certmesh/io/read_file.hpp"

namespace certmesh::io {
namespace {

// Gmsh element types, index = order (GmshDefines.h: MSH_TRI_3, _6, _10, _15, _21, _28 and
// MSH_LIN_2, _3, _4, _5, _6, _7).
constexpr int kTriangleTypes[] = {0, 2, 9, 21, 23, 25, 42};
constexpr int kLineTypes[] = {0, 1, 8, 26, 27, 28, 62};

void require_writable_order(int order) {
  if (order < 1 || order > kMaxLagrangeOrder)
    throw InputError("MSH output supports element orders 1.." + std::to_string(kMaxLagrangeOrder) +
                     ", the mesh has order " + std::to_string(order));
}

// ---------------------------------------------------------------------------------------
// Writing

struct Box {
  bool empty = true;
  Rational min_x, min_y, max_x, max_y;
  void add(const Point2& p) {
    if (empty) {
      min_x = max_x = p.x;
      min_y = max_y = p.y;
      empty = false;
      return;
    }
    min_x = std::min(min_x, p.x);
    max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y);
    max_y = std::max(max_y, p.y);
  }
};

// The mesh as Gmsh sees it: distinct Lagrange nodes, elements as node ids (0-based here).
struct MshModel {
  int order = 1;
  std::vector<Point2> nodes;           // in output order: grouped by surface entity
  std::vector<int> node_entity;        // surface entity tag of each node
  std::vector<int> region_ids;         // sorted distinct regions; entity tag = index + 1
  std::vector<int> triangle_entity;    // per triangle
  std::vector<std::vector<std::size_t>> triangle_nodes;
  std::vector<std::size_t> curve_ids;  // sorted distinct curves; entity tag = curve + 1
  std::vector<std::size_t> line_curve; // per line element: input curve index
  std::vector<std::vector<std::size_t>> line_nodes;
};

MshModel build_model(const Mesh& mesh) {
  require_writable_order(mesh.order);
  MshModel m;
  m.order = mesh.order;
  const int n = mesh.order;
  std::set<int> regions;
  for (const MeshElement& e : mesh.triangles) regions.insert(e.region);
  m.region_ids.assign(regions.begin(), regions.end());
  auto entity_of_region = [&](int region) {
    return static_cast<int>(std::lower_bound(m.region_ids.begin(), m.region_ids.end(), region) -
                            m.region_ids.begin()) + 1;
  };

  for (const MeshElement& e : mesh.triangles) m.triangle_entity.push_back(entity_of_region(e.region));
  // Each node belongs to the entity of the first element using it.
  LagrangeMesh lagrange = lagrange_mesh(mesh);
  std::vector<Point2>& points = lagrange.nodes;
  std::vector<std::vector<std::size_t>>& element_nodes = lagrange.elements;
  std::vector<int> owner(points.size(), 0);
  for (std::size_t t = 0; t < element_nodes.size(); ++t)
    for (std::size_t id : element_nodes[t])
      if (owner[id] == 0) owner[id] = m.triangle_entity[t];
  // Output numbering: by owning entity, then by first use (blocks of MSH 4.1 are contiguous).
  std::vector<std::size_t> order_of(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) order_of[i] = i;
  std::stable_sort(order_of.begin(), order_of.end(),
                   [&](std::size_t a, std::size_t b) { return owner[a] < owner[b]; });
  std::vector<std::size_t> renumber(points.size());
  for (std::size_t k = 0; k < order_of.size(); ++k) {
    renumber[order_of[k]] = k;
    m.nodes.push_back(points[order_of[k]]);
    m.node_entity.push_back(owner[order_of[k]]);
  }
  for (auto& ids : element_nodes)
    for (std::size_t& id : ids) id = renumber[id];
  m.triangle_nodes = std::move(element_nodes);

  std::set<std::size_t> curves;
  for (const CurveEdge& ce : mesh.curve_edges) {
    if (ce.triangle >= mesh.triangles.size() || ce.edge < 0 || ce.edge > 2)
      throw InputError("curve edge of curve " + std::to_string(ce.curve) +
                       " refers to a missing triangle/edge");
    curves.insert(ce.curve);
    const auto& tri = m.triangle_nodes[ce.triangle];
    const int l = ce.edge;
    // Gmsh line order along v_l -> v_(l+1): end points, then the edge's inner nodes.
    std::vector<std::size_t> along{tri[static_cast<std::size_t>(l)]};
    for (int s = 0; s < n - 1; ++s) along.push_back(tri[static_cast<std::size_t>(3 + l * (n - 1) + s)]);
    along.push_back(tri[static_cast<std::size_t>((l + 1) % 3)]);
    if (ce.t1 < ce.t0) std::reverse(along.begin(), along.end());  // follow the curve
    std::vector<std::size_t> line{along.front(), along.back()};
    line.insert(line.end(), along.begin() + 1, along.end() - 1);
    m.line_curve.push_back(ce.curve);
    m.line_nodes.push_back(std::move(line));
  }
  m.curve_ids.assign(curves.begin(), curves.end());
  return m;
}

class Printer {
 public:
  Printer(std::ostream& out, int digits) : out_(out), digits_(digits) {}
  std::string num(const Rational& r) const { return to_decimal(r, digits_); }
  void point(const Point2& p) { out_ << num(p.x) << ' ' << num(p.y) << " 0"; }
  std::ostream& out() { return out_; }

 private:
  std::ostream& out_;
  int digits_;
};

void write_physical_names(std::ostream& out, const MshModel& m) {
  out << "$PhysicalNames\n" << m.region_ids.size() + m.curve_ids.size() << '\n';
  for (std::size_t s = 0; s < m.region_ids.size(); ++s)
    out << "2 " << s + 1 << " \"region " << m.region_ids[s] << "\"\n";
  for (std::size_t c : m.curve_ids) out << "1 " << c + 1 << " \"curve " << c << "\"\n";
  out << "$EndPhysicalNames\n";
}

void write_v41(std::ostream& out, const MshModel& m, int digits) {
  Printer pr(out, digits);
  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  write_physical_names(out, m);

  std::vector<Box> surface_box(m.region_ids.size()), curve_box(m.curve_ids.size());
  for (std::size_t t = 0; t < m.triangle_nodes.size(); ++t)
    for (std::size_t id : m.triangle_nodes[t])
      surface_box[static_cast<std::size_t>(m.triangle_entity[t] - 1)].add(m.nodes[id]);
  auto curve_slot = [&](std::size_t curve) {
    return static_cast<std::size_t>(
        std::lower_bound(m.curve_ids.begin(), m.curve_ids.end(), curve) - m.curve_ids.begin());
  };
  for (std::size_t e = 0; e < m.line_nodes.size(); ++e)
    for (std::size_t id : m.line_nodes[e]) curve_box[curve_slot(m.line_curve[e])].add(m.nodes[id]);
  auto box = [&](const Box& b) {
    out << pr.num(b.min_x) << ' ' << pr.num(b.min_y) << " 0 " << pr.num(b.max_x) << ' '
        << pr.num(b.max_y) << " 0";
  };
  out << "$Entities\n0 " << m.curve_ids.size() << ' ' << m.region_ids.size() << " 0\n";
  for (std::size_t c = 0; c < m.curve_ids.size(); ++c) {
    out << m.curve_ids[c] + 1 << ' ';
    box(curve_box[c]);
    out << " 1 " << m.curve_ids[c] + 1 << " 0\n";
  }
  for (std::size_t s = 0; s < m.region_ids.size(); ++s) {
    out << s + 1 << ' ';
    box(surface_box[s]);
    out << " 1 " << s + 1 << " 0\n";
  }
  out << "$EndEntities\n";

  // Nodes: one block per surface entity (m.nodes is grouped by entity).
  out << "$Nodes\n" << m.region_ids.size() << ' ' << m.nodes.size() << ' '
      << (m.nodes.empty() ? 0 : 1) << ' ' << m.nodes.size() << '\n';
  std::size_t next = 0;
  for (std::size_t s = 0; s < m.region_ids.size(); ++s) {
    std::size_t end = next;
    while (end < m.nodes.size() && m.node_entity[end] == static_cast<int>(s + 1)) ++end;
    out << "2 " << s + 1 << " 0 " << end - next << '\n';
    for (std::size_t i = next; i < end; ++i) out << i + 1 << '\n';
    for (std::size_t i = next; i < end; ++i) {
      pr.point(m.nodes[i]);
      out << '\n';
    }
    next = end;
  }
  out << "$EndNodes\n";

  const std::size_t triangles = m.triangle_nodes.size();
  const std::size_t total = triangles + m.line_nodes.size();
  out << "$Elements\n" << m.region_ids.size() + m.curve_ids.size() << ' ' << total << ' '
      << (total ? 1 : 0) << ' ' << total << '\n';
  for (std::size_t s = 0; s < m.region_ids.size(); ++s) {
    std::vector<std::size_t> block;
    for (std::size_t t = 0; t < triangles; ++t)
      if (m.triangle_entity[t] == static_cast<int>(s + 1)) block.push_back(t);
    out << "2 " << s + 1 << ' ' << kTriangleTypes[m.order] << ' ' << block.size() << '\n';
    for (std::size_t t : block) {
      out << t + 1;
      for (std::size_t id : m.triangle_nodes[t]) out << ' ' << id + 1;
      out << '\n';
    }
  }
  for (std::size_t curve : m.curve_ids) {
    std::vector<std::size_t> block;
    for (std::size_t e = 0; e < m.line_nodes.size(); ++e)
      if (m.line_curve[e] == curve) block.push_back(e);
    out << "1 " << curve + 1 << ' ' << kLineTypes[m.order] << ' ' << block.size() << '\n';
    for (std::size_t e : block) {
      out << triangles + e + 1;
      for (std::size_t id : m.line_nodes[e]) out << ' ' << id + 1;
      out << '\n';
    }
  }
  out << "$EndElements\n";
}

void write_v22(std::ostream& out, const MshModel& m, int digits) {
  Printer pr(out, digits);
  out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
  write_physical_names(out, m);
  out << "$Nodes\n" << m.nodes.size() << '\n';
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    out << i + 1 << ' ';
    pr.point(m.nodes[i]);
    out << '\n';
  }
  out << "$EndNodes\n";
  const std::size_t triangles = m.triangle_nodes.size();
  out << "$Elements\n" << triangles + m.line_nodes.size() << '\n';
  for (std::size_t t = 0; t < triangles; ++t) {
    // tags: physical group, elementary entity
    out << t + 1 << ' ' << kTriangleTypes[m.order] << " 2 " << m.triangle_entity[t] << ' '
        << m.triangle_entity[t];
    for (std::size_t id : m.triangle_nodes[t]) out << ' ' << id + 1;
    out << '\n';
  }
  for (std::size_t e = 0; e < m.line_nodes.size(); ++e) {
    out << triangles + e + 1 << ' ' << kLineTypes[m.order] << " 2 " << m.line_curve[e] + 1 << ' '
        << m.line_curve[e] + 1;
    for (std::size_t id : m.line_nodes[e]) out << ' ' << id + 1;
    out << '\n';
  }
  out << "$EndElements\n";
}

// ---------------------------------------------------------------------------------------
// Reading

struct Token {
  std::string_view text;
  int line;
};

class Tokens {
 public:
  Tokens(std::string_view text, const std::string& name) : name_(name) {
    int line = 1;
    std::size_t i = 0;
    while (i < text.size()) {
      const char c = text[i];
      if (c == '\n') {
        ++line;
        ++i;
      } else if (c == ' ' || c == '\t' || c == '\r') {
        ++i;
      } else {
        std::size_t j = i;
        if (c == '"') {  // a quoted name (PhysicalNames) is one token
          j = i + 1;
          while (j < text.size() && text[j] != '"' && text[j] != '\n') ++j;
          if (j < text.size() && text[j] == '"') ++j;
        } else {
          while (j < text.size() && text[j] != ' ' && text[j] != '\t' && text[j] != '\r' &&
                 text[j] != '\n')
            ++j;
        }
        tokens_.push_back({text.substr(i, j - i), line});
        i = j;
      }
    }
    last_line_ = line;
  }

  bool done() const { return pos_ >= tokens_.size(); }
  int line() const { return done() ? last_line_ : tokens_[pos_].line; }
  const std::string& name() const { return name_; }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(name_ + ":" + std::to_string(line()) + ": " + what);
  }
  std::string_view next(const char* what) {
    if (done()) fail(std::string("unexpected end of file, expected ") + what);
    return tokens_[pos_++].text;
  }
  std::string_view peek() const { return done() ? std::string_view() : tokens_[pos_].text; }
  // Consumes the rest of the current token's line (element node lists).
  std::vector<std::string_view> rest_of_line(int line) {
    std::vector<std::string_view> out;
    while (!done() && tokens_[pos_].line == line) out.push_back(tokens_[pos_++].text);
    return out;
  }
  long long integer(const char* what, long long lo = std::numeric_limits<long long>::min(),
                    long long hi = std::numeric_limits<long long>::max()) {
    const int at = line();
    const std::string_view t = next(what);
    Integer v;
    try {
      v = parse_integer(t);
    } catch (const InputError&) {
      throw InputError(name_ + ":" + std::to_string(at) + ": expected " + what + ", found '" +
                       std::string(t) + "'");
    }
    if (v < lo || v > hi)
      throw InputError(name_ + ":" + std::to_string(at) + ": " + what + " " + std::string(t) +
                       " is out of range");
    return v.convert_to<long long>();
  }
  Rational number(const char* what) {
    const int at = line();
    const std::string_view t = next(what);
    try {
      return parse_rational(t);
    } catch (const InputError& e) {
      throw InputError(name_ + ":" + std::to_string(at) + ": " + what + ": " + e.what());
    }
  }
  void expect(std::string_view word) {
    const int at = line();
    const std::string_view t = next(std::string(word).c_str());
    if (t != word)
      throw InputError(name_ + ":" + std::to_string(at) + ": expected " + std::string(word) +
                       ", found '" + std::string(t) + "'");
  }
  void skip_section(std::string_view name) {
    const std::string end = "$End" + std::string(name.substr(1));
    while (!done() && peek() != end) ++pos_;
    expect(end);
  }

 private:
  std::string name_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  int last_line_ = 1;
};

int triangle_order_of_type(long long type) {
  for (int n = 1; n <= kMaxLagrangeOrder; ++n)
    if (kTriangleTypes[n] == type) return n;
  return 0;
}

bool is_point_or_line_type(long long type) {
  // MSH_PNT, MSH_LIN_2.._7 and MSH_LIN_8.._11 (63..66).
  if (type == 15) return true;
  for (int n = 1; n <= kMaxLagrangeOrder; ++n)
    if (kLineTypes[n] == type) return true;
  return type >= 63 && type <= 66;
}

struct RawTriangle {
  long long tag;
  int order;
  int region;
  std::vector<long long> node_tags;
  int line;
};

struct RawMesh {
  std::map<long long, Point2> nodes;
  std::vector<RawTriangle> triangles;
};

Point2 read_xyz(Tokens& in) {
  const int at = in.line();
  Point2 p{in.number("x coordinate"), in.number("y coordinate")};
  const Rational z = in.number("z coordinate");
  if (z != 0)
    throw InputError(in.name() + ":" + std::to_string(at) +
                     ": node has z = " + to_decimal(z) + "; only planar meshes (z = 0) are supported");
  return p;
}

void add_node(Tokens& in, RawMesh& raw, long long tag, Point2 p, int at) {
  if (!raw.nodes.emplace(tag, std::move(p)).second)
    throw InputError(in.name() + ":" + std::to_string(at) + ": node " + std::to_string(tag) +
                     " is defined twice");
}

// An element's node tags are the rest of its line; checks the count for triangle types.
void read_element_nodes(Tokens& in, RawMesh& raw, long long tag, long long type, int region, int at,
                        std::vector<std::string_view> node_tokens) {
  const int order = triangle_order_of_type(type);
  if (order == 0) {
    if (is_point_or_line_type(type)) return;
    throw InputError(in.name() + ":" + std::to_string(at) + ": element type " +
                     std::to_string(type) +
                     " is not supported (only Lagrange triangles of order 1..6, types 2, 9, 21, "
                     "23, 25, 42)");
  }
  if (node_tokens.size() != triangle_net_size(order))
    throw InputError(in.name() + ":" + std::to_string(at) + ": element type " +
                     std::to_string(type) + " needs " + std::to_string(triangle_net_size(order)) +
                     " nodes, found " + std::to_string(node_tokens.size()));
  RawTriangle t{tag, order, region, {}, at};
  for (std::string_view tok : node_tokens) {
    try {
      t.node_tags.push_back(parse_integer(tok).convert_to<long long>());
    } catch (const InputError&) {
      throw InputError(in.name() + ":" + std::to_string(at) + ": expected a node tag, found '" +
                       std::string(tok) + "'");
    }
  }
  raw.triangles.push_back(std::move(t));
}

void read_nodes_v22(Tokens& in, RawMesh& raw) {
  const long long count = in.integer("number of nodes", 0);
  for (long long k = 0; k < count; ++k) {
    const int at = in.line();
    const long long tag = in.integer("node tag");
    add_node(in, raw, tag, read_xyz(in), at);
  }
  in.expect("$EndNodes");
}

void read_elements_v22(Tokens& in, RawMesh& raw) {
  const long long count = in.integer("number of elements", 0);
  for (long long k = 0; k < count; ++k) {
    const int at = in.line();
    const long long tag = in.integer("element tag");
    const long long type = in.integer("element type");
    const long long ntags = in.integer("number of tags", 0, 1000);
    std::vector<long long> tags;
    for (long long q = 0; q < ntags; ++q) tags.push_back(in.integer("element tag value"));
    int region = 0;
    if (!tags.empty()) region = static_cast<int>(tags[0] != 0 || tags.size() < 2 ? tags[0] : tags[1]);
    read_element_nodes(in, raw, tag, type, region, at, in.rest_of_line(at));
  }
  in.expect("$EndElements");
}

void read_entities_v41(Tokens& in, std::map<long long, int>& surface_region) {
  const long long points = in.integer("number of points", 0);
  const long long curves = in.integer("number of curves", 0);
  const long long surfaces = in.integer("number of surfaces", 0);
  const long long volumes = in.integer("number of volumes", 0);
  for (long long k = 0; k < points; ++k) {
    in.integer("point tag");
    for (int c = 0; c < 3; ++c) in.number("point coordinate");
    const long long nphys = in.integer("number of physical tags", 0);
    for (long long q = 0; q < nphys; ++q) in.integer("physical tag");
  }
  auto entity = [&](bool is_surface) {
    const long long tag = in.integer("entity tag");
    for (int c = 0; c < 6; ++c) in.number("bounding box coordinate");
    const long long nphys = in.integer("number of physical tags", 0);
    std::vector<long long> phys;
    for (long long q = 0; q < nphys; ++q) phys.push_back(in.integer("physical tag"));
    const long long nbound = in.integer("number of bounding entities", 0);
    for (long long q = 0; q < nbound; ++q) in.integer("bounding entity tag");
    if (is_surface) surface_region[tag] = static_cast<int>(phys.empty() ? tag : phys[0]);
  };
  for (long long k = 0; k < curves; ++k) entity(false);
  for (long long k = 0; k < surfaces; ++k) entity(true);
  for (long long k = 0; k < volumes; ++k) entity(false);
  in.expect("$EndEntities");
}

void read_nodes_v41(Tokens& in, RawMesh& raw) {
  const long long blocks = in.integer("number of node blocks", 0);
  in.integer("number of nodes", 0);
  in.integer("minimum node tag");
  in.integer("maximum node tag");
  for (long long b = 0; b < blocks; ++b) {
    const long long dim = in.integer("entity dimension", 0, 3);
    in.integer("entity tag");
    const long long parametric = in.integer("parametric flag", 0, 1);
    const long long count = in.integer("number of nodes in block", 0);
    std::vector<std::pair<long long, int>> tags;
    for (long long k = 0; k < count; ++k) {
      const int at = in.line();
      tags.emplace_back(in.integer("node tag"), at);
    }
    for (long long k = 0; k < count; ++k) {
      Point2 p = read_xyz(in);
      if (parametric)
        for (long long q = 0; q < dim; ++q) in.number("parametric coordinate");
      add_node(in, raw, tags[static_cast<std::size_t>(k)].first, std::move(p),
               tags[static_cast<std::size_t>(k)].second);
    }
  }
  in.expect("$EndNodes");
}

void read_elements_v41(Tokens& in, RawMesh& raw, const std::map<long long, int>& surface_region) {
  const long long blocks = in.integer("number of element blocks", 0);
  in.integer("number of elements", 0);
  in.integer("minimum element tag");
  in.integer("maximum element tag");
  for (long long b = 0; b < blocks; ++b) {
    const int block_line = in.line();
    const long long dim = in.integer("entity dimension", 0, 3);
    const long long entity = in.integer("entity tag");
    const long long type = in.integer("element type");
    const long long count = in.integer("number of elements in block", 0);
    if (dim == 3)
      throw InputError(in.name() + ":" + std::to_string(block_line) +
                       ": volume elements are not supported (2D triangle meshes only)");
    int region = static_cast<int>(entity);
    if (auto it = surface_region.find(entity); dim == 2 && it != surface_region.end())
      region = it->second;
    for (long long k = 0; k < count; ++k) {
      const int at = in.line();
      const long long tag = in.integer("element tag");
      std::vector<std::string_view> nodes = in.rest_of_line(at);
      if (dim < 2) continue;
      read_element_nodes(in, raw, tag, type, region, at, std::move(nodes));
    }
  }
  in.expect("$EndElements");
}

// Triangles are taken in element tag order (4.1 files group them by entity).
Mesh to_bernstein_mesh(RawMesh& raw, const std::string& name) {
  Mesh mesh;
  if (raw.triangles.empty()) throw InputError(name + ": the file has no triangle elements");
  std::stable_sort(raw.triangles.begin(), raw.triangles.end(),
                   [](const RawTriangle& a, const RawTriangle& b) { return a.tag < b.tag; });
  for (std::size_t t = 1; t < raw.triangles.size(); ++t)
    if (raw.triangles[t].tag == raw.triangles[t - 1].tag)
      throw InputError(name + ":" + std::to_string(raw.triangles[t].line) + ": element tag " +
                       std::to_string(raw.triangles[t].tag) + " is used twice");
  mesh.order = raw.triangles.front().order;
  std::map<Point2, std::size_t> index;
  for (const RawTriangle& t : raw.triangles) {
    if (t.order != mesh.order)
      throw InputError(name + ":" + std::to_string(t.line) + ": element of order " +
                       std::to_string(t.order) + " in a file of order " +
                       std::to_string(mesh.order) + " (one element order per file)");
    std::vector<Point2> nodes;
    for (long long tag : t.node_tags) {
      auto it = raw.nodes.find(tag);
      if (it == raw.nodes.end())
        throw InputError(name + ":" + std::to_string(t.line) + ": element refers to node " +
                         std::to_string(tag) + ", which is not defined");
      nodes.push_back(it->second);
    }
    const BezierTriangle b = bernstein_from_lagrange(t.order, nodes);
    MeshElement e;
    e.region = t.region;
    for (const Point2& p : b.net) {
      auto [it, fresh] = index.emplace(p, mesh.points.size());
      if (fresh) mesh.points.push_back(p);
      e.nodes.push_back(it->second);
    }
    mesh.triangles.push_back(std::move(e));
  }
  return mesh;
}

}  // namespace

int gmsh_triangle_type(int order) {
  require_writable_order(order);
  return kTriangleTypes[order];
}

int gmsh_line_type(int order) {
  require_writable_order(order);
  return kLineTypes[order];
}

void write_msh(std::ostream& out, const Mesh& mesh, const MshWriteOptions& options) {
  if (options.version != 4 && options.version != 2)
    throw InputError("MSH version " + std::to_string(options.version) +
                     " is not supported (2 writes 2.2, 4 writes 4.1)");
  const MshModel model = build_model(mesh);
  if (options.version == 4) write_v41(out, model, options.digits);
  else write_v22(out, model, options.digits);
}

void write_msh_file(const std::string& path, const Mesh& mesh, const MshWriteOptions& options) {
  write_file_atomically(path, [&](std::ostream& out) { write_msh(out, mesh, options); });
}

Mesh parse_msh(std::string_view text, const std::string& source_name) {
  Tokens in(text, source_name);
  in.expect("$MeshFormat");
  const int format_line = in.line();
  const std::string_view version = in.next("format version");
  const long long file_type = in.integer("file type", 0, 1);
  in.integer("data size");
  if (file_type != 0)
    throw InputError(source_name + ":" + std::to_string(format_line) +
                     ": binary MSH files are not supported (write ASCII: gmsh -format msh41 or msh22)");
  int major = 0;
  if (version == "4.1") major = 4;
  else if (version.substr(0, 2) == "2.") major = 2;
  else
    throw InputError(source_name + ":" + std::to_string(format_line) + ": MSH version " +
                     std::string(version) + " is not supported (2.2 and 4.1 are)");
  in.expect("$EndMeshFormat");

  RawMesh raw;
  std::map<long long, int> surface_region;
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
      if (major == 4) read_elements_v41(in, raw, surface_region);
      else read_elements_v22(in, raw);
      have_elements = true;
    } else if (section == "$Entities" && major == 4) {
      read_entities_v41(in, surface_region);
    } else {
      in.skip_section(section);
    }
  }
  if (!have_nodes || !have_elements)
    throw InputError(source_name + ": missing " + std::string(have_nodes ? "$Elements" : "$Nodes") +
                     " section");
  return to_bernstein_mesh(raw, source_name);
}

Mesh read_msh(const std::string& path) { return parse_msh(read_file_bytes(path), path); }

}  // namespace certmesh::io
