// certmesh/io/mesh_json.hpp — the certmesh exact mesh JSON, versions 1 and 2 (FORMATS.md,
// README "Exact mesh JSON").
//
//   {"format": "certmesh-mesh", "version": 1, "order": n,
//    "points": [["p", "p/q"], ...],                        one point per line
//    "triangles": [{"nodes": [...], "tag": "curve", "region": 0,
//                   "sj_lower": "1/2", "mips_upper": null,
//                   "sharp_corner": false}, ...],                   one per line
//    "curve_edges": [{"curve": c, "t0": "0", "t1": "1/2", "triangle": t, "edge": l}, ...],
//    "params": {...}, "provenance": {...}}
//
// Version 2 is version 1 plus "weights": ["w", ...] after "points", one weight > 0 per
// point (Mesh::point_weights: rational elements). The writer emits version 2 only when some
// weight differs from 1, so a polynomial mesh is byte-identical to version 1. The reader
// takes both; "weights" in a version 1 file, a version 2 file without them, a count that is
// not the point count, or a weight <= 0 are errors.
//
// Writing is deterministic (same Mesh, same bytes): numbers are to_fraction_string
// (lowest terms), maps are sorted, one item per line so that reader errors name a line.
// Mesh::provenance keys "options.NAME" are written as the nested object "options" that
// FORMATS.md shows, and read back into the same flat keys.
// Reading is exact and validates: node count = (n+1)(n+2)/2 per triangle, indices in
// range, tags known, at least one triangle ("no triangles", as the MSH reader), curve_edges
// refer to existing triangles and edges 0..2, "sharp_corner" on every triangle or on none
// (none: a file of an older writer, Mesh::sharp_corner_known false), true only for corner
// elements; errors are
// InputError "FILE:LINE:COLUMN: ...".
#pragma once

#include "certmesh/exact/decimal.hpp"
#include "certmesh/model/mesh.hpp"

#include <iosfwd>
#include <string>
#include <string_view>

namespace certmesh::io {

// Highest order accepted on reading: the same as `certmesh mesh --order` allows. Certifying
// a triangle costs about the square of its net size (an order-64 element took 28 s and
// 483 MB), and no mesher writes such orders.
inline constexpr int kMaxMeshOrder = 12;

void write_mesh_json(std::ostream& out, const Mesh& mesh);
// Atomic (io/atomic_file.hpp); "-" is stdout.
void write_mesh_json_file(const std::string& path, const Mesh& mesh);

// max_bits: per numerator and denominator of every number read (exact/decimal.hpp,
// LimitError above it; `verify --max-bits`).
Mesh parse_mesh_json(std::string_view text, const std::string& source_name, std::size_t max_bits = kDefaultMaxBits);
Mesh read_mesh_json(const std::string& path, std::size_t max_bits = kDefaultMaxBits);

// Records "input" (the path as given) and "input_sha256" (of the file's bytes).
void record_input_provenance(Mesh& mesh, const std::string& input_path);

}  // namespace certmesh::io
