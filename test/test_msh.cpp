// Tests of the Gmsh MSH writer's rules (io/gmsh_msh.hpp: one line element per mesh edge,
// physical groups and names, entities, nearest-binary64 coordinates) on a small L-shaped
// mesh with every kind of curve edge, and named regression tests of the MSH reader
// (counts, quotes, files without triangles, line elements returned exactly).
#include <doctest/doctest.h>

#include "test_util.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/exact/binary64.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/io/gmsh_msh.hpp"
#include "certmesh/io/lagrange_triangle.hpp"
#include "certmesh/io/mesh_json.hpp"
#include "certmesh/io/mesh_reader.hpp"

using namespace certmesh;
using certmesh::test::contains;
using certmesh::test::input_error_of;

namespace {

// An L of three unit squares scaled by `scale`: A = [0,1]^2 (region 0), B = [1,2]x[0,1]
// (region 1), Q = [0,1]x[1,2] (region 2), two triangles per square (p00 p10 p11) and
// (p00 p11 p01). Input curves (index: where, kind of its edges):
//   0: y = 0, x 0 -> 2                    boundary (2 edges)
//   1: x = 1, y 0 -> 1, listed from A and from B    interface (1 edge)
//   2: diagonal of A, (0,0) -> (1,1), listed twice  embedded (1 edge)
//   3: y = 1, x 0 -> 2: interface between A and Q, then boundary of B   both kinds
//   4: y = 0, x 1 -> 0: coincides with curve 0 on A's bottom            boundary
//   5: no edges;  6: x = 0, y 0 -> 2                                    boundary (2 edges)
struct LMesh {
  Mesh mesh;
  std::size_t A1, A2, B1, B2, Q1, Q2;  // triangle indices
};

LMesh l_mesh(int n, const Rational& scale) {
  LMesh l;
  Mesh& m = l.mesh;
  m.order = n;
  std::map<Point2, std::size_t> index;
  auto add = [&](int x, int y, int region, std::size_t& first, std::size_t& second) {
    const Point2 p00{scale * x, scale * y}, p10{scale * (x + 1), scale * y};
    const Point2 p01{scale * x, scale * (y + 1)}, p11{scale * (x + 1), scale * (y + 1)};
    for (const auto& corners : {std::array<Point2, 3>{p00, p10, p11}, std::array<Point2, 3>{p00, p11, p01}}) {
      MeshElement e;
      e.region = region;
      for (const Point2& p : linear_triangle(corners[0], corners[1], corners[2], n).net) {
        auto [it, fresh] = index.emplace(p, m.points.size());
        if (fresh) m.points.push_back(p);
        e.nodes.push_back(it->second);
      }
      m.triangles.push_back(std::move(e));
    }
    first = m.triangles.size() - 2;
    second = m.triangles.size() - 1;
  };
  add(0, 0, 0, l.A1, l.A2);
  add(1, 0, 1, l.B1, l.B2);
  add(0, 1, 2, l.Q1, l.Q2);
  struct Listed {
    std::size_t curve;
    int t0, t1;  // in halves
    std::size_t triangle;
    int edge;
  };
  const Listed listed[] = {{0, 0, 1, l.A1, 0}, {0, 1, 2, l.B1, 0}, {1, 0, 2, l.A1, 1}, {1, 2, 0, l.B2, 2},
                           {2, 2, 0, l.A1, 2}, {2, 0, 2, l.A2, 0}, {3, 1, 0, l.A2, 1}, {3, 0, 1, l.Q1, 0},
                           {3, 2, 1, l.B2, 1}, {4, 2, 0, l.A1, 0}, {6, 1, 0, l.A2, 2}, {6, 2, 1, l.Q2, 2}};
  for (const Listed& e : listed)
    m.curve_edges.push_back({e.curve, Rational(e.t0, 2), Rational(e.t1, 2), e.triangle, e.edge});
  return l;
}

std::string msh_text(const Mesh& m, int version) {
  std::ostringstream s;
  io::write_msh(s, m, io::MshWriteOptions{version});
  return s.str();
}

// The lines of one $Section ... $EndSection.
std::vector<std::string> section(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> out;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line == "$" + name) inside = true;
    else if (line == "$End" + name) inside = false;
    else if (inside) out.push_back(line);
  }
  return out;
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

long long num(const std::string& s) { return std::stoll(s); }

// The elements of a written file, in file order (physical: 2.2 only, else 0).
struct Element {
  long long tag = 0, type = 0, physical = 0, entity = 0;
  std::vector<long long> nodes;
};

std::vector<Element> elements_of(const std::string& text, int version) {
  const auto lines = section(text, "Elements");
  std::vector<Element> out;
  if (version == 2) {
    for (std::size_t k = 1; k < lines.size(); ++k) {
      const auto w = words(lines[k]);
      Element e{num(w[0]), num(w[1]), num(w[3]), num(w[4]), {}};
      for (std::size_t q = 3 + static_cast<std::size_t>(num(w[2])); q < w.size(); ++q) e.nodes.push_back(num(w[q]));
      out.push_back(std::move(e));
    }
    return out;
  }
  std::size_t k = 1;
  while (k < lines.size()) {
    const auto h = words(lines[k]);
    const std::size_t count = static_cast<std::size_t>(num(h[3]));
    for (std::size_t i = 1; i <= count; ++i) {
      const auto w = words(lines[k + i]);
      Element e{num(w[0]), num(h[2]), 0, num(h[1]), {}};
      for (std::size_t q = 1; q < w.size(); ++q) e.nodes.push_back(num(w[q]));
      out.push_back(std::move(e));
    }
    k += count + 1;
  }
  return out;
}

}  // namespace

TEST_CASE("msh writer: physical groups by curve and edge kind, tags unique across dimensions") {
  const LMesh l = l_mesh(2, Rational(1, 3));
  for (int version : {4, 2}) {
    const std::string text = msh_text(l.mesh, version);
    std::map<long long, std::pair<int, std::string>> groups;  // tag -> (dim, name)
    const auto names = section(text, "PhysicalNames");
    REQUIRE(!names.empty());
    CHECK(num(names[0]) == static_cast<long long>(names.size()) - 1);
    for (std::size_t k = 1; k < names.size(); ++k) {
      const auto w = words(names[k]);
      const std::string name = names[k].substr(names[k].find('"'));
      CHECK(groups.emplace(num(w[1]), std::make_pair(static_cast<int>(num(w[0])), name)).second);  // unique tags
    }
    // C = 7 (curves 0..6), K = 3 regions; curve 3 has a second kind after the regions.
    const std::map<long long, std::pair<int, std::string>> expected = {
        {1, {1, "\"curve 0 boundary\""}},  {2, {1, "\"curve 1 interface\""}}, {3, {1, "\"curve 2 embedded\""}},
        {4, {1, "\"curve 3 boundary\""}},  {5, {1, "\"curve 4 boundary\""}},  {7, {1, "\"curve 6 boundary\""}},
        {8, {2, "\"region 0\""}},          {9, {2, "\"region 1\""}},          {10, {2, "\"region 2\""}},
        {11, {1, "\"curve 3 interface\""}}};
    CHECK(groups == expected);
  }
}

TEST_CASE("msh writer: every curve edge is one line element, in every group of its curves") {
  for (int n = 1; n <= io::kMaxLagrangeOrder; ++n) {
    const LMesh l = l_mesh(n, Rational(1, 3));
    INFO("order ", n);
    // 4.1: line elements per curve entity, physical tags per entity.
    const std::string text41 = msh_text(l.mesh, 4);
    const auto entities = section(text41, "Entities");
    REQUIRE(words(entities[0]) == std::vector<std::string>{"0", "7", "3", "0"});
    std::map<long long, std::vector<long long>> entity_physicals;
    for (std::size_t k = 1; k <= 7; ++k) {
      const auto w = words(entities[k]);
      const long long count = num(w[7]);
      for (long long q = 0; q < count; ++q) entity_physicals[num(w[0])].push_back(num(w[8 + static_cast<std::size_t>(q)]));
      CHECK(num(w[8 + static_cast<std::size_t>(count)]) == 0);  // no bounding points
    }
    // Entity tags are the physical tags; {0, 4} shares curve 0's group: a fresh tag 12.
    const std::map<long long, std::vector<long long>> expected_entities = {
        {1, {1}}, {12, {1, 5}}, {2, {2}}, {3, {3}}, {4, {4}}, {11, {11}}, {7, {7}}};
    CHECK(entity_physicals == expected_entities);
    // Surfaces: region 0 (A, entity 8) is bordered by entities 12 (its bottom, +), 2 (+),
    // 11 (A's top runs against curve 3: -) and 7 (A's left runs down: -); the diagonal is
    // embedded. By entity tag.
    const auto a = words(entities[8]);
    CHECK(a[0] == "8");
    CHECK(std::vector<std::string>(a.begin() + 7, a.end()) == std::vector<std::string>{"1", "8", "4", "2", "-7", "-11", "12"});
    CHECK(words(entities[9])[0] == "9");
    CHECK(words(entities[10])[0] == "10");

    std::map<long long, std::size_t> lines_per_entity;
    std::size_t lines = 0;
    for (const Element& e : elements_of(text41, 4)) {
      if (e.type != io::gmsh_line_type(n)) continue;
      ++lines_per_entity[e.entity];
      ++lines;
      CHECK(e.nodes.size() == static_cast<std::size_t>(n + 1));
    }
    CHECK(lines == 8);  // 12 curve_edges, 8 distinct mesh edges
    const std::map<long long, std::size_t> expected_lines = {{1, 1}, {12, 1}, {2, 1}, {3, 1}, {4, 1}, {11, 1}, {7, 2}};
    CHECK(lines_per_entity == expected_lines);

    // 2.2: one physical tag per element: A's bottom (curves 0 and 4) is in group 1 only.
    const std::vector<Element> elements22 = elements_of(msh_text(l.mesh, 2), 2);
    std::map<long long, std::size_t> per_group;
    for (const Element& e : elements22)
      if (e.type == io::gmsh_line_type(n)) ++per_group[e.physical];
    const std::map<long long, std::size_t> expected_groups = {{1, 2}, {2, 1}, {3, 1}, {4, 1}, {7, 2}, {11, 1}};
    CHECK(per_group == expected_groups);
    CHECK(elements22.size() == l.mesh.triangles.size() + 8);
  }
}

TEST_CASE("msh writer: coordinates are the nearest binary64 of the exact Lagrange nodes") {
  for (int n : {1, 3, 5}) {
    const LMesh l = l_mesh(n, Rational(1, 3));
    for (int version : {4, 2}) {
      INFO("order ", n, " version ", version);
      const std::string text = msh_text(l.mesh, version);
      // Node id -> printed coordinates.
      std::map<long long, std::pair<std::string, std::string>> printed;
      const auto nodes = section(text, "Nodes");
      if (version == 2) {
        for (std::size_t k = 1; k < nodes.size(); ++k) {
          const auto w = words(nodes[k]);
          printed[num(w[0])] = {w[1], w[2]};
          CHECK(w[3] == "0");
        }
      } else {
        std::size_t k = 1;
        while (k < nodes.size()) {
          const std::size_t count = static_cast<std::size_t>(num(words(nodes[k])[3]));
          for (std::size_t i = 0; i < count; ++i) {
            const auto w = words(nodes[k + 1 + count + i]);
            printed[num(nodes[k + 1 + i])] = {w[0], w[1]};
          }
          k += 1 + 2 * count;
        }
      }
      CHECK(printed.size() == static_cast<std::size_t>(num(words(nodes[0])[version == 2 ? 0 : 1])));
      // Triangle t is element t + 1; its nodes in Gmsh order are lagrange_nodes of t.
      std::size_t checked = 0;
      for (const Element& e : elements_of(text, version)) {
        if (e.type != io::gmsh_triangle_type(n)) continue;
        const std::size_t t = static_cast<std::size_t>(e.tag) - 1;
        const std::vector<Point2> exact = io::lagrange_nodes(l.mesh.element(t));
        REQUIRE(e.nodes.size() == exact.size());
        for (std::size_t q = 0; q < exact.size(); ++q) {
          const auto& [x, y] = printed.at(e.nodes[q]);
          CHECK(x == shortest_decimal(*nearest_binary64(exact[q].x)));
          CHECK(y == shortest_decimal(*nearest_binary64(exact[q].y)));
        }
        ++checked;
      }
      CHECK(checked == l.mesh.triangles.size());
    }
  }
}

TEST_CASE("msh reader returns the line elements exactly, with physical tags and names") {
  for (int n : {1, 2, 4}) {  // dyadic nodes: the binary64 coordinates are exact
    const LMesh l = l_mesh(n, Rational(1, 4));
    for (int version : {4, 2}) {
      INFO("order ", n, " version ", version);
      const io::MeshFile f = io::parse_mesh_any(msh_text(l.mesh, version), "l.msh");
      REQUIRE(f.lines.size() == 8);
      std::map<std::string, std::size_t> by_name;
      for (const io::MshLineElement& line : f.lines) {
        REQUIRE(line.physical_tags.size() == line.physical_names.size());
        for (const std::string& name : line.physical_names) ++by_name[name];
        CHECK(line.curve.degree() == n);
        // The curve is an edge of some triangle, exactly, in the direction of its lowest curve.
        bool found = false;
        for (const CurveEdge& ce : l.mesh.curve_edges) {
          BezierCurve e = edge_curve(l.mesh.element(ce.triangle), ce.edge);
          if (ce.t1 < ce.t0) e = reversed(e);
          if (e == line.curve) found = true;
        }
        CHECK(found);
      }
      std::map<std::string, std::size_t> expected = {
          {"curve 0 boundary", 2}, {"curve 1 interface", 1}, {"curve 2 embedded", 1}, {"curve 3 boundary", 1},
          {"curve 3 interface", 1}, {"curve 6 boundary", 2}};
      // The A-bottom edge lies on curves 0 and 4: one element, in both groups in 4.1.
      if (version == 4) expected["curve 4 boundary"] = 1;
      CHECK(by_name == expected);
      std::size_t shared = 0;
      for (const io::MshLineElement& line : f.lines)
        shared += line.physical_tags == (version == 4 ? std::vector<int>{1, 5} : std::vector<int>{1});
      CHECK(shared == (version == 4 ? 1 : 2));
    }
  }
}

// ---------------------------------------------------------------------------------------
// Reader regression tests

namespace {

const std::string kHead41 = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
const std::string kHead22 = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";

// A valid 4.1 file with one block of `listed` nodes (a fan of triangles), the header
// claiming `claimed` nodes and the block `block_count`.
std::string fan41(int claimed, int block_count, int listed) {
  std::ostringstream s;
  s << kHead41 << "$Nodes\n1 " << claimed << " 1 " << listed << "\n2 1 0 " << block_count << '\n';
  for (int i = 1; i <= listed; ++i) s << i << '\n';
  for (int i = 1; i <= listed; ++i) s << (i == 1 ? 0 : 1) << ' ' << (i == 1 ? "0" : to_fraction_string(Rational(i, 1000))) << " 0\n";
  s << "$EndNodes\n$Elements\n1 " << listed - 2 << " 1 " << listed - 2 << "\n2 1 2 " << listed - 2 << '\n';
  for (int i = 2; i < listed; ++i) s << i - 1 << " 1 " << i << ' ' << i + 1 << '\n';
  s << "$EndElements\n";
  return s.str();
}

}  // namespace

TEST_CASE("msh reader regression: a 4.1 $Nodes header claiming 314 nodes when 313 are listed") {
  CHECK(io::parse_msh(fan41(313, 313, 313), "f.msh").triangles.size() == 311);
  const std::string msg = input_error_of([] { io::parse_msh(fan41(314, 313, 313), "f.msh"); });
  INFO(msg);
  CHECK(contains(msg, "f.msh:5:"));  // the $Nodes header line
  CHECK(contains(msg, "claims 314 nodes"));
  CHECK(contains(msg, "313"));
}

TEST_CASE("msh reader regression: a 4.1 node block count one too low reports the count") {
  const std::string msg = input_error_of([] { io::parse_msh(fan41(313, 312, 313), "f.msh"); });
  INFO(msg);
  CHECK(contains(msg, "node count of the block on line 6 is 312"));
  CHECK(contains(msg, "f.msh:319:"));  // where the 313th tag stands instead of coordinates
  CHECK_FALSE(contains(msg, "planar"));
  const std::string high = input_error_of([] { io::parse_msh(fan41(313, 314, 313), "f.msh"); });
  INFO(high);
  CHECK(contains(high, "node count of the block on line 6 is 314"));
  CHECK(contains(high, "f.msh:320:"));
}

TEST_CASE("msh reader regression: an unterminated quoted $PhysicalNames entry") {
  const std::string nodes = "$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n$Elements\n1\n1 2 2 1 1 1 2 3\n$EndElements\n";
  const std::string good = kHead22 + "$PhysicalNames\n1\n2 1 \"my region\"\n$EndPhysicalNames\n" + nodes;
  CHECK(io::parse_msh(good, "p.msh").triangles.size() == 1);
  for (const std::string& bad : {std::string("2 1 \"my region\n"), std::string("2 1 \"\n"), std::string("2 1 region\n")}) {
    const std::string text = kHead22 + "$PhysicalNames\n1\n" + bad + "$EndPhysicalNames\n" + nodes;
    const std::string msg = input_error_of([&] { io::parse_msh(text, "p.msh"); });
    INFO(bad, " -> ", msg);
    CHECK(contains(msg, "p.msh:6:"));
    CHECK(contains(msg, "physical name in quotes"));
  }
  const std::string miscount = kHead22 + "$PhysicalNames\n2\n2 1 \"a\"\n$EndPhysicalNames\n" + nodes;
  CHECK(contains(input_error_of([&] { io::parse_msh(miscount, "p.msh"); }), "found 1 names"));
}

TEST_CASE("mesh files with zero triangles are refused by the MSH and the mesh JSON reader") {
  const std::vector<std::string> files = {
      kHead22 + "$Nodes\n0\n$EndNodes\n$Elements\n0\n$EndElements\n",
      kHead22 + "$Nodes\n2\n1 0 0 0\n2 1 0 0\n$EndNodes\n$Elements\n1\n1 1 2 1 1 1 2\n$EndElements\n",
      kHead41 + "$Nodes\n0 0 0 0\n$EndNodes\n$Elements\n0 0 0 0\n$EndElements\n",
      "{\"format\": \"certmesh-mesh\", \"version\": 1, \"order\": 1,\n \"points\": [[\"0\", \"0\"]],\n"
      " \"triangles\": [],\n \"curve_edges\": []}\n"};
  for (const std::string& text : files) {
    const std::string msg = input_error_of([&] { io::parse_mesh_any(text, "z.mesh"); });
    INFO(text, " -> ", msg);
    CHECK(contains(msg, "z.mesh"));
    CHECK(contains(msg, "no triangles"));
  }
}

TEST_CASE("gmsh -check opens our files without a warning (skipped without gmsh)") {
  if (std::system("command -v gmsh > /dev/null 2>&1") != 0) {
    MESSAGE("gmsh is not installed: skipping (Debian package gmsh)");
    return;
  }
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "certmesh_test_msh_gmsh";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (int n = 1; n <= io::kMaxLagrangeOrder; ++n)
    for (int version : {4, 2}) {
      const std::filesystem::path file = dir / ("l" + std::to_string(n) + "_" + std::to_string(version) + ".msh");
      io::write_msh_file(file.string(), l_mesh(n, Rational(1, 3)).mesh, io::MshWriteOptions{version});
      const std::filesystem::path log = dir / "log.txt";
      const std::string command = "gmsh " + file.string() + " -check > " + log.string() + " 2>&1";
      const int rc = std::system(command.c_str());
      std::ifstream in(log);
      std::string line, warnings;
      bool checked = false;
      while (std::getline(in, line)) {
        if (line.rfind("Warning", 0) == 0 || line.rfind("Error", 0) == 0) warnings += line + "\n";
        if (contains(line, "Done checking mesh coherence")) checked = true;
      }
      INFO("order ", n, " version ", version, ": ", warnings);
      CHECK(rc == 0);
      CHECK(checked);
      CHECK(warnings.empty());
    }
  std::filesystem::remove_all(dir);
}

TEST_CASE("sharp_corner flags: exact JSON, MSH 4.1 and 2.2 element view, VTU cell data; files without them") {
  LMesh l = l_mesh(2, Rational(1));
  for (MeshElement& e : l.mesh.triangles) e.tag = ElementTag::Curve;
  l.mesh.triangles[l.B1].tag = l.mesh.triangles[l.Q2].tag = ElementTag::Corner;
  l.mesh.triangles[l.Q2].sharp_corner = true;
  // exact JSON: the key on every element, read back as written
  std::ostringstream js;
  io::write_mesh_json(js, l.mesh);
  CHECK(contains(js.str(), "\"sharp_corner\": true"));
  const Mesh back = io::parse_mesh_json(js.str(), "flags.json");
  CHECK(back.sharp_corner_known);
  for (std::size_t t = 0; t < back.triangles.size(); ++t) CHECK(back.triangles[t].sharp_corner == (t == l.Q2));
  // an older writer's file (no key anywhere): read as before, not known
  std::string old = js.str();
  for (const char* flag : {", \"sharp_corner\": true", ", \"sharp_corner\": false"})
    for (std::size_t at; (at = old.find(flag)) != std::string::npos;) old.erase(at, std::string(flag).size());
  const Mesh older = io::parse_mesh_json(old, "old.json");
  CHECK_FALSE(older.sharp_corner_known);
  for (const MeshElement& e : older.triangles) CHECK_FALSE(e.sharp_corner);
  // some elements with the key and some without, or the flag on a curve element: refused by name
  std::string mixed = js.str();
  mixed.erase(mixed.rfind(", \"sharp_corner\": false"), std::string(", \"sharp_corner\": false").size());
  CHECK(contains(input_error_of([&] { io::parse_mesh_json(mixed, "mixed.json"); }), "sharp_corner"));
  std::string on_curve = js.str();
  on_curve.replace(on_curve.find("\"sharp_corner\": false"), std::string("\"sharp_corner\": false").size(),
                   "\"sharp_corner\": true");
  CHECK(contains(input_error_of([&] { io::parse_mesh_json(on_curve, "curve.json"); }), "only corner elements"));
  // MSH: the element view, in both versions, read back by our reader
  for (const int version : {4, 2}) {
    CAPTURE(version);
    std::ostringstream ms;
    io::write_msh(ms, l.mesh, {version});
    CHECK(contains(ms.str(), "$ElementData\n1\n\"sharp_corner\"\n"));
    const io::MeshFile f = io::parse_mesh_any(ms.str(), "flags.msh");
    std::size_t flagged = 0;
    for (const MeshElement& e : f.mesh.triangles) flagged += e.sharp_corner;
    CHECK(flagged == 1);
  }
  // no flagged element: no view (other files unchanged)
  l.mesh.triangles[l.Q2].sharp_corner = false;
  std::ostringstream none;
  io::write_msh(none, l.mesh, {4});
  CHECK_FALSE(contains(none.str(), "$ElementData"));
}

TEST_CASE("msh: the input curve named by a physical group of ours") {
  CHECK(io::curve_of_group_name("curve 3 boundary") == std::optional<std::size_t>(3));
  CHECK(io::curve_of_group_name("curve 12 interface") == std::optional<std::size_t>(12));
  CHECK(io::curve_of_group_name("curve 0") == std::optional<std::size_t>(0));
  for (const char* other : {"region 0", "curve", "curve ", "curve x", "curve 3 a b", "curve 3 ", "curve -1", "Curve 3"})
    CHECK_FALSE(io::curve_of_group_name(other).has_value());
}
