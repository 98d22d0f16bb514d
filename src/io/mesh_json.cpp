// Implementation of certmesh/io/mesh_json.hpp.
#include "certmesh/io/mesh_json.hpp"

#include <limits>
#include <ostream>

#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/io/atomic_file.hpp"
#include "certmesh/io/json.hpp"
#include "certmesh/io/read_file.hpp"
#include "certmesh/io/sha256.hpp"

namespace certmesh::io {
namespace {

constexpr std::string_view kOptionsPrefix = "options.";

// "p/q": digits, '-' and '/' only, nothing json_quote would escape.
std::string quoted_rational(const Rational& r) { return '"' + to_fraction_string(r) + '"'; }

std::string optional_rational(const std::optional<Rational>& r) {
  return r ? quoted_rational(*r) : std::string("null");
}

void write_string_map(std::ostream& out, const std::map<std::string, std::string>& map) {
  out << '{';
  bool first = true;
  for (const auto& [key, value] : map) {
    if (key.rfind(kOptionsPrefix, 0) == 0) continue;
    out << (first ? "" : ", ") << json_quote(key) << ": " << json_quote(value);
    first = false;
  }
  bool options_open = false;
  for (const auto& [key, value] : map) {
    if (key.rfind(kOptionsPrefix, 0) != 0) continue;
    if (!options_open) {
      out << (first ? "" : ", ") << "\"options\": {";
      first = false;
      options_open = true;
    } else {
      out << ", ";
    }
    out << json_quote(key.substr(kOptionsPrefix.size())) << ": " << json_quote(value);
  }
  if (options_open) out << '}';
  out << '}';
}

// A string map member; numbers and booleans keep their text, "options" objects are flattened.
std::map<std::string, std::string> read_string_map(const JsonValue& v, const std::string& source,
                                                   const std::string& what) {
  if (!v.is_object())
    throw InputError(json_location(source, v) + what + ": expected an object, found " +
                     kind_name(v.kind));
  std::map<std::string, std::string> map;
  auto scalar = [&](const JsonValue& value, const std::string& key) -> std::string {
    if (value.is_string() || value.is_number()) return value.text;
    if (value.kind == JsonValue::Kind::Boolean) return value.boolean ? "true" : "false";
    throw InputError(json_location(source, value) + what + " \"" + key +
                     "\": expected a string or number, found " + kind_name(value.kind));
  };
  for (const auto& [key, value] : v.members) {
    if (key == "options" && value.is_object()) {
      for (const auto& [name, option] : value.members)
        map[std::string(kOptionsPrefix) + name] = scalar(option, "options." + name);
    } else {
      map[key] = scalar(value, key);
    }
  }
  return map;
}

const JsonValue& required_array(const JsonValue& object, std::string_view key,
                                const std::string& source) {
  const JsonValue& v = json_required(object, key, source, "mesh");
  if (!v.is_array())
    throw InputError(json_location(source, v) + "\"" + std::string(key) +
                     "\": expected an array, found " + kind_name(v.kind));
  return v;
}

std::optional<Rational> optional_bound(const JsonValue& element, std::string_view key,
                                       const std::string& source, const std::string& what, std::size_t max_bits) {
  const JsonValue* v = element.find(key);
  if (v == nullptr || v->is_null()) return std::nullopt;
  return json_rational(*v, source, what + " " + std::string(key), max_bits);
}

}  // namespace

void write_mesh_json(std::ostream& out, const Mesh& mesh) {
  // Version 1 unless some weight differs from 1: polynomial meshes keep today's bytes.
  const bool rational = mesh.is_rational();
  out << "{\"format\": \"certmesh-mesh\", \"version\": " << (rational ? 2 : 1) << ", \"order\": " << mesh.order
      << ",\n";
  out << " \"points\": [";
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    out << (i ? ",\n  " : "\n  ") << '[' << quoted_rational(mesh.points[i].x) << ", "
        << quoted_rational(mesh.points[i].y) << ']';
  out << (mesh.points.empty() ? "],\n" : "\n ],\n");
  if (rational) {
    out << " \"weights\": [";
    for (std::size_t i = 0; i < mesh.point_weights.size(); ++i)
      out << (i ? ", " : "") << quoted_rational(mesh.point_weights[i]);
    out << "],\n";
  }
  out << " \"triangles\": [";
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const MeshElement& e = mesh.triangles[t];
    out << (t ? ",\n  " : "\n  ") << "{\"nodes\": [";
    for (std::size_t k = 0; k < e.nodes.size(); ++k) out << (k ? ", " : "") << e.nodes[k];
    out << "], \"tag\": \"" << to_string(e.tag) << "\", \"region\": " << e.region
        << ", \"sj_lower\": " << optional_rational(e.sj_lower)
        << ", \"mips_upper\": " << optional_rational(e.mips_upper)
        << ", \"sharp_corner\": " << (e.sharp_corner ? "true" : "false")
        << ", \"angle_lower\": " << optional_rational(e.angle_lower) << '}';
  }
  out << (mesh.triangles.empty() ? "],\n" : "\n ],\n");
  out << " \"curve_edges\": [";
  for (std::size_t c = 0; c < mesh.curve_edges.size(); ++c) {
    const CurveEdge& ce = mesh.curve_edges[c];
    out << (c ? ",\n  " : "\n  ") << "{\"curve\": " << ce.curve
        << ", \"t0\": " << quoted_rational(ce.t0) << ", \"t1\": " << quoted_rational(ce.t1)
        << ", \"triangle\": " << ce.triangle << ", \"edge\": " << ce.edge << '}';
  }
  out << (mesh.curve_edges.empty() ? "],\n" : "\n ],\n");
  out << " \"params\": ";
  write_string_map(out, mesh.params);
  if (!mesh.provenance.empty()) {
    out << ",\n \"provenance\": ";
    write_string_map(out, mesh.provenance);
  }
  out << "\n}\n";
}

void write_mesh_json_file(const std::string& path, const Mesh& mesh) {
  write_file_atomically(path, [&](std::ostream& out) { write_mesh_json(out, mesh); });
}

Mesh parse_mesh_json(std::string_view text, const std::string& source, std::size_t max_bits) {
  const JsonValue doc = parse_json(text, source);
  if (!doc.is_object())
    throw InputError(json_location(source, doc) + "expected a mesh object, found " +
                     kind_name(doc.kind));
  const JsonValue& format = json_required(doc, "format", source, "mesh");
  if (!format.is_string() || format.text != "certmesh-mesh")
    throw InputError(json_location(source, format) +
                     "\"format\" must be \"certmesh-mesh\" (not a certmesh mesh file?)");
  const JsonValue& version = json_required(doc, "version", source, "mesh");
  if (!version.is_number() || (version.text != "1" && version.text != "2"))
    throw InputError(json_location(source, version) + "unsupported mesh format version " +
                     (version.is_number() ? version.text : std::string(kind_name(version.kind))) +
                     " (this reader knows versions 1 and 2)");
  const bool weighted = version.text == "2";
  Mesh mesh;
  mesh.order = static_cast<int>(
      json_integer(json_required(doc, "order", source, "mesh"), source, "order", 1, kMaxMeshOrder));

  const JsonValue& points = required_array(doc, "points", source);
  mesh.points.reserve(points.items.size());
  for (std::size_t i = 0; i < points.items.size(); ++i) {
    const JsonValue& p = points.items[i];
    const std::string what = "point " + std::to_string(i);
    if (!p.is_array() || p.items.size() != 2)
      throw InputError(json_location(source, p) + what + ": expected [x, y]");
    mesh.points.push_back(Point2{json_rational(p.items[0], source, what + " x", max_bits),
                                 json_rational(p.items[1], source, what + " y", max_bits)});
  }
  // Version 2: "weights", one per point, each > 0 (rational elements); version 1 has none.
  const JsonValue* weights = doc.find("weights");
  if (weights != nullptr && !weighted)
    throw InputError(json_location(source, *weights) +
                     "\"weights\" in a version 1 mesh file (rational elements need \"version\": 2)");
  if (weighted) {
    if (weights == nullptr)
      throw InputError(json_location(source, doc) + "version 2 mesh file without \"weights\"");
    if (!weights->is_array() || weights->items.size() != mesh.points.size())
      throw InputError(json_location(source, *weights) + "\"weights\": expected one per point (" +
                       std::to_string(mesh.points.size()) + "), found " +
                       (weights->is_array() ? std::to_string(weights->items.size()) : std::string(kind_name(weights->kind))));
    mesh.point_weights.reserve(weights->items.size());
    for (std::size_t i = 0; i < weights->items.size(); ++i) {
      const std::string what = "weight of point " + std::to_string(i);
      Rational w = json_rational(weights->items[i], source, what, max_bits);
      if (w <= 0)
        throw InputError(json_location(source, weights->items[i]) + what + " is " + to_fraction_string(w) +
                         " (rational weights must be > 0)");
      mesh.point_weights.push_back(std::move(w));
    }
  }

  const std::size_t net_size = triangle_net_size(mesh.order);
  const long long last_point = static_cast<long long>(mesh.points.size()) - 1;
  const JsonValue& triangles = required_array(doc, "triangles", source);
  if (triangles.items.empty())  // as the MSH reader: a mesh has at least one element
    throw InputError(json_location(source, triangles) + "\"triangles\": no triangles (a mesh needs at least one)");
  mesh.triangles.reserve(triangles.items.size());
  for (std::size_t t = 0; t < triangles.items.size(); ++t) {
    const JsonValue& v = triangles.items[t];
    const std::string what = "triangle " + std::to_string(t);
    MeshElement e;
    const JsonValue& nodes = json_required(v, "nodes", source, what);
    if (!nodes.is_array() || nodes.items.size() != net_size)
      throw InputError(json_location(source, nodes) + what + ": order " +
                       std::to_string(mesh.order) + " needs " + std::to_string(net_size) +
                       " nodes, found " +
                       (nodes.is_array() ? std::to_string(nodes.items.size())
                                         : std::string(kind_name(nodes.kind))));
    for (const JsonValue& n : nodes.items) {
      if (last_point < 0)
        throw InputError(json_location(source, n) + what + ": node index but no points");
      e.nodes.push_back(
          static_cast<std::size_t>(json_integer(n, source, what + " node", 0, last_point)));
    }
    const JsonValue& tag = json_required(v, "tag", source, what);
    const auto parsed_tag = tag.is_string() ? element_tag_from_string(tag.text) : std::nullopt;
    if (!parsed_tag)
      throw InputError(json_location(source, tag) + what +
                       ": tag must be \"corner\", \"curve\" or \"free\"");
    e.tag = *parsed_tag;
    e.region = static_cast<int>(json_integer(json_required(v, "region", source, what), source,
                                             what + " region", std::numeric_limits<int>::min(),
                                             std::numeric_limits<int>::max()));
    e.sj_lower = optional_bound(v, "sj_lower", source, what, max_bits);
    e.mips_upper = optional_bound(v, "mips_upper", source, what, max_bits);
    e.angle_lower = optional_bound(v, "angle_lower", source, what, max_bits);  // absent in older files
    // All or none: a file of an older writer has the flag on no element (every corner
    // element then counts as exempt from mu, as those writers meant, Mesh::sharp_corner_known).
    const JsonValue* sharp = v.find("sharp_corner");
    if (t == 0) mesh.sharp_corner_known = sharp != nullptr;
    if ((sharp != nullptr) != mesh.sharp_corner_known)
      throw InputError(json_location(source, v) + what + ": \"sharp_corner\" " +
                       (sharp ? "given, but triangle 0 has none" : "missing, but triangle 0 has it") +
                       " (a flag of every triangle or of none)");
    if (sharp) {
      if (sharp->kind != JsonValue::Kind::Boolean)
        throw InputError(json_location(source, *sharp) + what + ": \"sharp_corner\" must be true or false");
      if (sharp->boolean && e.tag != ElementTag::Corner)
        throw InputError(json_location(source, *sharp) + what + ": \"sharp_corner\" is true for a " +
                         to_string(e.tag) + " element (only corner elements can be in a sharp corner)");
      e.sharp_corner = sharp->boolean;
    }
    mesh.triangles.push_back(std::move(e));
  }

  if (const JsonValue* edges = doc.find("curve_edges"); edges != nullptr) {
    if (!edges->is_array())
      throw InputError(json_location(source, *edges) + "\"curve_edges\": expected an array");
    const long long last_triangle = static_cast<long long>(mesh.triangles.size()) - 1;
    for (std::size_t c = 0; c < edges->items.size(); ++c) {
      const JsonValue& v = edges->items[c];
      const std::string what = "curve edge " + std::to_string(c);
      CurveEdge ce;
      ce.curve = static_cast<std::size_t>(
          json_integer(json_required(v, "curve", source, what), source, what + " curve", 0,
                       std::numeric_limits<long long>::max()));
      ce.t0 = json_rational(json_required(v, "t0", source, what), source, what + " t0", max_bits);
      ce.t1 = json_rational(json_required(v, "t1", source, what), source, what + " t1", max_bits);
      const JsonValue& tri = json_required(v, "triangle", source, what);
      if (last_triangle < 0)
        throw InputError(json_location(source, tri) + what + ": refers to a triangle but there are none");
      ce.triangle = static_cast<std::size_t>(
          json_integer(tri, source, what + " triangle", 0, last_triangle));
      ce.edge = static_cast<int>(
          json_integer(json_required(v, "edge", source, what), source, what + " edge", 0, 2));
      mesh.curve_edges.push_back(std::move(ce));
    }
  }
  if (const JsonValue* params = doc.find("params"); params != nullptr)
    mesh.params = read_string_map(*params, source, "params");
  if (const JsonValue* provenance = doc.find("provenance"); provenance != nullptr)
    mesh.provenance = read_string_map(*provenance, source, "provenance");
  return mesh;
}

Mesh read_mesh_json(const std::string& path, std::size_t max_bits) {
  return parse_mesh_json(read_file_bytes(path), path, max_bits);
}

void record_input_provenance(Mesh& mesh, const std::string& input_path) {
  mesh.provenance["input"] = input_path;
  mesh.provenance["input_sha256"] = sha256_file_hex(input_path);
}

}  // namespace certmesh::io
