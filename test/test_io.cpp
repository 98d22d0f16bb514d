// Tests of the io module: atomic output files, JSON, curve input, mesh JSON, MSH, VTU.
#include <doctest/doctest.h>

#include "test_util.hpp"

#include <algorithm>
#include <map>
#include <filesystem>
#include <random>
#include <set>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

#include "certmesh/exact/error.hpp"
#include "certmesh/exact/binary64.hpp"
#include "certmesh/exact/decimal.hpp"
#include "certmesh/io/atomic_file.hpp"
#include "certmesh/bezier/bernstein.hpp"
#include "certmesh/bezier/curve_ops.hpp"
#include "certmesh/bezier/triangle_ops.hpp"
#include "certmesh/io/curve_json.hpp"
#include "certmesh/io/gmsh_msh.hpp"
#include "certmesh/io/lagrange_triangle.hpp"
#include "certmesh/io/json.hpp"
#include "certmesh/io/mesh_json.hpp"
#include "certmesh/io/sha256.hpp"
#include "certmesh/io/svg_input.hpp"
#include "certmesh/io/triangle_files.hpp"
#include "certmesh/io/vtk_vtu.hpp"

namespace fs = std::filesystem;
using namespace certmesh;

namespace {

fs::path scratch_dir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("certmesh_test_io_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t entries_in(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

}  // namespace

TEST_CASE("write_file_atomically writes the whole content and leaves no temporary") {
  const fs::path dir = scratch_dir("atomic_ok");
  const fs::path target = dir / "out.txt";
  io::write_file_atomically(target.string(), [](std::ostream& o) { o << "first\n"; });
  CHECK(slurp(target) == "first\n");
  io::write_file_atomically(target.string(), [](std::ostream& o) { o << "second\n"; });
  CHECK(slurp(target) == "second\n");
  CHECK(entries_in(dir) == 1);
  fs::remove_all(dir);
}

TEST_CASE("write_file_atomically keeps the old file and removes the temporary on failure") {
  const fs::path dir = scratch_dir("atomic_fail");
  const fs::path target = dir / "out.txt";
  io::write_file_atomically(target.string(), [](std::ostream& o) { o << "old\n"; });
  CHECK_THROWS_AS(io::write_file_atomically(target.string(),
                                            [](std::ostream& o) {
                                              o << "partial";
                                              throw std::logic_error("writer failed");
                                            }),
                  std::logic_error);
  CHECK(slurp(target) == "old\n");
  CHECK(entries_in(dir) == 1);

  // A stream put into a failed state counts as an I/O failure of the output.
  const fs::path fresh = dir / "never.txt";
  CHECK_THROWS_AS(io::write_file_atomically(fresh.string(),
                                            [](std::ostream& o) {
                                              o << "x";
                                              o.setstate(std::ios::badbit);
                                            }),
                  InputError);
  CHECK(!fs::exists(fresh));
  CHECK(entries_in(dir) == 1);
  fs::remove_all(dir);
}

TEST_CASE("write_file_atomically names the path when the directory does not exist") {
  const fs::path dir = scratch_dir("atomic_nodir");
  const std::string target = (dir / "missing" / "out.txt").string();
  try {
    io::write_file_atomically(target, [](std::ostream& o) { o << "x"; });
    FAIL("expected InputError");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find(target) != std::string::npos);
  }
  fs::remove_all(dir);
}

// ---------------------------------------------------------------------------------------
// SHA-256 (FIPS 180-4 / NIST example vectors)


TEST_CASE("sha256 matches the standard test vectors") {
  CHECK(io::sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(io::sha256_hex("abc") ==
        "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(io::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(io::sha256_hex("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmnopqrlmnopqrsmnopqrstnopqrstu") ==
        "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
  CHECK(io::sha256_hex(std::string(1000000, 'a')) ==
        "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_CASE("sha256 does not depend on how the bytes are split into updates") {
  std::mt19937 rng(20261212);
  for (int round = 0; round < 50; ++round) {
    std::string data(rng() % 300, '\0');
    for (char& c : data) c = static_cast<char>(rng() % 256);
    io::Sha256 h;
    std::size_t pos = 0;
    while (pos < data.size()) {
      const std::size_t len = std::min<std::size_t>(data.size() - pos, rng() % 70);
      h.update(std::string_view(data).substr(pos, len));
      pos += len;
    }
    const auto digest = h.finish();
    std::string hex;
    static const char digits[] = "0123456789abcdef";
    for (auto b : digest) {
      hex += digits[b >> 4];
      hex += digits[b & 15];
    }
    CHECK(hex == io::sha256_hex(data));
  }
}

// ---------------------------------------------------------------------------------------
// JSON reader

using certmesh::test::contains;
using certmesh::test::input_error_of;
using certmesh::test::mesh_json_text;

TEST_CASE("json keeps number text, member order and positions") {
  const std::string text = "{\"b\": [1, -0.5e+3, 1E2],\n \"a\": {\"x\": \"\\u00e9\\n\\\"\"},\n  \"z\": null}";
  const io::JsonValue v = io::parse_json(text, "t.json");
  REQUIRE(v.is_object());
  REQUIRE(v.members.size() == 3);
  CHECK(v.members[0].first == "b");
  CHECK(v.members[1].first == "a");
  CHECK(v.members[2].first == "z");
  const io::JsonValue& b = *v.find("b");
  REQUIRE(b.items.size() == 3);
  CHECK(b.items[1].text == "-0.5e+3");
  CHECK(b.items[2].text == "1E2");
  CHECK(b.items[1].line == 1);
  CHECK(b.items[1].column == 11);
  CHECK(io::json_rational(b.items[1], "t.json", "n") == Rational(-500));
  const io::JsonValue& a = *v.find("a");
  CHECK(a.line == 2);
  CHECK(a.column == 7);
  CHECK(a.find("x")->text == "\xc3\xa9\n\"");
  CHECK(v.find("z")->is_null());
  CHECK(v.find("missing") == nullptr);
}

TEST_CASE("json rejects what strict JSON rejects, naming line and column") {
  struct Bad {
    const char* text;
    const char* where;
  };
  const Bad cases[] = {
      {"[1, 2,]", "t:1:7:"},         {"{\"a\": 1,}", "t:1:9:"},  {"[01]", "t:1:3:"},
      {"[1.]", "t:1:4:"},            {"[NaN]", "t:1:2:"},         {"[Infinity]", "t:1:2:"},
      {"[1]\n x", "t:2:2:"},         {"{\"a\": 1, \"a\": 2}", "t:1:10:"},
      {"\"tab\there\"", "t:1:5:"},   {"[\"\\x\"]", "t:1:4:"},     {"", "t:1:1:"},
      {"[\n\n  {\"a\" 1}]", "t:3:8:"}, {"[1 2]", "t:1:4:"},       {"[\"\\ud800\"]", "t:1:9:"},
      {"// c\n[]", "t:1:1:"},        {"[.5]", "t:1:2:"},          {"[+1]", "t:1:2:"},
  };
  for (const Bad& c : cases) {
    const std::string msg = input_error_of([&] { io::parse_json(c.text, "t"); });
    INFO(std::string(c.text), " -> ", msg);
    CHECK(msg.rfind(c.where, 0) == 0);
  }
}

TEST_CASE("json survives deep nesting and long inputs without crashing") {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  CHECK(contains(input_error_of([&] { io::parse_json(deep, "deep"); }), "nesting deeper"));
  const std::string ok_depth = std::string(io::kMaxJsonDepth, '[') +
                               std::string(io::kMaxJsonDepth, ']');
  CHECK(io::parse_json(ok_depth, "ok").is_array());
  std::string big = "[";
  for (int i = 0; i < 200000; ++i) big += (i ? ",\"" : "\"") + std::to_string(i) + "/7\"";
  big += "]";
  const io::JsonValue v = io::parse_json(big, "big");
  REQUIRE(v.items.size() == 200000);
  CHECK(io::json_rational(v.items[199999], "big", "x") == Rational(199999, 7));
}

TEST_CASE("json_quote output parses back to the same bytes") {
  std::mt19937 rng(4242);
  for (int round = 0; round < 300; ++round) {
    std::string s(rng() % 40, '\0');
    // ASCII including every control character, plus some UTF-8 multibyte text.
    for (char& c : s) c = static_cast<char>(rng() % 128);
    if (round % 3 == 0) s += "\xc3\xa9\xe2\x82\xac";
    const io::JsonValue v = io::parse_json(io::json_quote(s), "q");
    REQUIRE(v.is_string());
    CHECK(v.text == s);
  }
}

TEST_CASE("json_integer checks integrality and range") {
  const io::JsonValue v = io::parse_json("[3, 2.5, 1e1, -4, \"5\"]", "i");
  CHECK(io::json_integer(v.items[0], "i", "n", 0, 10) == 3);
  CHECK(contains(input_error_of([&] { io::json_integer(v.items[1], "i", "n", 0, 10); }), "i:1:5:"));
  CHECK(io::json_integer(v.items[2], "i", "n", 0, 10) == 10);
  CHECK(!input_error_of([&] { io::json_integer(v.items[3], "i", "n", 0, 10); }).empty());
  CHECK(!input_error_of([&] { io::json_integer(v.items[4], "i", "n", 0, 10); }).empty());
}

// ---------------------------------------------------------------------------------------
// Curve JSON input

TEST_CASE("curve json reads the Bezier Guarding examples exactly") {
  const std::string path = std::string(CERTMESH_TEST_DATA) + "/bezier-guarding/example1.json";
  const CurveInput in = io::read_curve_json(path);
  REQUIRE(in.curves.size() == 8);
  CHECK(in.source_name == path);
  CHECK(in.curves[0].id == 0);
  CHECK(in.curves[0].curve.degree() == 3);
  CHECK(in.curves[0].source_line == 2);
  CHECK(in.curves[0].curve.poles[0] == Point2{Rational(2475744, 100000), Rational(43278273, 1000000)});
  CHECK(in.curves[0].curve.poles[1].y == Rational(9638393099999999LL, 100000000000000LL));
  CHECK(in.curves[2].curve.degree() == 2);
  // The file is a closed loop: each curve starts exactly where the previous one ends.
  for (std::size_t i = 0; i < in.curves.size(); ++i)
    CHECK(in.curves[i].curve.back() == in.curves[(i + 1) % in.curves.size()].curve.front());
  for (std::size_t i = 1; i < in.curves.size(); ++i)
    CHECK(in.curves[i].source_line > in.curves[i - 1].source_line);

  const CurveInput in2 = io::read_curve_json(std::string(CERTMESH_TEST_DATA) +
                                             "/bezier-guarding/example2.json");
  CHECK(in2.curves.size() == 2);
}

TEST_CASE("curve json: numbers exact as written, fractions, Line entries, ignored fields") {
  const CurveInput in = io::read_curve_json(std::string(CERTMESH_TEST_DATA) + "/io/exact_numbers.json");
  REQUIRE(in.curves.size() == 2);
  const BezierCurve& c = in.curves[0].curve;
  CHECK(in.curves[0].id == 10);
  CHECK(in.curves[0].source_line == 2);
  REQUIRE(c.degree() == 2);
  CHECK(c.poles[0] == Point2{Rational(1, 10), Rational(-1, 400)});
  CHECK(c.poles[1] == Point2{Rational(1, 3), Rational(100)});
  CHECK(c.poles[2].x == 0);
  CHECK(in.curves[1].id == 1);  // no curve_id: the index
  CHECK(in.curves[1].source_line == 4);
  CHECK(in.curves[1].curve.degree() == 1);
  CHECK(in.curves[1].curve.front() == c.back());
  CHECK(in.curves[1].curve.back() == Point2{Rational(-1, 2), Rational(1, 10)});
}

TEST_CASE("curve json: bad files give an InputError naming file, line and curve") {
  struct Bad {
    const char* file;
    std::vector<std::string> must_mention;
  };
  const std::vector<Bad> cases = {
      {"bad_degree.json", {":2:", "curve 1", "curve_id 7", "degree 3", "3 poles"}},
      {"one_pole.json", {":1:", "curve 0", "curve_id 3", "at least 2 poles"}},
      {"zero_length.json", {":1:", "curve_id 4", "zero-length"}},
      {"unknown_type.json", {":1:", "curve_id 5", "unknown type \"Arc\""}},
      {"missing_end.json", {":1:", "curve_id 6", "missing member \"end\""}},
      {"non_numeric.json", {":2:", "curve_id 8", "start y", "zero"}},
      {"nan.json", {":1:", "NaN"}},
      {"truncated.json", {":3:", "end of file"}},
  };
  for (const Bad& c : cases) {
    const std::string path = std::string(CERTMESH_TEST_DATA) + "/io/" + c.file;
    const std::string msg = input_error_of([&] { io::read_curve_json(path); });
    INFO(c.file, " -> ", msg);
    CHECK(msg.rfind(path + ":", 0) == 0);
    for (const std::string& word : c.must_mention) CHECK(contains(msg, word));
  }
  CHECK(contains(input_error_of([] { io::read_curve_json("/nonexistent/curves.json"); }),
                 "/nonexistent/curves.json"));
  CHECK(contains(input_error_of([] { io::parse_curve_json("{}", "s"); }), "array of curves"));
  CHECK(contains(input_error_of([] { io::parse_curve_json("[]", "s"); }), "empty"));
  CHECK(contains(input_error_of([] {
          io::parse_curve_json("[{\"type\":\"Line\",\"start\":[0,0,0],\"end\":[1,1]}]", "s");
        }),
                 "[x, y]"));
}

// ---------------------------------------------------------------------------------------
// Exact mesh JSON

namespace {

Rational random_rational(std::mt19937& rng) {
  const long long num = static_cast<long long>(rng() % 2000001) - 1000000;
  const long long den = static_cast<long long>(rng() % 1000) + 1;
  if (rng() % 4 == 0) {  // a few huge values: exactness must not depend on size
    Integer big = Integer(num) * Integer(1000000007LL) * Integer(998244353LL) * Integer(num);
    return Rational(big, Integer(den));
  }
  return Rational(num, den);
}

Mesh random_mesh(std::mt19937& rng) {
  Mesh m;
  m.order = 1 + static_cast<int>(rng() % 6);
  const std::size_t point_count = 3 + rng() % 40;
  for (std::size_t i = 0; i < point_count; ++i)
    m.points.push_back(Point2{random_rational(rng), random_rational(rng)});
  const std::size_t triangle_count = rng() % 12;
  for (std::size_t t = 0; t < triangle_count; ++t) {
    MeshElement e;
    for (std::size_t k = 0; k < triangle_net_size(m.order); ++k) e.nodes.push_back(rng() % point_count);
    e.tag = static_cast<ElementTag>(rng() % 3);
    e.region = static_cast<int>(rng() % 5) - 1;
    if (rng() % 3) e.sj_lower = random_rational(rng);
    if (rng() % 3) e.mips_upper = random_rational(rng);
    m.triangles.push_back(std::move(e));
  }
  if (triangle_count > 0) {
    for (std::size_t c = 0; c < rng() % 8; ++c) {
      CurveEdge ce;
      ce.curve = rng() % 10;
      ce.t0 = random_rational(rng);
      ce.t1 = random_rational(rng);
      ce.triangle = rng() % triangle_count;
      ce.edge = static_cast<int>(rng() % 3);
      m.curve_edges.push_back(ce);
    }
  }
  m.params["mu"] = "5";
  m.params["tan_phi"] = "109/200";
  if (rng() % 2) {
    m.provenance["certmesh"] = "0.1";
    m.provenance["input"] = "dir/with \"quotes\"\\and\ttab.json";
    m.provenance["options.rho"] = "1/2";
    m.provenance["options.order"] = "3";
  }
  return m;
}

void check_same_mesh(const Mesh& a, const Mesh& b) {
  CHECK(a.order == b.order);
  CHECK(a.points == b.points);
  REQUIRE(a.triangles.size() == b.triangles.size());
  for (std::size_t t = 0; t < a.triangles.size(); ++t) {
    CHECK(a.triangles[t].nodes == b.triangles[t].nodes);
    CHECK(a.triangles[t].tag == b.triangles[t].tag);
    CHECK(a.triangles[t].region == b.triangles[t].region);
    CHECK(a.triangles[t].sj_lower == b.triangles[t].sj_lower);
    CHECK(a.triangles[t].mips_upper == b.triangles[t].mips_upper);
  }
  REQUIRE(a.curve_edges.size() == b.curve_edges.size());
  for (std::size_t c = 0; c < a.curve_edges.size(); ++c) {
    CHECK(a.curve_edges[c].curve == b.curve_edges[c].curve);
    CHECK(a.curve_edges[c].t0 == b.curve_edges[c].t0);
    CHECK(a.curve_edges[c].t1 == b.curve_edges[c].t1);
    CHECK(a.curve_edges[c].triangle == b.curve_edges[c].triangle);
    CHECK(a.curve_edges[c].edge == b.curve_edges[c].edge);
  }
  CHECK(a.params == b.params);
  CHECK(a.provenance == b.provenance);
}

}  // namespace

TEST_CASE("mesh json round trip is exact and writing is deterministic") {
  std::mt19937 rng(777);
  for (int round = 0; round < 60; ++round) {
    const Mesh m = random_mesh(rng);
    const std::string text = mesh_json_text(m);
    if (m.triangles.empty()) {  // written, but refused on reading, as MSH files are
      CHECK(contains(input_error_of([&] { io::parse_mesh_json(text, "round"); }), "no triangles"));
      continue;
    }
    const Mesh back = io::parse_mesh_json(text, "round");
    check_same_mesh(m, back);
    CHECK(mesh_json_text(back) == text);
    // The output is the JSON of FORMATS.md that other parsers accept too.
    const io::JsonValue doc = io::parse_json(text, "doc");
    CHECK(doc.find("format")->text == "certmesh-mesh");
    CHECK(doc.find("points")->items.size() == m.points.size());
    if (!m.provenance.empty()) CHECK(doc.find("provenance")->find("options")->find("rho")->text == "1/2");
  }
}

TEST_CASE("mesh json weights: version 2 only when some weight is not 1, exact round trip") {
  std::mt19937 rng(4242);
  for (int round = 0; round < 30; ++round) {
    Mesh m = random_mesh(rng);
    if (m.triangles.empty()) continue;
    const std::string plain = mesh_json_text(m);
    // all weights 1: the same bytes as without weights (version 1, no "weights" key)
    m.point_weights.assign(m.points.size(), Rational(1));
    CHECK(mesh_json_text(m) == plain);
    CHECK(!m.is_rational());
    if (m.points.empty()) continue;
    m.point_weights[rng() % m.points.size()] = Rational(static_cast<long>(rng() % 9 + 4), 3);
    const std::string text = mesh_json_text(m);
    const io::JsonValue doc = io::parse_json(text, "doc");
    CHECK(doc.find("version")->text == "2");
    const Mesh back = io::parse_mesh_json(text, "round");
    check_same_mesh(m, back);
    CHECK(back.point_weights == m.point_weights);
    CHECK(back.is_rational());
    CHECK(mesh_json_text(back) == text);
    CHECK(back.is_valid() == m.is_valid());
  }
}

TEST_CASE("mesh json file writing and provenance of the input") {
  const fs::path dir = scratch_dir("mesh_json");
  const fs::path input = dir / "in.json";
  { std::ofstream(input, std::ios::binary) << "abc"; }
  std::mt19937 rng(31);
  Mesh m = random_mesh(rng);
  io::record_input_provenance(m, input.string());
  CHECK(m.provenance["input_sha256"] == io::sha256_hex("abc"));
  const fs::path out = dir / "mesh.json";
  io::write_mesh_json_file(out.string(), m);
  check_same_mesh(m, io::read_mesh_json(out.string()));
  CHECK(slurp(out) == mesh_json_text(m));
  fs::remove_all(dir);
}

TEST_CASE("mesh json reader validates and names the line") {
  const std::string head = "{\"format\": \"certmesh-mesh\", \"version\": 1, \"order\": 1,\n";
  const std::string points = " \"points\": [[\"0\", \"0\"], [\"1\", \"0\"],\n [\"0\", \"1\"]],\n";
  struct Bad {
    std::string text;
    std::vector<std::string> must_mention;
  };
  const std::vector<Bad> cases = {
      {head + points + " \"triangles\": [\n{\"nodes\": [0, 1], \"tag\": \"free\", \"region\": 0}]}",
       {"m:5:", "needs 3 nodes"}},
      {head + points + " \"triangles\": [\n{\"nodes\": [0, 1, 3], \"tag\": \"free\", \"region\": 0}]}",
       {"m:5:", "[0, 2]"}},
      {head + points + " \"triangles\": [\n{\"nodes\": [0, 1, 2], \"tag\": \"odd\", \"region\": 0}]}",
       {"m:5:", "tag"}},
      {head + points +
           " \"triangles\": [{\"nodes\": [0, 1, 2], \"tag\": \"free\", \"region\": 0}],\n"
           " \"curve_edges\": [\n{\"curve\": 0, \"t0\": \"0\", \"t1\": \"1\", \"triangle\": 1, \"edge\": 0}]}",
       {"m:6:", "triangle"}},
      {head + points +
           " \"triangles\": [{\"nodes\": [0, 1, 2], \"tag\": \"free\", \"region\": 0}],\n"
           " \"curve_edges\": [\n{\"curve\": 0, \"t0\": \"0\", \"t1\": \"1\", \"triangle\": 0, \"edge\": 3}]}",
       {"m:6:", "edge"}},
      {head + " \"points\": [[\"0\", \"1/0\"]], \"triangles\": []}", {"m:2:", "point 0 y"}},
      {"{\"format\": \"certmesh-mesh\", \"version\": 3, \"order\": 1}", {"m:1:", "version 3"}},
      {"{\"format\": \"other\", \"version\": 1}", {"m:1:", "certmesh-mesh"}},
      {"{\"format\": \"certmesh-mesh\", \"version\": 1, \"order\": 0}", {"m:1:", "order"}},
      {head + points + "\"triangles\": 3}", {"m:4:", "expected an array"}},
      {head + " \"points\": []}", {"m:1:", "missing member \"triangles\""}},
  };
  for (const Bad& c : cases) {
    const std::string msg = input_error_of([&] { io::parse_mesh_json(c.text, "m"); });
    INFO(std::string(c.text), " -> ", msg);
    CHECK(!msg.empty());
    for (const std::string& word : c.must_mention) CHECK(contains(msg, word));
  }
}

// ---------------------------------------------------------------------------------------
// Lagrange nodes (Gmsh/VTK order) and the exact Bernstein conversion

TEST_CASE("lagrange node order follows the Gmsh/VTK rule") {
  using Idx = std::array<int, 3>;
  // Gmsh MTriangle6: 3 on edge 0-1, 4 on edge 1-2, 5 on edge 2-0.
  CHECK(io::lagrange_node_order(2) ==
        std::vector<Idx>{{2, 0, 0}, {0, 2, 0}, {0, 0, 2}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}});
  // Cubic: edges stepped from their first vertex, then the centre.
  CHECK(io::lagrange_node_order(3) ==
        std::vector<Idx>{{3, 0, 0}, {0, 3, 0}, {0, 0, 3}, {2, 1, 0}, {1, 2, 0}, {0, 2, 1},
                         {0, 1, 2}, {1, 0, 2}, {2, 0, 1}, {1, 1, 1}});
  // Quartic interior: a linear triangle whose corners sit next to v0, v1, v2.
  const auto q = io::lagrange_node_order(4);
  CHECK(q[12] == Idx{2, 1, 1});
  CHECK(q[13] == Idx{1, 2, 1});
  CHECK(q[14] == Idx{1, 1, 2});
  for (int n = 1; n <= io::kMaxLagrangeOrder; ++n) {
    const auto order = io::lagrange_node_order(n);
    REQUIRE(order.size() == triangle_net_size(n));
    std::set<Idx> seen(order.begin(), order.end());
    CHECK(seen.size() == order.size());
    for (const Idx& ijk : order) CHECK(ijk[0] + ijk[1] + ijk[2] == n);
    // Edge l's inner nodes lie on edge l (the barycentric of the opposite vertex is 0).
    for (int l = 0; l < 3; ++l)
      for (int s = 0; s < n - 1; ++s) CHECK(order[static_cast<std::size_t>(3 + l * (n - 1) + s)][(l + 2) % 3] == 0);
    if (n >= 3) {
      for (std::size_t p = 3 * static_cast<std::size_t>(n); p < order.size(); ++p)
        CHECK(std::min({order[p][0], order[p][1], order[p][2]}) >= 1);
    }
    const auto line = io::lagrange_line_order(n);
    CHECK(line.front() == 0);
    CHECK(line[1] == n);
  }
  CHECK_THROWS_AS(io::lagrange_node_order(7), InputError);
}

namespace {

Rational small_dyadic(std::mt19937& rng, int bits) {
  return Rational(static_cast<long long>(rng() % 201) - 100, 1LL << bits);
}

BezierTriangle random_triangle(std::mt19937& rng, int n) {
  BezierTriangle t{n, {}};
  for (std::size_t k = 0; k < triangle_net_size(n); ++k)
    t.net.push_back(Point2{random_rational(rng), random_rational(rng)});
  return t;
}

}  // namespace

TEST_CASE("lagrange nodes are the map's values and convert back exactly") {
  std::mt19937 rng(99);
  for (int n = 1; n <= io::kMaxLagrangeOrder; ++n) {
    // An affine map's nodes are the equispaced points of its triangle.
    const Point2 a{Rational(1, 3), Rational(-2)}, b{Rational(5), Rational(1, 7)}, c{Rational(-1), Rational(4)};
    const auto nodes = io::lagrange_nodes(linear_triangle(a, b, c, n));
    const auto order = io::lagrange_node_order(n);
    for (std::size_t p = 0; p < nodes.size(); ++p) {
      const Point2 expect = Rational(order[p][0], n) * a + Rational(order[p][1], n) * b +
                            Rational(order[p][2], n) * c;
      CHECK(nodes[p] == expect);
    }
    for (int round = 0; round < 5; ++round) {
      const BezierTriangle t = random_triangle(rng, n);
      const auto values = io::lagrange_nodes(t);
      for (std::size_t p = 0; p < values.size(); ++p)
        CHECK(values[p] == evaluate(t, Bary{Rational(order[p][0], n), Rational(order[p][1], n),
                                            Rational(order[p][2], n)}));
      const BezierTriangle back = io::bernstein_from_lagrange(n, values);
      CHECK(back.degree == n);
      CHECK(back.net == t.net);
    }
  }
  CHECK_THROWS_AS(io::bernstein_from_lagrange(2, std::vector<Point2>(5)), InputError);
}

// ---------------------------------------------------------------------------------------
// Gmsh MSH

namespace {

// A conforming k x k grid of squares split into triangles (CCW), order n, with shared
// control points moved by random dyadic offsets; curve 0 along the bottom (with the
// curve's direction), curve 3 along the left side (against it).
Mesh grid_mesh(std::mt19937& rng, int k, int n, int offset_bits) {
  Mesh m;
  m.order = n;
  std::map<Point2, std::size_t> index;
  auto point_id = [&](const Point2& p) {
    auto [it, fresh] = index.emplace(p, m.points.size());
    if (fresh) m.points.push_back(p);
    return it->second;
  };
  auto add_triangle = [&](Point2 a, Point2 b, Point2 c, int region) {
    MeshElement e;
    e.region = region;
    for (const Point2& p : linear_triangle(a, b, c, n).net) e.nodes.push_back(point_id(p));
    m.triangles.push_back(std::move(e));
  };
  for (int y = 0; y < k; ++y)
    for (int x = 0; x < k; ++x) {
      const Point2 p00{Rational(x), Rational(y)}, p10{Rational(x + 1), Rational(y)};
      const Point2 p01{Rational(x), Rational(y + 1)}, p11{Rational(x + 1), Rational(y + 1)};
      const int region = x < k / 2 ? 0 : 5;
      add_triangle(p00, p10, p11, region);  // edge 0 is the bottom side of the square
      add_triangle(p00, p11, p01, region);  // edge 2 runs down the left side
      if (y == 0) m.curve_edges.push_back({0, Rational(x, k), Rational(x + 1, k), m.triangles.size() - 2, 0});
      if (x == 0) m.curve_edges.push_back({3, Rational(y, k), Rational(y + 1, k), m.triangles.size() - 1, 2});
    }
  for (Point2& p : m.points) {
    p.x += small_dyadic(rng, offset_bits);
    p.y += small_dyadic(rng, offset_bits);
  }
  return m;
}

std::string msh_text(const Mesh& m, int version) {
  std::ostringstream s;
  io::MshWriteOptions options;
  options.version = version;
  io::write_msh(s, m, options);
  return s.str();
}

Rational abs_of(const Rational& r) { return r < 0 ? -r : r; }

// Physical tag of a grid_mesh region in our MSH files: C + 1 + s with C = 4 (curves 0..3)
// and s the rank of the region among 0 and 5 (io/gmsh_msh.hpp).
int region_tag(int region) { return region == 0 ? 5 : 6; }

// Elementwise |a - b| <= tol for two meshes of the same structure (as Bernstein nets).
void check_close_meshes(const Mesh& written, const Mesh& read, const Rational& tol) {
  REQUIRE(read.order == written.order);
  REQUIRE(read.triangles.size() == written.triangles.size());
  for (std::size_t t = 0; t < written.triangles.size(); ++t) {
    const BezierTriangle a = written.element(t), b = read.element(t);
    REQUIRE(a.net.size() == b.net.size());
    for (std::size_t q = 0; q < a.net.size(); ++q) {
      CHECK(abs_of(a.net[q].x - b.net[q].x) <= tol);
      CHECK(abs_of(a.net[q].y - b.net[q].y) <= tol);
    }
    CHECK(read.triangles[t].region == region_tag(written.triangles[t].region));
  }
}

// The same elements in any order (Gmsh renumbers elements when it saves), matched by
// control nets within tol; regions map to their physical groups (region_tag).
void check_same_elements_any_order(const Mesh& written, const Mesh& read, const Rational& tol) {
  REQUIRE(read.order == written.order);
  REQUIRE(read.triangles.size() == written.triangles.size());
  std::vector<bool> used(read.triangles.size(), false);
  for (std::size_t t = 0; t < written.triangles.size(); ++t) {
    const BezierTriangle a = written.element(t);
    bool found = false;
    for (std::size_t r = 0; r < read.triangles.size() && !found; ++r) {
      if (used[r]) continue;
      const BezierTriangle b = read.element(r);
      bool close = true;
      for (std::size_t q = 0; q < a.net.size() && close; ++q)
        close = abs_of(a.net[q].x - b.net[q].x) <= tol && abs_of(a.net[q].y - b.net[q].y) <= tol;
      if (close) {
        used[r] = true;
        found = true;
        CHECK(read.triangles[r].region == region_tag(written.triangles[t].region));
      }
    }
    CHECK(found);
  }
}

std::size_t count_distinct_lagrange_nodes(const Mesh& m) {
  std::set<Point2> all;
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (const Point2& p : io::lagrange_nodes(m.element(t))) all.insert(p);
  return all.size();
}

}  // namespace

TEST_CASE("msh 4.1 and 2.2 round trips: exact for dyadic nodes, within binary64 rounding otherwise") {
  std::mt19937 rng(2026);
  for (int n = 1; n <= io::kMaxLagrangeOrder; ++n) {
    for (int version : {4, 2}) {
      const Mesh m = grid_mesh(rng, 3, n, 3);
      const std::string text = msh_text(m, version);
      CHECK(text == msh_text(m, version));  // deterministic
      const Mesh back = io::parse_msh(text, "rt.msh");
      INFO("order ", n, " version ", version);
      // Nodes are exact binary64 values when n is a power of two (dyadic values).
      const bool exact = (n == 1 || n == 2 || n == 4);
      check_close_meshes(m, back, exact ? Rational(0) : Rational(1, 1000000000000LL));
    }
  }
}

TEST_CASE("msh writer: counts, types, physical groups, shared nodes") {
  std::mt19937 rng(5);
  for (int n = 1; n <= io::kMaxLagrangeOrder; ++n) {
    const Mesh m = grid_mesh(rng, 2, n, 4);
    const std::string text = msh_text(m, 2);
    std::istringstream in(text);
    std::string line;
    std::size_t nodes = 0, elements = 0;
    std::map<int, std::size_t> by_type;
    while (std::getline(in, line)) {
      if (line == "$Nodes") {
        in >> nodes;
      } else if (line == "$Elements") {
        in >> elements;
        for (std::size_t e = 0; e < elements; ++e) {
          long long tag, type;
          in >> tag >> type;
          std::getline(in, line);
          ++by_type[static_cast<int>(type)];
        }
      }
    }
    CHECK(nodes == count_distinct_lagrange_nodes(m));
    CHECK(elements == m.triangles.size() + m.curve_edges.size());
    CHECK(by_type[io::gmsh_triangle_type(n)] == m.triangles.size());
    CHECK(by_type[io::gmsh_line_type(n)] == m.curve_edges.size());
    CHECK(contains(text, "2 5 \"region 0\""));
    CHECK(contains(text, "2 6 \"region 5\""));
    CHECK(contains(text, "1 1 \"curve 0 boundary\""));
    CHECK(contains(text, "1 4 \"curve 3 boundary\""));
  }
  const int types[] = {2, 9, 21, 23, 25, 42};
  const int lines[] = {1, 8, 26, 27, 28, 62};
  for (int n = 1; n <= 6; ++n) {
    CHECK(io::gmsh_triangle_type(n) == types[n - 1]);
    CHECK(io::gmsh_line_type(n) == lines[n - 1]);
  }
}

TEST_CASE("msh line elements carry the curve's nodes in the curve's direction") {
  std::mt19937 rng(8);
  const int n = 3;
  const Mesh m = grid_mesh(rng, 2, n, 4);
  const Mesh back = io::parse_msh(msh_text(m, 4), "l.msh");
  const std::string text = msh_text(m, 2);
  // Parse node coordinates and line elements of the 2.2 text; each line element's nodes
  // must be the edge curve evaluated at t = 0, 1, 1/3, 2/3 along the input curve direction.
  std::istringstream in(text);
  std::string line;
  std::map<long long, std::pair<Rational, Rational>> coords;
  int checked = 0;
  while (std::getline(in, line)) {
    if (line == "$Nodes") {
      std::size_t count;
      in >> count;
      for (std::size_t i = 0; i < count; ++i) {
        long long id;
        std::string x, y, z;
        in >> id >> x >> y >> z;
        coords[id] = {parse_rational(x), parse_rational(y)};
      }
    }
    if (line == "$Elements") {
      std::size_t count;
      in >> count;
      for (std::size_t e = 0; e < count; ++e) {
        long long tag, type, ntags, phys, ent;
        in >> tag >> type >> ntags >> phys >> ent;
        std::vector<long long> ids(type == io::gmsh_line_type(n) ? n + 1 : triangle_net_size(n));
        for (auto& id : ids) in >> id;
        if (type != io::gmsh_line_type(n)) continue;
        // The line is exactly one of its curve's edges, nodes at t = 0, 1, 1/3, 2/3 along it.
        int matches = 0;
        for (const CurveEdge& ce : m.curve_edges) {
          if (phys != static_cast<long long>(ce.curve) + 1) continue;
          BezierCurve edge = edge_curve(m.element(ce.triangle), ce.edge);
          if (ce.t1 < ce.t0) edge = reversed(edge);
          const auto order = io::lagrange_line_order(n);
          bool all = true;
          for (std::size_t q = 0; q < ids.size(); ++q) {
            const Point2 expect = evaluate(edge, Rational(order[q], n));
            all = all && abs_of(coords[ids[q]].first - expect.x) < Rational(1, 1000000000000LL) &&
                  abs_of(coords[ids[q]].second - expect.y) < Rational(1, 1000000000000LL);
          }
          matches += all;
        }
        CHECK(matches == 1);
        CHECK(ent == phys);  // entity tags are the physical tags
        ++checked;
      }
    }
  }
  CHECK(checked == static_cast<int>(m.curve_edges.size()));
  CHECK(back.triangles.size() == m.triangles.size());
}

TEST_CASE("msh reader: bad files give errors with the line") {
  const std::string head41 = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  const std::string head22 = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
  const std::string nodes22 = "$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n";
  struct Bad {
    std::string text;
    std::vector<std::string> must_mention;
  };
  const std::vector<Bad> cases = {
      {"$MeshFormat\n4.1 1 8\n$EndMeshFormat\n", {"b.msh:2:", "binary"}},
      {"$MeshFormat\n3.0 0 8\n$EndMeshFormat\n", {"b.msh:2:", "version 3.0"}},
      {head22 + nodes22 + "$Elements\n1\n1 3 2 1 1 1 2 3 3\n$EndElements\n", {"b.msh:12:", "type 3"}},
      {head22 + nodes22 + "$Elements\n1\n1 2 2 1 1 1 2 4\n$EndElements\n", {"b.msh:12:", "node 4"}},
      {head22 + nodes22 + "$Elements\n1\n1 2 2 1 1 1 2\n$EndElements\n", {"b.msh:12:", "needs 3 nodes"}},
      {head22 + "$Nodes\n1\n1 0 0 0.5\n$EndNodes\n", {"b.msh:6:", "z = 0.5"}},
      {head22 + "$Nodes\n1\n1 0 zero 0\n$EndNodes\n", {"b.msh:6:", "y coordinate"}},
      {head22 + "$Nodes\n2\n1 0 0 0\n", {"end of file"}},
      {head22 + nodes22 +
           "$Elements\n2\n1 2 2 1 1 1 2 3\n2 9 2 1 1 1 2 3 1 2 3\n$EndElements\n",
       {"b.msh:13:", "one element order"}},
      {head22 + nodes22 + "$Elements\n1\n1 1 2 1 1 1 2\n$EndElements\n", {"no triangle"}},
      {head41 + "$Nodes\n1 1 1 1\n2 1 0 1\n1\n0 0\n$EndNodes\n", {"b.msh:8:", "3 coordinates", "found 2 values"}},
      {head41 + "$Nodes\n1 1 1 1\n3 1 0 1\n1\n0 0 0\n$EndNodes\n$Elements\n1 1 1 1\n3 1 4 1\n1 1 1 1 1\n$EndElements\n",
       {"b.msh:12:", "volume"}},
  };
  for (const Bad& c : cases) {
    const std::string msg = input_error_of([&] { io::parse_msh(c.text, "b.msh"); });
    INFO(c.text, " -> ", msg);
    CHECK(!msg.empty());
    for (const std::string& word : c.must_mention) CHECK(contains(msg, word));
  }
}

TEST_CASE("msh reader accepts other programs' files: parametric nodes, extra sections") {
  // A 4.1 file as Gmsh writes it for a second-order triangle (one node block on a curve
  // with parametric coordinates, an unknown section, a point element).
  const std::string text =
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
      "$Comment\nanything here\n$EndComment\n"
      "$Entities\n1 0 1 0\n1 0 0 0 0\n7 0 0 0 1 1 0 1 3 0\n$EndEntities\n"
      "$Nodes\n2 6 1 6\n"
      "1 9 1 2\n1\n4\n0 0 0 0\n0.5 0 0 0.5\n"
      "2 7 0 4\n2\n3\n5\n6\n1 0 0\n0 1 0\n0.5 0.5 0\n0 0.5 0\n$EndNodes\n"
      "$Elements\n2 2 1 2\n0 1 15 1\n1 1\n2 7 9 1\n2 1 2 3 4 5 6\n$EndElements\n";
  const Mesh m = io::parse_msh(text, "g.msh");
  REQUIRE(m.triangles.size() == 1);
  CHECK(m.order == 2);
  CHECK(m.triangles[0].region == 3);
  const BezierTriangle t = m.element(0);
  // Straight-sided: the Bernstein net is the equispaced grid of the corners.
  CHECK(t.net == linear_triangle(Point2{Rational(0), Rational(0)}, Point2{Rational(1), Rational(0)},
                                 Point2{Rational(0), Rational(1)}, 2).net);
}

namespace {

// Signed area enclosed by a Bézier triangle's boundary, by Green's theorem:
// 1/2 sum over edges of int (x y' - y x') dt, with
// int_0^1 B_i^n B_j^m dt = C(n,i) C(m,j) / (C(n+m, i+j) (n+m+1)).
Rational bezier_triangle_area(const BezierTriangle& b) {
  const int n = b.degree;
  Rational twice_area = 0;
  for (int l = 0; l < 3; ++l) {
    const std::vector<Point2> p = edge_net(b, l);
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j < n; ++j) {
        const Point2 d = Rational(n) * (p[static_cast<std::size_t>(j + 1)] - p[static_cast<std::size_t>(j)]);
        const Rational w = Rational(binomial(n, i) * binomial(n - 1, j)) /
                           Rational(binomial(2 * n - 1, i + j) * Integer(2 * n));
        twice_area += w * (p[static_cast<std::size_t>(i)].x * d.y - p[static_cast<std::size_t>(i)].y * d.x);
      }
  }
  return twice_area / 2;
}

}  // namespace

TEST_CASE("our reader reads gmsh's own high-order meshes (skipped without gmsh)") {
  if (std::system("command -v gmsh > /dev/null 2>&1") != 0) {
    MESSAGE("gmsh is not installed: skipping (Debian package gmsh)");
    return;
  }
  const fs::path dir = scratch_dir("gmsh_native");
  {
    std::ofstream geo(dir / "disc.geo");
    geo << "SetFactory(\"OpenCASCADE\");\nDisk(1) = {0, 0, 0, 1};\nMesh.MeshSizeMax = 0.5;\n"
        << "Physical Surface(7) = {1};\n";
  }
  for (const char* format : {"msh41", "msh22"}) {
    for (int n : {2, 3, 5}) {
      const fs::path out = dir / ("disc" + std::to_string(n) + format + ".msh");
      const std::string command = "cd " + dir.string() + " && gmsh disc.geo -2 -order " +
                                  std::to_string(n) + " -format " + format + " -o " +
                                  out.string() + " > log.txt 2>&1";
      INFO(format, " order ", n, ": ", slurp(dir / "log.txt"));
      REQUIRE(std::system(command.c_str()) == 0);
      const Mesh m = io::read_msh(out.string());
      CHECK(m.order == n);
      CHECK(m.triangles.size() > 4);
      // Gmsh puts boundary edge nodes on the unit circle: the curved elements (read in
      // Gmsh's node order and converted to Bernstein form) must tile the disc, every one
      // counter-clockwise, with total area pi up to the order-n approximation error.
      Rational total = 0;
      for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        CHECK(m.triangles[t].region == 7);
        const Rational a = bezier_triangle_area(m.element(t));
        CHECK(a > 0);
        total += a;
      }
      const Rational pi(314159265358979LL, 100000000000000LL);
      CHECK(abs_of(total - pi) < Rational(1, 1000));
    }
  }
  fs::remove_all(dir);
}

TEST_CASE("gmsh itself reads our msh files (skipped when gmsh is not installed)") {
  if (std::system("command -v gmsh > /dev/null 2>&1") != 0) {
    MESSAGE("gmsh is not installed: skipping the gmsh cross-check (Debian package gmsh)");
    return;
  }
  const fs::path dir = scratch_dir("gmsh");
  std::mt19937 rng(64);
  for (int n = 1; n <= io::kMaxLagrangeOrder; ++n) {
    for (int version : {4, 2}) {
      const Mesh m = grid_mesh(rng, 3, n, 4);
      const fs::path in = dir / ("in" + std::to_string(n) + "_" + std::to_string(version) + ".msh");
      const fs::path out = dir / ("out" + std::to_string(n) + "_" + std::to_string(version) + ".msh");
      io::MshWriteOptions options;
      options.version = version;
      io::write_msh_file(in.string(), m, options);
      // gmsh re-saves the mesh it read (no meshing: -0) in the other format version.
      const std::string command = "gmsh " + in.string() + " -0 -format " +
                                  (version == 4 ? "msh22" : "msh41") + " -o " + out.string() +
                                  " > " + (dir / "log.txt").string() + " 2>&1";
      INFO("order ", n, " version ", version, ": ", slurp(dir / "log.txt"));
      REQUIRE(std::system(command.c_str()) == 0);
      const Mesh back = io::read_msh(out.string());
      CHECK(back.triangles.size() == m.triangles.size());
      // Same elements (same node order, so same orientation), up to the printed digits.
      check_same_elements_any_order(m, back, Rational(1, 1000000000000LL));
      // And gmsh kept exactly our node count (nodes are shared, written once).
      const std::string text = slurp(out);
      std::istringstream s(text.substr(text.find("$Nodes")));
      std::string word;
      std::size_t count = 0;
      s >> word;
      if (version == 4) {
        s >> count;  // 2.2 output: first the node count
      } else {
        std::size_t blocks;
        s >> blocks >> count;
      }
      CHECK(count == count_distinct_lagrange_nodes(m));
    }
  }
  // Jacobian signs: gmsh's AnalyseMeshQuality (minJ/maxJ) on a mildly curved grid must be
  // positive for every element; a wrong node order would fold the elements. Offsets are
  // below 100/2^14 < 0.0062, under 1/25 of the control point spacing 1/6 (offsets up to
  // 0.1 do fold some order-4 elements, and gmsh reports those as negative).
  for (int n = 1; n <= io::kMaxLagrangeOrder; ++n) {
    const Mesh m = grid_mesh(rng, 3, n, 14);
    const fs::path in = dir / "valid.msh";
    io::write_msh_file(in.string(), m);
    const fs::path script = dir / "quality.geo";
    {
      std::ofstream geo(script);
      geo << "Merge \"" << in.string() << "\";\n"
          << "Plugin(AnalyseMeshQuality).JacobianDeterminant = 1;\n"
          << "Plugin(AnalyseMeshQuality).CreateView = 1;\n"
          << "Plugin(AnalyseMeshQuality).Run;\n"
          << "Save View[0] \"" << (dir / "minj.pos").string() << "\";\n";
    }
    const std::string command = "cd " + dir.string() + " && gmsh " + script.string() +
                                " -0 -nopopup > " + (dir / "log.txt").string() + " 2>&1";
    INFO("order ", n, ": ", slurp(dir / "log.txt"));
    REQUIRE(std::system(command.c_str()) == 0);
    const std::string pos = slurp(dir / "minj.pos");
    std::size_t elements = 0, positive = 0;
    for (std::size_t at = pos.find("ST("); at != std::string::npos; at = pos.find("ST(", at + 1)) {
      const std::size_t brace = pos.find('{', at);
      const std::size_t end = pos.find_first_of(",}", brace);
      ++elements;
      if (parse_rational(pos.substr(brace + 1, end - brace - 1)) > 0) ++positive;
    }
    CHECK(elements == m.triangles.size());
    CHECK(positive == elements);
  }
  fs::remove_all(dir);
}

// ---------------------------------------------------------------------------------------
// VTK .vtu

namespace {

// A minimal XML reader for the test: checks that tags nest, collects each DataArray's
// attributes and whitespace-separated values, and the Piece attributes.
struct XmlDoc {
  std::map<std::string, std::vector<std::string>> arrays;  // DataArray Name -> values
  std::map<std::string, std::map<std::string, std::string>> array_attributes;
  std::map<std::string, std::string> piece;
  bool well_formed = false;
};

std::map<std::string, std::string> xml_attributes(const std::string& tag) {
  std::map<std::string, std::string> out;
  std::size_t pos = tag.find(' ');
  while (pos != std::string::npos && pos < tag.size()) {
    const std::size_t eq = tag.find('=', pos);
    if (eq == std::string::npos) break;
    const std::size_t q1 = tag.find('"', eq), q2 = tag.find('"', q1 + 1);
    std::string name = tag.substr(pos, eq - pos);
    name.erase(0, name.find_first_not_of(' '));
    out[name] = tag.substr(q1 + 1, q2 - q1 - 1);
    pos = q2 + 1;
  }
  return out;
}

XmlDoc parse_xml(const std::string& text) {
  XmlDoc doc;
  std::vector<std::string> open;
  std::string current_array;
  std::size_t pos = 0;
  while (true) {
    const std::size_t lt = text.find('<', pos);
    const std::string between = text.substr(pos, lt == std::string::npos ? std::string::npos : lt - pos);
    if (!current_array.empty()) {
      std::istringstream words(between);
      std::string w;
      while (words >> w) doc.arrays[current_array].push_back(w);
    } else if (between.find_first_not_of(" \n\t") != std::string::npos) {
      return doc;  // stray text outside arrays
    }
    if (lt == std::string::npos) break;
    const std::size_t gt = text.find('>', lt);
    if (gt == std::string::npos) return doc;
    std::string tag = text.substr(lt + 1, gt - lt - 1);
    pos = gt + 1;
    if (tag.front() == '?') continue;
    if (tag.front() == '/') {
      if (open.empty() || open.back() != tag.substr(1)) return doc;
      open.pop_back();
      current_array.clear();
      continue;
    }
    const bool self_closing = tag.back() == '/';
    if (self_closing) tag.pop_back();
    const std::string name = tag.substr(0, tag.find(' '));
    const auto attributes = xml_attributes(tag);
    if (name == "Piece") doc.piece = attributes;
    if (!self_closing) {
      open.push_back(name);
      if (name == "DataArray") {
        current_array = attributes.at("Name");
        doc.array_attributes[current_array] = attributes;
        doc.arrays[current_array];
      }
    }
  }
  doc.well_formed = open.empty();
  return doc;
}

std::string vtu_text(const Mesh& m, io::VtkCellKind kind) {
  std::ostringstream s;
  io::write_vtu(s, m, kind);
  return s.str();
}

}  // namespace

TEST_CASE("vtu files are well-formed with the right counts and the exact geometry") {
  std::mt19937 rng(76);
  for (int n = 1; n <= io::kMaxLagrangeOrder; ++n) {
    Mesh m = grid_mesh(rng, 2, n, 5);
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      m.triangles[t].tag = static_cast<ElementTag>(t % 3);
      if (t % 2) m.triangles[t].sj_lower = Rational(1, 3);
      if (t % 3) m.triangles[t].mips_upper = Rational(19, 4);
    }
    for (io::VtkCellKind kind : {io::VtkCellKind::Bezier, io::VtkCellKind::Lagrange}) {
      INFO("order ", n, " kind ", kind == io::VtkCellKind::Bezier ? "bezier" : "lagrange");
      const std::string text = vtu_text(m, kind);
      CHECK(text == vtu_text(m, kind));
      const XmlDoc doc = parse_xml(text);
      REQUIRE(doc.well_formed);
      const std::size_t cells = m.triangles.size(), per_cell = triangle_net_size(n);
      const std::size_t points = kind == io::VtkCellKind::Bezier ? m.points.size()
                                                                 : count_distinct_lagrange_nodes(m);
      CHECK(doc.piece.at("NumberOfPoints") == std::to_string(points));
      CHECK(doc.piece.at("NumberOfCells") == std::to_string(cells));
      CHECK(doc.arrays.at("Points").size() == 3 * points);
      CHECK(doc.array_attributes.at("Points").at("NumberOfComponents") == "3");
      const auto& connectivity = doc.arrays.at("connectivity");
      REQUIRE(connectivity.size() == cells * per_cell);
      const auto& offsets = doc.arrays.at("offsets");
      REQUIRE(offsets.size() == cells);
      CHECK(offsets.back() == std::to_string(cells * per_cell));
      const std::string type = std::to_string(kind == io::VtkCellKind::Bezier ? 76 : 69);
      for (const auto& t : doc.arrays.at("types")) CHECK(t == type);
      CHECK(doc.arrays.at("types").size() == cells);
      for (const char* name : {"tag", "region", "sj_lower", "mips_upper"})
        CHECK(doc.arrays.at(name).size() == cells);
      CHECK(doc.arrays.at("tag")[1] == "1");
      CHECK(doc.arrays.at("sj_lower")[0] == "-1");
      CHECK(doc.arrays.at("sj_lower")[1] == "0.3333333333333333");
      CHECK(doc.arrays.at("mips_upper")[1] == "4.75");
      if (kind == io::VtkCellKind::Bezier) {
        CHECK(doc.arrays.at("RationalWeights").size() == points);
        const auto& degrees = doc.arrays.at("HigherOrderDegrees");
        CHECK(degrees.size() == 3 * cells);
        for (const auto& d : degrees) CHECK(d == std::to_string(n));
      } else {
        CHECK(doc.arrays.count("RationalWeights") == 0);
      }
      // Geometry: cell c's p-th point is control point order[p] (Bezier) or the p-th
      // equispaced node (Lagrange), as the nearest binary64 of the exact value.
      const auto order = io::lagrange_node_order(n);
      const auto& xyz = doc.arrays.at("Points");
      for (std::size_t c = 0; c < cells; ++c) {
        const BezierTriangle b = m.element(c);
        const auto nodes = io::lagrange_nodes(b);
        for (std::size_t p = 0; p < per_cell; ++p) {
          const std::size_t id = std::stoul(connectivity[c * per_cell + p]);
          REQUIRE(id < points);
          const Point2 expect = kind == io::VtkCellKind::Bezier
                                    ? b.at(order[p][0], order[p][1], order[p][2])
                                    : nodes[p];
          CHECK(xyz[3 * id] == shortest_decimal(*nearest_binary64(expect.x)));
          CHECK(xyz[3 * id + 1] == shortest_decimal(*nearest_binary64(expect.y)));
          CHECK(xyz[3 * id + 2] == "0");
        }
      }
    }
  }
  // The default is Lagrange cells (meshio and ParaView read them as they are).
  std::mt19937 rng2(69);
  const Mesh g = grid_mesh(rng2, 2, 3, 5);
  std::ostringstream s;
  io::write_vtu(s, g);
  CHECK(s.str() == vtu_text(g, io::VtkCellKind::Lagrange));
  Mesh bad;
  bad.order = 7;
  CHECK_THROWS_AS(vtu_text(bad, io::VtkCellKind::Bezier), InputError);
}

TEST_CASE("curve JSON writer: read back exactly (the failure dumps of certmesh mesh)") {
  std::mt19937 rng(2026);
  CurveInput in;
  in.source_name = "random";
  for (int c = 0; c < 12; ++c) {
    std::vector<Point2> poles;
    for (int k = 0; k <= 1 + c % 5; ++k) {
      const auto num = [&] { return Rational(static_cast<long>(rng() % 2001) - 1000, static_cast<long>(1 + rng() % 97)); };
      poles.emplace_back(num(), num());
    }
    in.curves.push_back({static_cast<long long>(c * 7 - 20), BezierCurve(poles), 0});
  }
  std::ostringstream out;
  io::write_curve_json(out, in);
  const CurveInput back = io::parse_curve_json(out.str(), "written");
  REQUIRE(back.curves.size() == in.curves.size());
  for (std::size_t c = 0; c < in.curves.size(); ++c) {
    CHECK(back.curves[c].id == in.curves[c].id);
    CHECK(back.curves[c].curve.poles == in.curves[c].curve.poles);
  }
}

TEST_CASE("output groups: all files of a command appear together or not at all") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "certmesh-group-test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string a = (dir / "a.txt").string(), b = (dir / "missing" / "b.txt").string();
  {
    io::OutputGroup group;
    io::write_file_atomically(a, [](std::ostream& o) { o << "a"; });
    CHECK_FALSE(std::filesystem::exists(a));  // held back until commit
    CHECK_THROWS_AS(io::write_file_atomically(b, [](std::ostream& o) { o << "b"; }), InputError);
  }  // not committed: the temporary of a is removed
  CHECK(std::filesystem::is_empty(dir));
  {
    io::OutputGroup group;
    io::write_file_atomically(a, [](std::ostream& o) { o << "a"; });
    group.commit();
  }
  CHECK(std::filesystem::exists(a));
  std::filesystem::remove_all(dir);
}

// ---------------------------------------------------------------- output paths (atomic_file)

namespace {

// A scratch folder of this process (other checkouts may run the same tests at once).
fs::path own_scratch(const std::string& name) { return scratch_dir(name + "_" + std::to_string(::getpid())); }

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// The InputError message of check_output_path(path), or "" when the path is accepted.
std::string output_refusal(const std::string& path) {
  try {
    io::check_output_path(path);
  } catch (const InputError& e) {
    CHECK(e.site().file == path);
    return e.what();
  }
  return {};
}

}  // namespace

TEST_CASE("atomic write: no named temporary exists while writing (a kill -9 leaves nothing) or after") {
  const fs::path dir = own_scratch("atomic_unnamed");
  const fs::path target = dir / "o.json";
  io::write_file_atomically(target.string(), [](std::ostream& o) { o << "old\n"; });
  const bool unnamed = io::unnamed_temporaries_supported(dir.string());
  for (int round = 0; round < 2; ++round) {
    std::set<std::string> during;
    io::write_file_atomically(target.string(), [&](std::ostream& o) {
      o << std::string(200000, 'x');  // more than one buffer
      o.flush();
      during = names_in(dir);
    });
    if (unnamed) CHECK(during == (round == 0 ? std::set<std::string>{"o.json"} : std::set<std::string>{}));
    CHECK(names_in(dir) == std::set<std::string>{"o.json"});
    CHECK(slurp(target) == std::string(200000, 'x'));
    fs::remove(target);  // second round: the target does not exist (linked directly)
  }
  // inside an output group the files stay unnamed until commit
  {
    io::OutputGroup group;
    io::write_file_atomically((dir / "a.json").string(), [](std::ostream& o) { o << "a"; });
    io::write_file_atomically((dir / "b.json").string(), [](std::ostream& o) { o << "b"; });
    if (unnamed) CHECK(names_in(dir).empty());
    group.commit();
  }
  CHECK(names_in(dir) == std::set<std::string>{"a.json", "b.json"});
  CHECK(slurp(dir / "b.json") == "b");
  fs::remove_all(dir);
}

TEST_CASE("atomic write: a symbolic link is written through to its target, the link stays") {
  const fs::path dir = own_scratch("atomic_symlink");
  fs::create_directories(dir / "real");
  std::ofstream(dir / "real" / "mesh.json") << "old\n";
  fs::create_symlink("real/mesh.json", dir / "link.json");  // relative to the link's folder
  fs::create_symlink(dir / "link.json", dir / "chain.json");  // a link to a link
  io::write_file_atomically((dir / "chain.json").string(), [](std::ostream& o) { o << "new\n"; });
  CHECK(fs::is_symlink(dir / "chain.json"));
  CHECK(fs::is_symlink(dir / "link.json"));
  CHECK(slurp(dir / "real" / "mesh.json") == "new\n");
  CHECK(names_in(dir / "real") == std::set<std::string>{"mesh.json"});  // the temporary was beside the target
  // a dangling link creates its target, as a shell redirection would
  fs::create_symlink("real/fresh.json", dir / "dangling.json");
  io::write_file_atomically((dir / "dangling.json").string(), [](std::ostream& o) { o << "fresh"; });
  CHECK(fs::is_symlink(dir / "dangling.json"));
  CHECK(slurp(dir / "real" / "fresh.json") == "fresh");
  // a loop of links is refused, not followed forever
  fs::create_symlink("loop_b", dir / "loop_a");
  fs::create_symlink("loop_a", dir / "loop_b");
  CHECK(output_refusal((dir / "loop_a").string()).find("symbolic links") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("atomic write: devices, fifos, sockets' kin and directories are refused before any work") {
  const fs::path dir = own_scratch("atomic_special");
  // a character device, directly and through a link: never replaced by a regular file
  CHECK(output_refusal("/dev/null").find("character device") != std::string::npos);
  fs::create_symlink("/dev/null", dir / "null.json");
  CHECK(output_refusal((dir / "null.json").string()).find("/dev/null") != std::string::npos);
  bool called = false;
  CHECK_THROWS_AS(io::write_file_atomically((dir / "null.json").string(), [&](std::ostream&) { called = true; }),
                  InputError);
  CHECK_FALSE(called);
  CHECK(fs::is_symlink(dir / "null.json"));
  CHECK(fs::is_character_file("/dev/null"));
  // a fifo
  REQUIRE(::mkfifo((dir / "pipe.json").c_str(), 0600) == 0);
  CHECK(output_refusal((dir / "pipe.json").string()).find("fifo") != std::string::npos);
  CHECK(fs::is_fifo(dir / "pipe.json"));
  // a directory, a path ending in '/', a missing folder, a folder that is a file
  fs::create_directories(dir / "sub.json");
  CHECK(output_refusal((dir / "sub.json").string()).find("directory") != std::string::npos);
  CHECK(output_refusal((dir / "none" / "").string()) != "");
  CHECK(output_refusal((dir / "none" / "o.json").string()).find("does not exist") != std::string::npos);
  std::ofstream(dir / "file") << "x";
  CHECK(output_refusal((dir / "file" / "o.json").string()).find("not a folder") != std::string::npos);
  CHECK(output_refusal("") != "");
  // standard output and an ordinary new or existing file are fine
  CHECK(output_refusal("-") == "");
  CHECK(output_refusal((dir / "o.json").string()) == "");
  CHECK(output_refusal((dir / "file").string()) == "");
  fs::remove_all(dir);
}

TEST_CASE("atomic write: names up to NAME_MAX are written, longer ones refused before any work") {
  const fs::path dir = own_scratch("atomic_names");
  // 243..255 bytes once failed after meshing: the temporary's name appended 13 bytes
  for (std::size_t length : {243u, 250u, 255u}) {
    CAPTURE(length);
    const fs::path target = dir / (std::string(length - 5, 'n') + ".json");
    CHECK(output_refusal(target.string()) == "");
    io::write_file_atomically(target.string(), [](std::ostream& o) { o << "ok"; });
    CHECK(slurp(target) == "ok");
    io::write_file_atomically(target.string(), [](std::ostream& o) { o << "again"; });  // over an existing one
    CHECK(slurp(target) == "again");
    fs::remove(target);
  }
  CHECK(output_refusal((dir / std::string(256, 'n')).string()).find("too long") != std::string::npos);
  // a path beyond PATH_MAX, made of short names
  std::string deep = dir.string();
  while (deep.size() < 4200) deep += "/abcdefghij";
  CHECK(output_refusal(deep + "/o.json") != "");
  CHECK(names_in(dir).empty());
  fs::remove_all(dir);
}

TEST_CASE("atomic write: an existing file keeps its permission bits") {
  const fs::path dir = own_scratch("atomic_mode");
  const fs::path target = dir / "private.json";
  std::ofstream(target) << "old";
  fs::permissions(target, fs::perms::owner_read | fs::perms::owner_write);
  io::write_file_atomically(target.string(), [](std::ostream& o) { o << "new"; });
  CHECK(slurp(target) == "new");
  CHECK((fs::status(target).permissions() & fs::perms::all) == (fs::perms::owner_read | fs::perms::owner_write));
  fs::remove_all(dir);
}

// ---------------------------------------------------------------- JSON text and number limits

namespace {

// The LimitError message of f ("" when none is thrown); its limit must be --max-bits.
template <class F>
std::string limit_error_of(F&& f) {
  try {
    f();
  } catch (const LimitError& e) {
    CHECK(e.limit() == "--max-bits");
    return e.what();
  }
  return "";
}

const std::string kSquare = R"([{"type": "Line", "start": [0, 0], "end": [S, 0]},
 {"type": "Line", "start": [S, 0], "end": [S, S]},
 {"type": "Line", "start": [S, S], "end": [0, S]},
 {"type": "Line", "start": [0, S], "end": [0, 0]}])";

std::string square_of_side(const std::string& side) {
  std::string s = kSquare;
  for (std::size_t at; (at = s.find('S')) != std::string::npos;) s.replace(at, 1, side);
  return s;
}

}  // namespace

TEST_CASE("json: a UTF-8 byte order mark is skipped, a UTF-16 one named") {
  const io::JsonValue v = io::parse_json("\xEF\xBB\xBF[1, \"x\"]", "bom.json");
  REQUIRE(v.is_array());
  CHECK(v.items.size() == 2);
  CHECK(v.column == 1);  // columns count from after the mark
  const CurveInput c = io::parse_curve_json("\xEF\xBB\xBF" + square_of_side("1"), "bom.json");
  CHECK(c.curves.size() == 4);
  // only at the very start: later it is a stray byte
  CHECK(contains(input_error_of([] { io::parse_json("[1]\xEF\xBB\xBF", "t"); }), "t:1:4:"));
  for (const std::string mark : {"\xFF\xFE", "\xFE\xFF"}) {
    const std::string m = input_error_of([&] { io::parse_json(mark + "[1]", "utf16.json"); });
    CHECK(contains(m, "utf16.json:1:1:"));
    CHECK(contains(m, "UTF-16 byte order mark"));
  }
}

TEST_CASE("json: a \\u0000 in a string shows escaped in messages, never cutting them short") {
  // unknown curve type, duplicate key: the decoded strings hold a NUL
  const std::string m1 = input_error_of([] {
    io::parse_curve_json(R"([{"type": "Li\u0000ne", "start": [0, 0], "end": [1, 0]}])", "nul.json");
  });
  CHECK(contains(m1, R"("Li\u0000ne")"));
  CHECK(contains(m1, "expected \"BezierCurve\", \"RationalBezier\" or \"Line\""));  // goes on past the NUL
  CHECK(m1.find('\0') == std::string::npos);
  const std::string m2 = input_error_of([] { io::parse_json(R"({"a\u0000b": 1, "a\u0000b": 2})", "dup.json"); });
  CHECK(contains(m2, R"(duplicate member name "a\u0000b")"));
  // a coordinate string with a NUL: the number's text is shown with \x00
  const std::string m3 = input_error_of([] {
    io::parse_curve_json(R"([{"type": "Line", "start": ["1\u00002", 0], "end": [1, 0]}])", "nul.json");
  });
  CHECK(contains(m3, R"("1\x002")"));
  CHECK(contains(m3, "nul.json:1:"));
  // the C string of what() is the whole message
  try {
    io::parse_curve_json(R"([{"type": "\u0000", "start": [0, 0], "end": [1, 0]}])", "nul.json");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).size() == std::char_traits<char>::length(e.what()));
  }
}

TEST_CASE("curve json: errors carry the site (file, line, curves)") {
  try {
    io::parse_curve_json("[{\"type\": \"Line\", \"start\": [0, 0], \"end\": [1, 0]},\n {\"type\": \"Arc\"}]", "s.json");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.site().file == "s.json");
    CHECK(e.site().line == 2);
    CHECK(e.site().curves == std::vector<std::size_t>{1});
  }
  try {
    io::parse_json("[1,\n\n 2 3]", "p.json");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.site().file == "p.json");
    CHECK(e.site().line == 3);
  }
}

TEST_CASE("curve json: a square of side 1e-10000 is refused at once, naming --max-bits, file and line") {
  const std::string m = limit_error_of([] { io::parse_curve_json(square_of_side("1e-10000"), "tiny.json"); });
  CHECK(contains(m, "tiny.json:1:"));
  CHECK(contains(m, "curve 0"));
  CHECK(contains(m, "\"1e-10000\""));
  CHECK(contains(m, "--max-bits"));
  // the limit is a parameter: a coarser one refuses what the default accepts, and back
  CHECK(io::parse_curve_json(square_of_side("1e-1000"), "ok.json").curves.size() == 4);
  CHECK(!limit_error_of([] { io::parse_curve_json(square_of_side("1e-1000"), "b.json", 1000); }).empty());
  CHECK(io::parse_curve_json(square_of_side("1e-10000"), "big.json", 40000).curves[0].curve.back().x ==
        Rational(Integer(1), pow(Integer(10), 10000)));
  // 17-digit decimals at the ends of binary64's range are read exactly
  const CurveInput c = io::parse_curve_json(square_of_side("1.7976931348623157e308"), "max.json");
  CHECK(c.curves[1].curve.back().y == Rational(Integer("17976931348623157")) * Rational(pow(Integer(10), 292)));
  CHECK(io::parse_curve_json(square_of_side("4.9406564584124654e-324"), "min.json").curves.size() == 4);
  // an over-long curve_id stays an input error (out of range), with a short message
  const std::string id = input_error_of([] {
    io::parse_curve_json("[{\"type\": \"Line\", \"curve_id\": 1" + std::string(20000, '0') +
                             ", \"start\": [0, 0], \"end\": [1, 0]}]",
                         "id.json");
  });
  CHECK(contains(id, "curve_id"));
  CHECK(id.size() < 400);
}

TEST_CASE("poly and node files: numbers over the bit limit name file and line; huge counts are out of range") {
  const std::string poly = "3 2 0 0\n1 0 0\n2 1e-10000 0\n3 0 1\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n";
  const std::string m = limit_error_of([&] { io::parse_poly(poly, "t.poly"); });
  CHECK(contains(m, "t.poly:3:"));
  CHECK(contains(m, "vertex 2: x coordinate"));
  CHECK(contains(m, "1e-10000"));
  // separate .node file
  const std::string node = "3 2 0 0\n1 0 0\n2 1 0\n3 0 " + std::string(5000, '9') + "\n";
  const std::string n = limit_error_of([&] { io::parse_poly("0 2 0 0\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n", "t.poly", node, "t.node"); });
  CHECK(contains(n, "t.node:4:"));
  CHECK(contains(n, "5000 characters"));
  // a count of 10000 digits: an InputError (out of range), quoting it shortened
  const std::string count = input_error_of([] { io::parse_poly(std::string(10000, '7') + " 2 0 0\n", "c.poly"); });
  CHECK(contains(count, "c.poly:1:"));
  CHECK(contains(count, "must be in"));
  CHECK(count.size() < 400);
  try {
    io::parse_poly("3 2 0 0\n1 0 0\n2 1 0\n2 0 1\n", "n.poly");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.site().file == "n.poly");
    CHECK(e.site().line == 4);
  }
  // the limit is a parameter
  CHECK(io::parse_poly(poly, "t.poly", {}, {}, 40000).vertices.size() == 3);
}

TEST_CASE("svg, mesh json and msh numbers get the default bit limit") {
  CHECK(!limit_error_of([] { io::parse_svg("<svg><path d='M0 0 L1e99999999 1'/></svg>", "big.svg"); }).empty());
  CHECK(contains(limit_error_of([] { io::parse_svg("<svg><path d='M0 0 L1e-5000 1 L0 1 Z'/></svg>", "s.svg"); }), "s.svg"));
  // mesh JSON: point 1's x "2" becomes a 5000-digit integer
  std::string mesh = slurp(fs::path(CERTMESH_TEST_DATA) / "verify" / "good_p2.json");
  const std::size_t at = mesh.find("[\"2\", \"0\"]");
  REQUIRE(at != std::string::npos);
  CHECK_NOTHROW(io::parse_mesh_json(mesh, "m.json"));
  mesh.insert(at + 3, std::string(5000, '7'));
  CHECK(!limit_error_of([&] { io::parse_mesh_json(mesh, "m.json"); }).empty());
  // MSH: node 2's x "2" becomes 2e-9999
  std::string msh = slurp(fs::path(CERTMESH_TEST_DATA) / "verify" / "good_p2.msh");
  const std::size_t node2 = msh.find("\n2 2 0 0\n");
  REQUIRE(node2 != std::string::npos);
  CHECK_NOTHROW(io::parse_msh(msh, "m.msh"));
  msh.insert(node2 + 4, "e-9999");
  CHECK(!limit_error_of([&] { io::parse_msh(msh, "m.msh"); }).empty());
}

TEST_CASE("curve json: RationalBezier with weights (or TriWild's \"weigths\"), exact, checked by name") {
  const CurveInput in = io::read_curve_json(std::string(CERTMESH_TEST_DATA) + "/rational/quarter_disc.json");
  REQUIRE(in.curves.size() == 3);
  REQUIRE(in.curves[0].is_rational());
  CHECK(in.curves[0].weights == std::vector<Rational>{Rational(1), Rational(1), Rational(2)});
  CHECK(!in.curves[1].is_rational());
  for (int k = 0; k <= 12; ++k) {
    const Point2 p = evaluate(in.curves[0].rational(), Rational(k, 12));
    CHECK(p.x * p.x + p.y * p.y == 1);
  }
  const CurveInput triwild = io::parse_curve_json(
      R"([{"type": "RationalBezier", "poles": [[1, 0], [1, 1], [0, 1]], "weigths": [0.5, "1/2", 1]}])", "t.json");
  CHECK(triwild.curves[0].weights == std::vector<Rational>{Rational(1, 2), Rational(1, 2), Rational(1)});
  // Equal weights: exactly the polynomial curve.
  const CurveInput plain = io::parse_curve_json(
      R"([{"type": "RationalBezier", "poles": [[1, 0], [1, 1], [0, 1]], "weights": [3, 3, 3]}])", "p.json");
  CHECK(!plain.curves[0].is_rational());
  // The round trip through write_curve_json keeps the weights.
  std::ostringstream out;
  io::write_curve_json(out, in);
  const CurveInput back = io::parse_curve_json(out.str(), "back.json");
  CHECK(back.curves[0].weights == in.curves[0].weights);
  CHECK(back.curves[0].curve == in.curves[0].curve);
  // The meshing pipeline refuses rational curves by name, for now.
  CHECK(contains(input_error_of([&] { require_polynomial_curves(in); }), "curve 0 (curve_id 0) is a rational"));
  CHECK(contains(input_error_of([&] { require_polynomial_curves(in); }), "not supported yet"));

  struct Bad {
    const char* text;
    std::vector<std::string> must_mention;
  };
  const std::vector<Bad> cases = {
      {R"([{"type": "RationalBezier", "curve_id": 4, "poles": [[0, 0], [1, 1]], "weights": [1, 0]}])",
       {"b.json:1:", "curve_id 4", "weight 1 is 0", "positive"}},
      {R"([{"type": "RationalBezier", "curve_id": 4, "poles": [[0, 0], [1, 1]], "weights": [1, -2]}])",
       {"curve_id 4", "weight 1 is -2"}},
      {R"([{"type": "RationalBezier", "curve_id": 5, "poles": [[0, 0], [1, 1], [2, 0]], "weights": [1, 2]}])",
       {"curve_id 5", "2 weights for 3 poles"}},
      {R"([{"type": "RationalBezier", "curve_id": 6, "poles": [[0, 0], [1, 1]]}])", {"curve_id 6", "needs \"weights\""}},
      {R"([{"type": "RationalBezier", "curve_id": 7, "poles": [[2, 2], [2, 2]], "weights": [1, 2]}])",
       {"curve_id 7", "zero-length"}},
      {R"([{"type": "RationalBezier", "curve_id": 8, "poles": [[0, 0], [1, 0], [0, 0]], "weights": [1, 2, 3]}])",
       {"curve_id 8", "not regular"}},
      {R"([{"type": "RationalBezier", "curve_id": 9, "poles": [[0, 0], [1, 1]], "weights": [1, 2], "weigths": [1, 2]}])",
       {"curve_id 9", "both"}},
  };
  for (const Bad& c : cases) {
    const std::string msg = input_error_of([&] { io::parse_curve_json(c.text, "b.json"); });
    INFO(c.text, " -> ", msg);
    for (const std::string& word : c.must_mention) CHECK(contains(msg, word));
  }
}

// ---- rational meshes (per-point weights) as MSH and VTU -------------------------------------

namespace {

// README "Rational elements": a quarter disc of two rational quadratic triangles whose edges
// on input curve 0 lie exactly on the unit circle.
Mesh quarter_disc_mesh() {
  return io::read_mesh_json(std::string(CERTMESH_TEST_DATA) + "/rational/quarter_disc_mesh.json");
}

// The same rational map at order n (each element elevated on its homogeneous net), every
// (pole, weight) pair stored once, so that shared edges keep sharing their points.
Mesh elevated_mesh(const Mesh& m, int n) {
  Mesh out = m;
  out.order = n;
  out.points.clear();
  out.point_weights.clear();
  std::map<std::pair<Point2, Rational>, std::size_t> index;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const RationalBezierTriangle e = elevate_to(m.rational_element(t), n);
    out.triangles[t].nodes.clear();
    for (std::size_t g = 0; g < e.poles.net.size(); ++g) {
      auto [it, fresh] = index.try_emplace({e.poles.net[g], e.weights.net[g]}, out.points.size());
      if (fresh) {
        out.points.push_back(e.poles.net[g]);
        out.point_weights.push_back(e.weights.net[g]);
      }
      out.triangles[t].nodes.push_back(it->second);
    }
  }
  return out;
}

// Node (i, j, k) lies on local edge l (v_l -> v_(l+1)) when the opposite corner's index is 0.
bool on_local_edge(const std::array<int, 3>& ijk, int l) { return ijk[static_cast<std::size_t>((l + 2) % 3)] == 0; }

std::string nearest_text(const Rational& x) { return shortest_decimal(*nearest_binary64(x)); }

using CoordinateText = std::pair<std::string, std::string>;

// The (x, y) texts of every node of an MSH 2.2 or 4.1 file as our writer lays it out
// (4.1: entity blocks of tags, then coordinates; z checked to be 0).
std::vector<CoordinateText> msh_node_texts(const std::string& text) {
  const std::size_t at = text.find("$Nodes\n");
  REQUIRE(at != std::string::npos);
  std::istringstream in(text.substr(at + 7));
  std::vector<CoordinateText> out;
  std::string x, y, z, tag;
  if (text.rfind("$MeshFormat\n4.1", 0) == 0) {
    std::size_t blocks = 0, count = 0, lo = 0, hi = 0;
    in >> blocks >> count >> lo >> hi;
    for (std::size_t b = 0; b < blocks; ++b) {
      int dim = 0, entity = 0, parametric = 0;
      std::size_t k = 0;
      in >> dim >> entity >> parametric >> k;
      for (std::size_t i = 0; i < k; ++i) in >> tag;
      for (std::size_t i = 0; i < k; ++i) {
        in >> x >> y >> z;
        CHECK(z == "0");
        out.push_back({x, y});
      }
    }
    CHECK(out.size() == count);
  } else {
    std::size_t count = 0;
    in >> count;
    for (std::size_t i = 0; i < count; ++i) {
      in >> tag >> x >> y >> z;
      CHECK(z == "0");
      out.push_back({x, y});
    }
  }
  REQUIRE(in);
  return out;
}

}  // namespace

TEST_CASE("rational meshes as Lagrange MSH/VTU: nodes are the exact map's, on the circle, rounded to nearest") {
  const Mesh base = quarter_disc_mesh();
  REQUIRE(base.is_rational());
  // |x^2 + y^2 - 1| of the binary64 roundings of a point of the unit circle: each coordinate
  // moves by at most half an ulp (<= 2^-54 for |x| < 1), so the sum moves by < 2^-52.
  const Rational tiny(Integer(1), Integer(1) << 52);
  for (int n = 2; n <= io::kMaxLagrangeOrder; ++n) {
    INFO("order ", n);
    const Mesh m = n == base.order ? base : elevated_mesh(base, n);
    REQUIRE(m.is_valid().empty());
    const auto order = io::lagrange_node_order(n);

    // Exact: every Lagrange node is F = X / w at (i/n, j/n, k/n) (bezier/rational_triangle's
    // evaluation), and the nodes of the edges on curve 0 satisfy x^2 + y^2 = 1 exactly.
    std::set<Point2> arc;
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      const RationalBezierTriangle r = m.rational_element(t);
      const std::vector<Point2> nodes = io::lagrange_nodes(r);
      REQUIRE(nodes.size() == order.size());
      for (std::size_t p = 0; p < order.size(); ++p)
        CHECK(nodes[p] == evaluate(r, Bary{Rational(order[p][0], n), Rational(order[p][1], n), Rational(order[p][2], n)}));
      for (const CurveEdge& ce : m.curve_edges) {
        if (ce.triangle != t || ce.curve != 0) continue;
        for (std::size_t p = 0; p < order.size(); ++p)
          if (on_local_edge(order[p], ce.edge)) {
            CHECK(nodes[p].x * nodes[p].x + nodes[p].y * nodes[p].y == 1);
            arc.insert(nodes[p]);
          }
        // The poles alone (weights ignored) put the arc's inner nodes off the circle: the
        // weights are what makes the nodes exact.
        const std::vector<Point2> polynomial = io::lagrange_nodes(m.element(t));
        bool off = false;
        for (std::size_t p = 3; p < order.size(); ++p)
          if (on_local_edge(order[p], ce.edge))
            off = off || polynomial[p].x * polynomial[p].x + polynomial[p].y * polynomial[p].y != 1;
        CHECK(off);
      }
    }
    CHECK(arc.size() == static_cast<std::size_t>(2 * n + 1));  // two arc edges of n + 1 nodes, one shared
    const io::LagrangeMesh lagrange = io::lagrange_mesh(m);
    std::set<CoordinateText> exact_texts;
    for (const Point2& p : lagrange.nodes) exact_texts.insert({nearest_text(p.x), nearest_text(p.y)});

    // Files: each node once, written as the nearest binary64 of its exact value; the arc's
    // nodes read back within the rounding of the circle.
    for (int version : {2, 4}) {
      INFO("msh version ", version);
      const std::vector<CoordinateText> written = msh_node_texts(msh_text(m, version));
      CHECK(written.size() == lagrange.nodes.size());
      const std::set<CoordinateText> written_set(written.begin(), written.end());
      CHECK(written_set == exact_texts);
      for (const Point2& p : arc) {
        const CoordinateText text{nearest_text(p.x), nearest_text(p.y)};
        CHECK(written_set.count(text) == 1);
        const Rational x = parse_rational(text.first), y = parse_rational(text.second);
        CHECK(abs_of(x * x + y * y - 1) < tiny);
      }
    }
    const XmlDoc doc = parse_xml(vtu_text(m, io::VtkCellKind::Lagrange));
    REQUIRE(doc.well_formed);
    CHECK(doc.piece.at("NumberOfPoints") == std::to_string(lagrange.nodes.size()));
    CHECK(doc.arrays.count("RationalWeights") == 0);
    const auto& xyz = doc.arrays.at("Points");
    const auto& connectivity = doc.arrays.at("connectivity");
    REQUIRE(connectivity.size() == m.triangles.size() * order.size());
    for (std::size_t c = 0; c < m.triangles.size(); ++c) {
      const std::vector<Point2> nodes = io::lagrange_nodes(m.rational_element(c));
      for (std::size_t p = 0; p < order.size(); ++p) {
        const std::size_t id = std::stoul(connectivity[c * order.size() + p]);
        REQUIRE(3 * id + 2 < xyz.size());
        CHECK(xyz[3 * id] == nearest_text(nodes[p].x));
        CHECK(xyz[3 * id + 1] == nearest_text(nodes[p].y));
      }
    }
  }
}

TEST_CASE("rational meshes as VTU Bezier cells: poles and RationalWeights, nearest binary64 of the exact values") {
  const Mesh base = quarter_disc_mesh();
  for (int n = 2; n <= io::kMaxLagrangeOrder; ++n) {
    INFO("order ", n);
    const Mesh m = n == base.order ? base : elevated_mesh(base, n);
    const XmlDoc doc = parse_xml(vtu_text(m, io::VtkCellKind::Bezier));
    REQUIRE(doc.well_formed);
    const auto& weights = doc.arrays.at("RationalWeights");
    const auto& xyz = doc.arrays.at("Points");
    REQUIRE(weights.size() == m.points.size());
    REQUIRE(xyz.size() == 3 * m.points.size());
    std::size_t not_one = 0;
    for (std::size_t i = 0; i < m.points.size(); ++i) {
      CHECK(weights[i] == nearest_text(m.point_weights[i]));
      CHECK(xyz[3 * i] == nearest_text(m.points[i].x));
      CHECK(xyz[3 * i + 1] == nearest_text(m.points[i].y));
      not_one += weights[i] != "1";
    }
    CHECK(not_one > 0);
    // Cell c's p-th point is its control point of multi-index order[p], with that point's weight.
    const auto order = io::lagrange_node_order(n);
    const auto& connectivity = doc.arrays.at("connectivity");
    for (std::size_t c = 0; c < m.triangles.size(); ++c) {
      const RationalBezierTriangle r = m.rational_element(c);
      for (std::size_t p = 0; p < order.size(); ++p) {
        const std::size_t id = std::stoul(connectivity[c * order.size() + p]);
        const std::size_t g = triangle_net_index(n, order[p][0], order[p][1]);
        CHECK(weights.at(id) == nearest_text(r.weights.net[g]));
        CHECK(xyz.at(3 * id) == nearest_text(r.poles.net[g].x));
      }
    }
  }
  CHECK(parse_xml(vtu_text(base, io::VtkCellKind::Bezier)).arrays.at("RationalWeights")[7] == "1.125");  // 9/8

  // Polynomial meshes: weights stored as all 1 or not stored at all give the same bytes.
  std::mt19937 rng(1676);
  for (int n = 1; n <= 3; ++n) {
    Mesh m = grid_mesh(rng, 2, n, 5);
    Mesh ones = m;
    ones.point_weights.assign(m.points.size(), Rational(1));
    REQUIRE(!ones.is_rational());
    for (io::VtkCellKind kind : {io::VtkCellKind::Bezier, io::VtkCellKind::Lagrange})
      CHECK(vtu_text(ones, kind) == vtu_text(m, kind));
    CHECK(msh_text(ones, 4) == msh_text(m, 4));
    const XmlDoc doc = parse_xml(vtu_text(m, io::VtkCellKind::Bezier));
    for (const auto& w : doc.arrays.at("RationalWeights")) CHECK(w == "1");
  }
}
